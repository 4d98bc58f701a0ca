// The output folder's lock and the reclaiming of staging folders (io/staged_directory.h): stale
// staging folders go, only the folder's own; a second writer refuses naming the first; the lock
// goes with its owner, and a lock file nobody holds blocks nothing.
#include "io/staged_directory.h"

#include <unistd.h>

#include <fstream>
#include <string>

#include <gtest/gtest.h>

namespace radbake {
namespace {
namespace fs = std::filesystem;

fs::path fresh_dir(const char* name) {
  const fs::path d = fs::temp_directory_path() / (std::string("radbake-staged-") + name + "-" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

void make_folder_with_a_file(const fs::path& p) {
  fs::create_directories(p);
  std::ofstream(p / "patches.csv") << "half a bake\n";
}

TEST(StagedDirectory, ReclaimsTheFoldersStaleStagingFoldersAndNoOthers) {
  const fs::path d = fresh_dir("reclaim");
  for (const char* name : {".out.staging-a1B2c3", ".out.staging-XyZ789", ".out.staging-000000"})
    make_folder_with_a_file(d / name);
  // Not out's: another folder's, a name mkdtemp would not make, and the output's own content.
  for (const char* name : {".out2.staging-a1B2c3", ".out.staging-a1B2c3d", ".out.staging-a1.2c3", "out.staging-a1B2c3"})
    make_folder_with_a_file(d / name);
  make_folder_with_a_file(d / "out");
  {
    StagedDirectory s(d / "out");
    EXPECT_EQ(s.reclaimed(), 3u);
    EXPECT_TRUE(fs::is_directory(s.path()));
  }
  for (const char* name : {".out.staging-a1B2c3", ".out.staging-XyZ789", ".out.staging-000000"})
    EXPECT_FALSE(fs::exists(d / name)) << name;
  for (const char* name : {".out2.staging-a1B2c3", ".out.staging-a1B2c3d", ".out.staging-a1.2c3", "out.staging-a1B2c3", "out"})
    EXPECT_TRUE(fs::exists(d / name / "patches.csv")) << name;
  fs::remove_all(d);
}

TEST(StagedDirectory, ASecondWriterRefusesNamingTheFirstAndLeavesItsStagingFolder) {
  const fs::path d = fresh_dir("second");
  StagedDirectory first(d / "out");
  const fs::path lock = staging_lock_path(d / "out");
  EXPECT_EQ(lock, d / ".out.lock");
  std::string refusal;
  try {
    StagedDirectory second(d / "out");
  } catch (const std::runtime_error& e) {
    refusal = e.what();
  }
  const std::string expected = "another bake into " + (d / "out").string() + " is running (pid " + std::to_string(::getpid()) +
                               ", started ";
  EXPECT_EQ(refusal.substr(0, expected.size()), expected) << refusal;
  EXPECT_NE(refusal.find("radbake_io_tests"), std::string::npos) << refusal;  // the first's command
  EXPECT_NE(refusal.find("; wait for it to end, or stop it"), std::string::npos) << refusal;
  EXPECT_TRUE(fs::is_directory(first.path()));
  fs::remove_all(d);
}

TEST(StagedDirectory, TheLockGoesWithItsOwnerOnEveryPath) {
  const fs::path d = fresh_dir("release");
  const fs::path lock = staging_lock_path(d / "out");
  {
    StagedDirectory s(d / "out");
    EXPECT_TRUE(fs::exists(lock));
  }  // abandoned
  EXPECT_FALSE(fs::exists(lock));
  {
    StagedDirectory s(d / "out");
    s.commit();
    EXPECT_TRUE(fs::exists(lock));  // held until the owner is done
  }
  EXPECT_FALSE(fs::exists(lock));
  EXPECT_TRUE(fs::is_directory(d / "out"));
  fs::remove_all(d);
}

TEST(StagedDirectory, ALockFileNobodyHoldsBlocksNothing) {
  const fs::path d = fresh_dir("stale-lock");
  std::ofstream(staging_lock_path(d / "out")) << "pid 999999\nstarted long ago\n";  // its bake was SIGKILLed
  make_folder_with_a_file(d / ".out.staging-k1ll3d");
  StagedDirectory s(d / "out");
  EXPECT_EQ(s.reclaimed(), 1u);
  fs::remove_all(d);
}

TEST(StagedDirectory, MadeFoldersGoAgainWithTheLockFile) {
  const fs::path d = fresh_dir("made");
  { StagedDirectory s(d / "renders" / "room" / "out"); }
  EXPECT_FALSE(fs::exists(d / "renders"));
  fs::remove_all(d);
}

}  // namespace
}  // namespace radbake
