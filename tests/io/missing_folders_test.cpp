// Making an output's missing folders as `mkdir -p` does, refusing what cannot be made by name, and
// taking back only what was made (io/missing_folders.h).
#include "io/missing_folders.h"

#include <unistd.h>

#include <fstream>
#include <string>

#include <gtest/gtest.h>

namespace radbake {
namespace {
namespace fs = std::filesystem;

fs::path fresh_dir(const char* name) {
  const fs::path d = fs::temp_directory_path() / (std::string("radbake-") + name + "-" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string refusal(const fs::path& folder, const fs::path& output) {
  try {
    make_missing_folders(folder, output);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(MissingFolders, MakesTheChainOutermostFirstAndNothingThatWasThere) {
  const fs::path d = fresh_dir("chain");
  const std::vector<fs::path> made = make_missing_folders(d / "a" / "b" / "c", d / "a" / "b" / "c" / "out");
  EXPECT_EQ(made, (std::vector<fs::path>{d / "a", d / "a" / "b", d / "a" / "b" / "c"}));
  EXPECT_TRUE(fs::is_directory(d / "a" / "b" / "c"));
  EXPECT_TRUE(make_missing_folders(d / "a" / "b", d / "a" / "b" / "out").empty());  // all there: nothing made
  fs::remove_all(d);
}

TEST(MissingFolders, AFileInTheWayIsNamedAndWhatWasMadeIsTakenBack) {
  const fs::path d = fresh_dir("file");
  fs::create_directories(d / "a");
  std::ofstream(d / "a" / "b") << "x";
  const std::string why = refusal(d / "a" / "b" / "c", d / "a" / "b" / "c" / "room1");
  EXPECT_NE(why.find("cannot make folder " + (d / "a" / "b").string() + " for " + (d / "a" / "b" / "c" / "room1").string() +
                     ": a file is in its place"),
            std::string::npos)
      << why;
  EXPECT_FALSE(fs::exists(d / "a" / "b" / "c"));
  fs::remove_all(d);
}

TEST(MissingFolders, ALinkToNothingIsRefusedNotFollowed) {
  const fs::path d = fresh_dir("link");
  fs::create_symlink(d / "nowhere", d / "renders");
  const std::string why = refusal(d / "renders" / "x", d / "renders" / "x" / "out");
  EXPECT_NE(why.find("cannot make folder " + (d / "renders").string()), std::string::npos) << why;
  EXPECT_NE(why.find("link"), std::string::npos) << why;
  EXPECT_FALSE(fs::exists(d / "nowhere"));
  fs::remove_all(d);
}

TEST(MissingFolders, AFailureInsideTheChainRemovesTheFoldersMadeBeforeIt) {
  const fs::path d = fresh_dir("deep");
  // A name longer than any file system allows (NAME_MAX 255) fails mkdir after "a" was made.
  const fs::path too_long = d / "a" / std::string(300, 'n');
  const std::string why = refusal(too_long / "c", too_long / "c" / "out");
  EXPECT_NE(why.find("cannot make folder " + too_long.string()), std::string::npos) << why;
  EXPECT_NE(why.find("File name too long"), std::string::npos) << why;
  EXPECT_FALSE(fs::exists(d / "a"));
  fs::remove_all(d);
}

TEST(MissingFolders, TakingBackLeavesAFolderSomethingWroteInto) {
  const fs::path d = fresh_dir("back");
  const std::vector<fs::path> made = make_missing_folders(d / "a" / "b", d / "a" / "b" / "out");
  std::ofstream(d / "a" / "kept") << "x";
  remove_made_folders(made);
  EXPECT_FALSE(fs::exists(d / "a" / "b"));
  EXPECT_TRUE(fs::exists(d / "a" / "kept"));
  fs::remove_all(d);
}

}  // namespace
}  // namespace radbake
