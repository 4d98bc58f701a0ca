#include <fstream>
#include <sstream>
#include <system_error>
#include <vector>

#include <gtest/gtest.h>
#include <unistd.h>

#include "test_support.h"

namespace radbake::scene::testing {

namespace {

// Removes every directory handed out when the test process ends.
struct Created {
  std::vector<std::filesystem::path> dirs;
  ~Created() {
    for (const auto& dir : dirs) {
      std::error_code ignored;
      std::filesystem::remove_all(dir, ignored);
    }
  }
};
Created created;

}  // namespace

std::filesystem::path fresh_temp_dir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::string name = std::string("radbake-scene-") +
                           (info ? info->test_suite_name() + std::string("-") + info->name() : "x") + "-" +
                           std::to_string(::getpid()) + "-" + std::to_string(created.dirs.size());
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  created.dirs.push_back(dir);
  return dir;
}

std::filesystem::path write_file(const std::filesystem::path& dir, const std::string& name, const std::string& text) {
  const std::filesystem::path path = dir / name;
  std::ofstream out(path, std::ios::binary);
  out << text;
  return path;
}

std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  EXPECT_TRUE(in) << path;
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::vector<Diagnostic> find(const std::vector<Diagnostic>& all, Action action, std::string_view fragment) {
  std::vector<Diagnostic> out;
  for (const Diagnostic& d : all) {
    if (d.action == action && d.message.find(fragment) != std::string::npos) out.push_back(d);
  }
  return out;
}

std::string listing(const std::vector<Diagnostic>& all) {
  std::string text;
  for (const Diagnostic& d : all) text += to_string(d) + "\n";
  return text;
}

}  // namespace radbake::scene::testing
