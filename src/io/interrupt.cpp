// Signal flag, checkpoints and the test hooks of docs/interface.md (interrupted runs).
#include "io/interrupt.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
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

struct Hooks {
  std::string signal_at, wait_at, fifo;
  int signal = SIGINT;
  long signal_count = 1, signal_seen = 0;
  bool waited = false;
  Hooks() {
    if (const char* p = env("IWDSIM_TEST_SIGNAL_AT")) signal_at = p;
    if (const char* p = env("IWDSIM_TEST_SIGNAL"))
      signal = std::strcmp(p, "TERM") == 0 ? SIGTERM : SIGINT;
    if (const char* p = env("IWDSIM_TEST_SIGNAL_COUNT")) signal_count = std::max(1L, std::atol(p));
    if (const char* p = env("IWDSIM_TEST_WAIT_AT")) wait_at = p;
    if (const char* p = env("IWDSIM_TEST_WAIT_FIFO")) fifo = p;
  }
};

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

void throw_if_interrupted() {
  if (g_signal != 0) throw Interrupted(static_cast<int>(g_signal));
}

void checkpoint(const char* point) {
  static Hooks h;  // read once
  if (!h.signal_at.empty() && h.signal_at == point && ++h.signal_seen == h.signal_count)
    std::raise(h.signal);
  if (!h.waited && !h.wait_at.empty() && h.wait_at == point && !h.fifo.empty()) {
    h.waited = true;
    const int fd = ::open(h.fifo.c_str(), O_RDONLY);
    if (fd >= 0) {
      char c = 0;
      while (::read(fd, &c, 1) < 0 && errno == EINTR) {
      }
      ::close(fd);
    }
  }
  throw_if_interrupted();
}

}  // namespace iwdsim::io
