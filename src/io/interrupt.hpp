// SIGINT and SIGTERM during a run (docs/interface.md, exit statuses 130 and 143): the handlers
// only set a flag; the run loops check it at their checkpoints and throw Interrupted, which
// unwinds through the destructors that remove temporary files and folders.
#pragma once

#include <stdexcept>

namespace iwdsim::io {

/// Thrown at a checkpoint once SIGINT or SIGTERM has arrived.
class Interrupted : public std::runtime_error {
 public:
  explicit Interrupted(int signal);
  int signal() const { return signal_; }
  /// 128 + the signal: 130 for SIGINT, 143 for SIGTERM.
  int exit_status() const { return 128 + signal_; }

 private:
  int signal_;
};

/// Installs the SIGINT and SIGTERM handlers (async-signal-safe: they set a flag). A second
/// signal of either kind ends the process at once, as without a handler. Call before SDL_Init:
/// SDL keeps a handler it finds in place.
void install_interrupt_handlers();

/// The signal received (SIGINT, SIGTERM), 0 when none.
int interrupt_signal();

/// Throws Interrupted when a signal has arrived.
void throw_if_interrupted();

/// A named point of a run: the test hooks fire here, then throw_if_interrupted(). Hooks, for
/// tests (no sleeps needed):
/// - IWDSIM_TEST_SIGNAL_AT=POINT, IWDSIM_TEST_SIGNAL=INT|TERM: the process raises the signal on
///   itself at the IWDSIM_TEST_SIGNAL_COUNT-th time (default 1) the point is reached;
/// - IWDSIM_TEST_WAIT_AT=POINT, IWDSIM_TEST_WAIT_FIFO=PATH: the first time the point is reached,
///   the process opens the fifo PATH for reading and waits for one byte (or its writer's close).
/// Points: `simulation` (each frame of a run, each 1000 rows of a route), `between-files`
/// (after the first output file is complete), `swap` (just before the result folder is swapped
/// in).
void checkpoint(const char* point);

}  // namespace iwdsim::io
