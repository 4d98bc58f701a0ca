// A stop request (io/interruption.h) as the main path sees it: no new child starts, a link that
// waits for an answer stops waiting, and a registered child is what the stop kills. The CLI's
// signals themselves are tested on real radbake processes (tests/bake/exit_paths_test.cpp).
#include "io/interruption.h"

#include <signal.h>
#include <sys/wait.h>

#include <chrono>

#include <gtest/gtest.h>

#include "target/child_process.h"
#include "target/target_link.h"

namespace radbake {
namespace {

// Clears the stop request whatever the test does: the other tests in this process run on.
struct StopRequested {
  explicit StopRequested(int signal) { set_stop_signal_for_testing(signal); }
  ~StopRequested() { set_stop_signal_for_testing(0); }
};

// A target that never answers.
class Silent : public Transport {
 public:
  std::string describe() const override { return "silent"; }
  void write(std::span<const std::uint8_t>) override {}
  std::size_t read(std::span<std::uint8_t>, std::chrono::milliseconds) override { return 0; }
};

TEST(Interruption, NoChildStartsOnceAStopIsAskedFor) {
  const StopRequested stop(SIGTERM);
  try {
    ChildProcess child("/bin/sleep", {"30"}, -1, -1, -1);
    FAIL() << "started pid " << child.pid();
  } catch (const Interrupted& e) {
    EXPECT_EQ(e.signal(), SIGTERM);
    EXPECT_STREQ(e.what(), "stopped by SIGTERM");
  }
}

TEST(Interruption, ALinkWaitingForAnAnswerStopsWaiting) {
  Silent target;
  TargetLink link(target, LinkOptions{.timeout = std::chrono::milliseconds(2'000), .attempts = 2});
  const StopRequested stop(SIGHUP);
  EXPECT_THROW(link.handshake(), Interrupted);  // not the LinkError of the silence
}

TEST(Interruption, AChildThatCannotBeStartedSaysWhy) {
  // The exec's own failure, reported from the child through its pipe (not a stopped parent).
  try {
    ChildProcess child("/proc/self/cwd", {}, -1, -1, -1);  // a folder: executable bit, not a program
    FAIL() << "started pid " << child.pid();
  } catch (const TransportError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot start /proc/self/cwd: Permission denied"), std::string::npos) << e.what();
  }
}

TEST(Interruption, AFinishedChildIsReapedAndAKilledOneToo) {
  {
    ChildProcess quick("/bin/true", {}, -1, -1, -1);
    const pid_t pid = quick.pid();
    quick.finish(5'000);
    EXPECT_EQ(::waitpid(pid, nullptr, WNOHANG), -1);  // reaped: not ours any more
  }
  ChildProcess slow("/bin/sleep", {"30"}, -1, -1, -1);
  const pid_t pid = slow.pid();
  slow.kill();
  EXPECT_EQ(::waitpid(pid, nullptr, WNOHANG), -1);
  EXPECT_EQ(slow.pid(), -1);
}

}  // namespace
}  // namespace radbake
