// Helpers for the scene tests: where the scenes are, temporary files, picking diagnostics.
#pragma once

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec3.hpp>
#include <gtest/gtest.h>

#include "scene/diagnostic.h"

namespace radbake::scene::testing {

// The real files under ../shared/scenes, read in place (RADBAKE_SHARED_SCENES).
inline std::filesystem::path shared_scene(std::string_view name) { return std::filesystem::path(RADBAKE_SHARED_SCENES) / name; }
// The project's own scenes/ (RADBAKE_PROJECT_SCENES).
inline std::filesystem::path project_scene(std::string_view name) { return std::filesystem::path(RADBAKE_PROJECT_SCENES) / name; }

// A fresh, empty directory for the running test (tests run as parallel processes), removed when
// the test process ends.
std::filesystem::path fresh_temp_dir();
// Writes `text` to dir/name and returns the path.
std::filesystem::path write_file(const std::filesystem::path& dir, const std::string& name, const std::string& text);
// The bytes of a file (for load_scene(InMemoryScene)); a test failure when it cannot be read.
std::string read_file(const std::filesystem::path& path);

// The diagnostics with this action whose message contains `fragment`.
std::vector<Diagnostic> find(const std::vector<Diagnostic>& all, Action action, std::string_view fragment);
// All diagnostics, one per line, for failure messages.
std::string listing(const std::vector<Diagnostic>& all);

// tinyobjloader's own number parser can be one unit in the last place off strtod: compare
// values read from a file to 1e-15 relative.
inline ::testing::AssertionResult near_rgb(const glm::dvec3& actual, const glm::dvec3& expected) {
  auto close = [](double a, double e) { return std::abs(a - e) <= 1e-15 * std::max(1.0, std::abs(e)); };
  if (close(actual.x, expected.x) && close(actual.y, expected.y) && close(actual.z, expected.z))
    return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "(" << actual.x << ", " << actual.y << ", " << actual.z << ") is not (" << expected.x
                                       << ", " << expected.y << ", " << expected.z << ")";
}

}  // namespace radbake::scene::testing
