// A test that needs something from outside the project (qemu-system-arm, a cross-built image, node)
// skips without it when a developer runs it by hand, saying why. Under scripts/test, which has just
// installed and built everything (it sets RADBAKE_REQUIRE_TEST_TOOLS=1), the same test fails
// instead: a test skipped there means the setup did not set up, and CI must not pass it by.
#pragma once

#include <cstdlib>
#include <cstring>
#include <string>

#include <gtest/gtest.h>

namespace radbake::testing {

inline bool test_tools_required() {
  const char* v = std::getenv("RADBAKE_REQUIRE_TEST_TOOLS");
  return v != nullptr && *v != '\0' && std::strcmp(v, "0") != 0;
}

}  // namespace radbake::testing

// Skips (or, under scripts/test, fails) the current test with `why` when `why` is not empty.
#define RADBAKE_SKIP_FOR_MISSING_TOOL(why_expression)                                                       \
  do {                                                                                                      \
    const std::string radbake_why_ = (why_expression);                                                      \
    if (radbake_why_.empty()) break;                                                                        \
    if (::radbake::testing::test_tools_required())                                                          \
      GTEST_FAIL() << radbake_why_ << " (RADBAKE_REQUIRE_TEST_TOOLS is set, as scripts/test sets it after " \
                   << "scripts/setup: every tool a test needs must be there)";                              \
    GTEST_SKIP() << radbake_why_;                                                                           \
  } while (0)
