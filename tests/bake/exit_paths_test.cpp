// `radbake bake` stopped from outside, as a user or a supervisor stops it (issue 19): real radbake
// processes, real emulator and QEMU children. On SIGTERM, SIGINT and SIGHUP the children end and
// are reaped, the staging folder goes, the previous output is byte for byte what it was and the
// exit status is the signal. On SIGKILL the children end too (QEMU by its parent-death signal); the
// staging folders such bakes leave are reclaimed by the next bake, and a bake running into the
// same folder makes a second one refuse, naming it. Every wait is for a condition, with a deadline.
#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "support/missing_tool.h"
#include "target/qemu_target.h"
#include "test_support.h"

extern char** environ;

namespace radbake::bake {
namespace {

using scene::testing::fresh_temp_dir;
using scene::testing::project_scene;
using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

// Orphans of the radbake under test (children it did not reap before dying) become ours, so the
// test can see them and how they ended, whatever init this machine runs.
const bool kSubreaper = ::prctl(PR_SET_CHILD_SUBREAPER, 1) == 0;

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Every file under `dir`, relative path → bytes.
std::map<std::string, std::string> contents(const std::filesystem::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir))
    if (e.is_regular_file()) files[std::filesystem::relative(e.path(), dir).string()] = slurp(e.path());
  return files;
}

// The names in `dir` that start with `prefix` (staging folders, lock files).
std::vector<std::string> entries_starting(const std::filesystem::path& dir, const std::string& prefix) {
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.path().filename().string().starts_with(prefix)) names.push_back(e.path().filename().string());
  return names;
}

// The live children of `pid`, from every thread's /proc/PID/task/TID/children.
std::set<pid_t> children_of(pid_t pid) {
  std::set<pid_t> children;
  const std::string tasks = "/proc/" + std::to_string(pid) + "/task";
  DIR* d = ::opendir(tasks.c_str());
  if (!d) return children;
  while (const dirent* t = ::readdir(d)) {
    if (t->d_name[0] == '.') continue;
    std::ifstream in(tasks + "/" + t->d_name + "/children");
    for (pid_t c; in >> c;) children.insert(c);
  }
  ::closedir(d);
  return children;
}

std::string process_name(pid_t pid) {
  std::string name = slurp("/proc/" + std::to_string(pid) + "/comm");
  while (!name.empty() && name.back() == '\n') name.pop_back();
  return name;
}

// "SIGTERM" (sigabbrev_np says "TERM").
std::string sig(int signal) { return std::string("SIG") + sigabbrev_np(signal); }

bool exists(pid_t pid) { return ::kill(pid, 0) == 0; }

// A child a broken radbake left running: ended here, so a failing test leaves no orphan behind.
void end_leftover(pid_t child) {
  if (::kill(child, SIGKILL) == 0) ::waitpid(child, nullptr, 0);
}

bool wait_until(const std::function<bool()>& condition, std::chrono::milliseconds limit) {
  const auto deadline = Clock::now() + limit;
  while (!condition()) {
    if (Clock::now() >= deadline) return false;
    std::this_thread::sleep_for(5ms);
  }
  return true;
}

// The wait status of `pid` once it ends, or nothing after `limit` (then it is killed).
std::optional<int> wait_exit(pid_t pid, std::chrono::milliseconds limit) {
  int status = 0;
  if (wait_until([&] { return ::waitpid(pid, &status, WNOHANG) == pid; }, limit)) return status;
  ::kill(pid, SIGKILL);
  ::waitpid(pid, &status, 0);
  return std::nullopt;
}

std::string describe(int status) {
  if (WIFEXITED(status)) return "exit " + std::to_string(WEXITSTATUS(status));
  if (WIFSIGNALED(status)) return "killed by " + sig(WTERMSIG(status));
  return "status " + std::to_string(status);
}

// A radbake process, its output to files in `dir`.
struct Radbake {
  pid_t pid = -1;
  std::filesystem::path err;
};

Radbake start(const std::filesystem::path& dir, const std::vector<std::string>& args, const std::string& tag) {
  Radbake r;
  r.err = dir / (tag + ".stderr");
  std::vector<std::string> strings{RADBAKE_CLI};
  strings.insert(strings.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& s : strings) argv.push_back(s.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, (dir / (tag + ".stdout")).c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                   0644);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, r.err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  EXPECT_EQ(::posix_spawn(&r.pid, RADBAKE_CLI, &actions, nullptr, argv.data(), environ), 0);
  posix_spawn_file_actions_destroy(&actions);
  return r;
}

