// The checkpoints' test hooks set through their interface (io/interrupt.hpp), in a child process
// each (a signal's flag stays set for the rest of a process).
#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <functional>

#include "io/interrupt.hpp"

using namespace iwdsim;

namespace {

/// Runs `body` in a child process; its exit status (-1 when a signal ended it).
int in_child(const std::function<int()>& body) {
  const pid_t pid = fork();
  if (pid == 0) _exit(body());
  int rc = 0;
  if (waitpid(pid, &rc, 0) != pid) return -2;
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

/// How many times `point` is reached before a checkpoint throws (0: none did, in 10).
int checkpoints_until_interrupted(const char* point) {
  for (int i = 1; i <= 10; ++i) {
    try {
      io::checkpoint(point);
    } catch (const io::Interrupted& e) {
      return e.signal() == SIGTERM ? i : 100 + i;
    }
  }
  return 0;
}

}  // namespace

TEST(CheckpointHooks, SignalAtTheCountedTimeAPointIsReached) {
  const int n = in_child([] {
    io::install_interrupt_handlers();
    io::CheckpointHooks h;
    h.signal_at = "batch";
    h.signal = SIGTERM;
    h.signal_count = 3;
    io::set_checkpoint_hooks(h);
    io::checkpoint("swap");  // another point: nothing
    return checkpoints_until_interrupted("batch");
  });
  EXPECT_EQ(n, 3);
}

TEST(CheckpointHooks, NoHooksAndClearedHooksDoNothing) {
  EXPECT_EQ(in_child([] {
              io::install_interrupt_handlers();
              return checkpoints_until_interrupted("batch");
            }),
            0);
  EXPECT_EQ(in_child([] {
              io::install_interrupt_handlers();
              io::CheckpointHooks h;
              h.signal_at = "batch";
              io::set_checkpoint_hooks(h);
              io::set_checkpoint_hooks({});
              return checkpoints_until_interrupted("batch");
            }),
            0);
}

// The environment is read when asked, into the same hooks; unset variables give none.
TEST(CheckpointHooks, FromTheEnvironmentWhenAsked) {
  const int n = in_child([] {
    ::setenv("IWDSIM_TEST_SIGNAL_AT", "job", 1);
    ::setenv("IWDSIM_TEST_SIGNAL", "TERM", 1);
    ::setenv("IWDSIM_TEST_SIGNAL_COUNT", "2", 1);
    ::setenv("IWDSIM_TEST_WAIT_AT", "swap", 1);
    ::setenv("IWDSIM_TEST_WAIT_FIFO", "/nonexistent/fifo", 1);
    const io::CheckpointHooks h = io::checkpoint_hooks_from_environment();
    if (h.signal_at != "job" || h.signal != SIGTERM || h.signal_count != 2 || h.wait_at != "swap" ||
        h.wait_fifo != "/nonexistent/fifo")
      return 50;
    ::unsetenv("IWDSIM_TEST_SIGNAL_AT");
    ::unsetenv("IWDSIM_TEST_WAIT_AT");
    const io::CheckpointHooks none = io::checkpoint_hooks_from_environment();
    if (!none.signal_at.empty() || !none.wait_at.empty()) return 51;
    io::install_interrupt_handlers();
    io::set_checkpoint_hooks(h);
    io::checkpoint("swap");  // waits on a fifo it cannot open: goes on at once
    return checkpoints_until_interrupted("job");
  });
  EXPECT_EQ(n, 2);
}

// The wait hook holds the process at its point until the fifo's writer lets it go, once.
TEST(CheckpointHooks, WaitAtAPointUntilReleased) {
  const auto fifo = std::filesystem::temp_directory_path() /
                    ("iwdsim-hook-" + std::to_string(::getpid()) + ".fifo");
  std::filesystem::remove(fifo);
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  const pid_t pid = fork();
  if (pid == 0) {
    io::CheckpointHooks h;
    h.wait_at = "swap";
    h.wait_fifo = fifo.string();
    io::set_checkpoint_hooks(h);
    io::checkpoint("swap");
    io::checkpoint("swap");  // only the first time
    _exit(7);
  }
  const int fd = ::open(fifo.c_str(), O_WRONLY);  // returns once the child waits
  ASSERT_GE(fd, 0);
  int rc = 0;
  EXPECT_EQ(waitpid(pid, &rc, WNOHANG), 0) << "the child did not wait";
  const char c = 'x';
  EXPECT_EQ(::write(fd, &c, 1), 1);
  ::close(fd);
  ASSERT_EQ(waitpid(pid, &rc, 0), pid);
  EXPECT_TRUE(WIFEXITED(rc) && WEXITSTATUS(rc) == 7);
  std::filesystem::remove(fifo);
}
