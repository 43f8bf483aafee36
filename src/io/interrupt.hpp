// SIGINT and SIGTERM during a run (docs/interface.md, exit statuses 130 and 143): the handlers
// only set a flag; the run loops check it at their checkpoints and throw Interrupted, which
// unwinds through the destructors that remove temporary files and folders.
#pragma once

#include <csignal>
#include <stdexcept>
#include <string>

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

/// For a host that handles the signals itself (the Python module: the interpreter's handler
/// raises KeyboardInterrupt): the checkpoints then act as if `signal` had arrived, until
/// clear_interrupt(). Installs no handler.
void request_interrupt(int signal);
/// Forgets a requested or received signal (the host has dealt with it), so later runs go on.
void clear_interrupt();

/// Throws Interrupted when a signal has arrived.
void throw_if_interrupted();

/// What the checkpoints do for a test (no sleeps needed). Empty: nothing.
struct CheckpointHooks {
  /// The process raises `signal` on itself at the `signal_count`-th time (from 1) this point
  /// is reached; empty: never.
  std::string signal_at;
  int signal = SIGINT;  ///< SIGINT or SIGTERM
  long signal_count = 1;
  /// The first time this point is reached, the process opens the fifo `wait_fifo` for reading
  /// and waits for one byte (or its writer's close); empty: never.
  std::string wait_at;
  std::string wait_fifo;
};

/// Sets the hooks of every later checkpoint, replacing any earlier ones (a test in-process; the
/// executable once at its start, from checkpoint_hooks_from_environment()). Not while
/// checkpoints run on other threads.
void set_checkpoint_hooks(const CheckpointHooks& hooks);

/// The hooks the environment asks for, for tests that run the executable:
/// IWDSIM_TEST_SIGNAL_AT=POINT, IWDSIM_TEST_SIGNAL=INT|TERM, IWDSIM_TEST_SIGNAL_COUNT=N (default
/// 1), IWDSIM_TEST_WAIT_AT=POINT, IWDSIM_TEST_WAIT_FIFO=PATH. Read when called, not kept.
CheckpointHooks checkpoint_hooks_from_environment();

/// A named point of a run: the hooks set by set_checkpoint_hooks() fire here, then
/// throw_if_interrupted(). Safe from several threads at once. Points: `simulation` (each frame
/// of a run, each 1000 rows of a route), `between-files` (after the first output file is
/// complete), `swap` (just before the result folder is swapped in), `job` (after each job of a
/// campaign has its record), `batch` (after each batch of a sizing's candidates).
void checkpoint(const char* point);

}  // namespace iwdsim::io