// Runs radbake to its end; its wait status.
int run(const std::filesystem::path& dir, const std::vector<std::string>& args, const std::string& tag) {
  const Radbake r = start(dir, args, tag);
  const std::optional<int> status = wait_exit(r.pid, 300s);
  EXPECT_TRUE(status) << "radbake " << tag << " did not end in 300 s";
  return status.value_or(-1);
}

// The form factors of both bakes, computed by the first test that needs them.
const std::string kCache = RADBAKE_EXIT_PATHS_CACHE;

// The bake every test stops: a Cornell box fine enough (3,780 patches, streamed) and a tolerance
// small enough that the solve runs on for seconds after its target starts (13 s of solve on the
// emulator on this two-core machine; the form factors before it come from the cache).
std::vector<std::string> long_bake(const std::filesystem::path& dir, const std::string& target,
                                   const std::string& cache = kCache) {
  return {"bake",
          project_scene("cornell-box.obj").string(),
          "--out",
          (dir / "out").string(),
          "--target",
          target,
          "--patch-size",
          "25",
          "--ff-method",
          "hemicube",
          "--ff-resolution",
          "16",
          "--tolerance",
          "1e-12",
          "--cache",
          cache,
          "--quiet"};
}

// A quick bake of the same scene: the output the stopped bakes must leave as it is.
std::vector<std::string> quick_bake(const std::filesystem::path& dir) {
  return {"bake",         project_scene("cornell-box.obj").string(),
          "--out",        (dir / "out").string(),
          "--patch-size", "140",
          "--ff-samples", "4",
          "--cache",      kCache,
          "--quiet"};
}

// Starts the long bake and waits until its target process runs (the solve has begun). Returns the
// radbake and its children; no children means the test has failed already.
std::pair<Radbake, std::set<pid_t>> start_solving(const std::filesystem::path& dir, const std::string& target,
                                                  const std::string& child_name, const std::string& tag) {
  const Radbake r = start(dir, long_bake(dir, target), tag);
  std::set<pid_t> children;
  int status = 0;
  bool ended = false;
  wait_until(
      [&] {
        children = children_of(r.pid);
        // Once the child is the target program (the name is radbake's from the fork to the exec).
        bool execed = !children.empty();
        for (pid_t c : children) execed = execed && process_name(c) == child_name.substr(0, 15);
        if (!execed) children.clear();
        ended = children.empty() && ::waitpid(r.pid, &status, WNOHANG) == r.pid;
        return !children.empty() || ended;
      },
      240s);
  EXPECT_FALSE(children.empty()) << "radbake never started its target (" << (ended ? describe(status) : "still running")
                                 << "); stderr: " << slurp(r.err);
  return {r, children};
}

std::string missing_qemu_m3() {
  const QemuBoard* b = find_qemu_board("m3");
  if (::access(qemu_image_path(*b).c_str(), R_OK) != 0) return "no image at " + qemu_image_path(*b);
  if (std::system("qemu-system-arm --version >/dev/null 2>&1") != 0) return "qemu-system-arm is not installed";
  return "";
}

