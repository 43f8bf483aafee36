// Signal flag, checkpoints and the test hooks of docs/interface.md (interrupted runs).
#include "io/interrupt.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <string>

namespace iwdsim::io {

namespace {

volatile std::sig_atomic_t g_signal = 0;

extern "C" void on_signal(int sig) {
  if (g_signal != 0) {
    // A second signal: the person insists. End as an unhandled signal would.
    std::signal(sig, SIG_DFL);
    std::raise(sig);
    return;
  }
  g_signal = sig;
}

const char* env(const char* name) {
  const char* v = std::getenv(name);
  return v && *v ? v : nullptr;
}

/// The hooks in force and what they have seen; set by set_checkpoint_hooks().
struct HookState {
  CheckpointHooks hooks;
  long signal_seen = 0;
  bool waited = false;
};

std::mutex g_hooks_mutex;
HookState g_hooks;                     // under g_hooks_mutex
std::atomic<bool> g_hooks_set{false};  // some hook is set: checkpoints look at g_hooks

}  // namespace

Interrupted::Interrupted(int signal)
    : std::runtime_error(signal == SIGTERM ? "interrupted by SIGTERM" : "interrupted by SIGINT"),
      signal_(signal) {}

void install_interrupt_handlers() {
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

int interrupt_signal() {
  return static_cast<int>(g_signal);
}

void request_interrupt(int signal) {
  g_signal = signal;
}

void clear_interrupt() {
  g_signal = 0;
}

void throw_if_interrupted() {
  if (g_signal != 0) throw Interrupted(static_cast<int>(g_signal));
}

void set_checkpoint_hooks(const CheckpointHooks& hooks) {
  std::lock_guard<std::mutex> g(g_hooks_mutex);
  g_hooks = HookState{hooks, 0, false};
  g_hooks_set = !hooks.signal_at.empty() || !hooks.wait_at.empty();
}

CheckpointHooks checkpoint_hooks_from_environment() {
  CheckpointHooks h;
  if (const char* p = env("IWDSIM_TEST_SIGNAL_AT")) h.signal_at = p;
  if (const char* p = env("IWDSIM_TEST_SIGNAL"))
    h.signal = std::strcmp(p, "TERM") == 0 ? SIGTERM : SIGINT;
  if (const char* p = env("IWDSIM_TEST_SIGNAL_COUNT")) h.signal_count = std::max(1L, std::atol(p));
  if (const char* p = env("IWDSIM_TEST_WAIT_AT")) h.wait_at = p;
  if (const char* p = env("IWDSIM_TEST_WAIT_FIFO")) h.wait_fifo = p;
  return h;
}

void checkpoint(const char* point) {
  if (g_hooks_set) {
    std::lock_guard<std::mutex> g(g_hooks_mutex);
    HookState& s = g_hooks;
    const CheckpointHooks& h = s.hooks;
    if (!h.signal_at.empty() && h.signal_at == point && ++s.signal_seen == h.signal_count)
      std::raise(h.signal);
    if (!s.waited && !h.wait_at.empty() && h.wait_at == point && !h.wait_fifo.empty()) {
      s.waited = true;
      const int fd = ::open(h.wait_fifo.c_str(), O_RDONLY);
      if (fd >= 0) {
        char c = 0;
        while (::read(fd, &c, 1) < 0 && errno == EINTR) {
        }
        ::close(fd);
      }
    }
  }
  throw_if_interrupted();
}

}  // namespace iwdsim::io