// A stop signal while the target solves: the children go, the folder is as it was, the status says.
void expect_a_clean_stop(int signal, const std::string& target, const std::string& child_name) {
  ASSERT_TRUE(kSubreaper);
  const std::filesystem::path dir = fresh_temp_dir();
  ASSERT_EQ(run(dir, quick_bake(dir), "first"), 0) << slurp(dir / "first.stderr");
  const std::map<std::string, std::string> before = contents(dir / "out");
  ASSERT_FALSE(before.empty());

  auto [r, children] = start_solving(dir, target, child_name, "stopped");
  ASSERT_FALSE(children.empty());
  ASSERT_EQ(entries_starting(dir, ".out.staging-").size(), 1u);
  const auto sent = Clock::now();
  ASSERT_EQ(::kill(r.pid, signal), 0);
  const std::optional<int> status = wait_exit(r.pid, 30s);
  const double ms = std::chrono::duration<double, std::milli>(Clock::now() - sent).count();
  ASSERT_TRUE(status) << "radbake did not end within 30 s of " << sig(signal);
  EXPECT_TRUE(WIFSIGNALED(*status) && WTERMSIG(*status) == signal) << describe(*status) << "; stderr: " << slurp(r.err);
  // Reaped by radbake itself: one it left would now be ours (the subreaper) and still exist.
  for (pid_t c : children) {
    EXPECT_FALSE(exists(c)) << child_name << " " << c << " outlived radbake";
    EXPECT_EQ(::waitpid(c, nullptr, WNOHANG), -1) << child_name << " " << c << " was left for someone else to reap";
    end_leftover(c);
  }
  EXPECT_TRUE(entries_starting(dir, ".out.staging-").empty());
  EXPECT_TRUE(entries_starting(dir, ".out.lock").empty());
  EXPECT_EQ(contents(dir / "out"), before);
  EXPECT_NE(slurp(r.err).find("stopped by " + sig(signal)), std::string::npos) << slurp(r.err);
  std::printf("%s of radbake --target %s: it and its children ended and were reaped in %.0f ms\n", sig(signal).c_str(),
              target.c_str(), ms);
}

TEST(BakeStopped, BySigtermEndsTheEmulatorAndKeepsTheOutput) { expect_a_clean_stop(SIGTERM, "emulator", "radbake-emulator"); }
TEST(BakeStopped, BySigintEndsTheEmulatorAndKeepsTheOutput) { expect_a_clean_stop(SIGINT, "emulator", "radbake-emulator"); }
TEST(BakeStopped, BySighupEndsTheEmulatorAndKeepsTheOutput) { expect_a_clean_stop(SIGHUP, "emulator", "radbake-emulator"); }

TEST(BakeStopped, BySigtermEndsQemuAndKeepsTheOutput) {
  RADBAKE_SKIP_FOR_MISSING_TOOL(missing_qemu_m3());
  expect_a_clean_stop(SIGTERM, "qemu:m3", "qemu-system-arm");
}

// A stop while the form factors are computed (seconds of CPU on every core, no child to kill):
// the stage notices at its next row and the bake ends by the signal, before it starts a target
// and before the form factors it did not finish reach the cache.
TEST(BakeStopped, BySigtermDuringTheFormFactorsStopsThem) {
  ASSERT_TRUE(kSubreaper);
  const std::filesystem::path dir = fresh_temp_dir();
  const Radbake r = start(dir, long_bake(dir, "emulator", (dir / "cache").string()), "stopped");
  // The staging folder is made after the mesh, before the form factors.
  ASSERT_TRUE(wait_until([&] { return !entries_starting(dir, ".out.staging-").empty(); }, 60s)) << slurp(r.err);
  ASSERT_EQ(::kill(r.pid, SIGTERM), 0);
  const std::optional<int> status = wait_exit(r.pid, 30s);
  ASSERT_TRUE(status);
  EXPECT_TRUE(WIFSIGNALED(*status) && WTERMSIG(*status) == SIGTERM) << describe(*status) << "; " << slurp(r.err);
  EXPECT_EQ(::waitpid(-1, nullptr, WNOHANG), -1);  // no child of radbake's came to us
  EXPECT_TRUE(entries_starting(dir, ".out").empty());
  const bool cached = std::filesystem::exists(dir / "cache") && !std::filesystem::is_empty(dir / "cache");
  EXPECT_FALSE(cached) << "the form factors were finished and stored: the stop was not noticed in the stage";
}

// SIGKILL of radbake while `child_name` solves: radbake cannot act, the kernel does. The child
// ends (and comes to this test, the subreaper, to be reaped); the bake leaves its staging folder.
// Returns the child's wait status, or nothing (a test failure already).
std::optional<int> kill_solving_bake(const std::filesystem::path& dir, const std::string& target, const std::string& child_name,
                                     const std::string& tag) {
  auto [r, children] = start_solving(dir, target, child_name, tag);
  if (children.size() != 1u) {
    ADD_FAILURE() << children.size() << " children";
    return std::nullopt;
  }
  EXPECT_EQ(::kill(r.pid, SIGKILL), 0);
  const std::optional<int> status = wait_exit(r.pid, 30s);
  EXPECT_TRUE(status && WIFSIGNALED(*status) && WTERMSIG(*status) == SIGKILL);
  const std::optional<int> child = wait_exit(*children.begin(), 10s);  // ours once radbake is gone (else killed)
  EXPECT_TRUE(child) << child_name << " outlived radbake by 10 s";
  return child;
}

// QEMU never ends by itself (its link closing does not end it): only the parent-death signal
// ends it, so it is the proof of that signal (the orphaned qemu-system-arm).
TEST(BakeStopped, BySigkillEndsQemuByTheParentDeathSignal) {
  RADBAKE_SKIP_FOR_MISSING_TOOL(missing_qemu_m3());
  ASSERT_TRUE(kSubreaper);
  const std::filesystem::path dir = fresh_temp_dir();
  const std::optional<int> qemu = kill_solving_bake(dir, "qemu:m3", "qemu-system-arm", "killed");
  ASSERT_TRUE(qemu);
  EXPECT_TRUE(WIFSIGNALED(*qemu) && WTERMSIG(*qemu) == SIGKILL) << describe(*qemu);
}

// Killed bakes no longer pile up staging folders: each bake into the folder reclaims the ones
// before it, so three kills leave one, and the next bake removes that one and two more of the
// same shape (as a crash of this radbake's predecessors left them), and says so. The emulator
// ends with radbake (by its closed stdin or the parent-death signal, whichever comes first).
TEST(BakeStopped, BySigkillEndsTheEmulatorAndTheNextBakeReclaimsTheStagingFolders) {
  ASSERT_TRUE(kSubreaper);
  const std::filesystem::path dir = fresh_temp_dir();
  for (int k = 0; k < 3; ++k) {
    ASSERT_TRUE(kill_solving_bake(dir, "emulator", "radbake-emulator", "killed" + std::to_string(k)));
    EXPECT_EQ(entries_starting(dir, ".out.staging-").size(), 1u) << "after kill " << k + 1;
  }
  for (const char* name : {".out.staging-Stale1", ".out.staging-Stale2"})
    std::filesystem::create_directories(dir / name / "lightmaps");
  ASSERT_EQ(entries_starting(dir, ".out.staging-").size(), 3u);
  std::vector<std::string> loud = quick_bake(dir);
  loud.pop_back();  // without --quiet: the warning is the news
  ASSERT_EQ(run(dir, loud, "next"), 0) << slurp(dir / "next.stderr");
  EXPECT_TRUE(entries_starting(dir, ".out.staging-").empty());
  EXPECT_TRUE(entries_starting(dir, ".out.lock").empty());
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "report.json"));
  EXPECT_NE(slurp(dir / "next.stderr").find("removed 3 staging folders"), std::string::npos) << slurp(dir / "next.stderr");
}

// Two bakes into one folder: the second refuses at once, naming the first, and leaves the first's
// staging folder alone; the first then stops cleanly.
TEST(BakeStopped, ASecondBakeIntoTheSameFolderRefusesNamingTheFirst) {
  ASSERT_TRUE(kSubreaper);
  const std::filesystem::path dir = fresh_temp_dir();
  auto [first, children] = start_solving(dir, "emulator", "radbake-emulator", "first");
  ASSERT_FALSE(children.empty());
  const std::vector<std::string> staging = entries_starting(dir, ".out.staging-");
  ASSERT_EQ(staging.size(), 1u);

  const int second = run(dir, quick_bake(dir), "second");
  EXPECT_TRUE(WIFEXITED(second) && WEXITSTATUS(second) == 1) << describe(second);
  const std::string said = slurp(dir / "second.stderr");
  EXPECT_NE(
      said.find("another bake into " + (dir / "out").string() + " is running (pid " + std::to_string(first.pid) + ", started "),
      std::string::npos)
      << said;
  EXPECT_NE(said.find("--tolerance 1e-12"), std::string::npos) << said;  // its command
  EXPECT_EQ(entries_starting(dir, ".out.staging-"), staging);
  EXPECT_TRUE(exists(*children.begin()));  // the first is still solving

  ASSERT_EQ(::kill(first.pid, SIGTERM), 0);
  const std::optional<int> status = wait_exit(first.pid, 30s);
  ASSERT_TRUE(status && WIFSIGNALED(*status) && WTERMSIG(*status) == SIGTERM);
  EXPECT_TRUE(entries_starting(dir, ".out").empty());
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));  // the first never committed, the second never began
}

}  // namespace
}  // namespace radbake::bake
