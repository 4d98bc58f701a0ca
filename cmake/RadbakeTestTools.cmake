# Tests that need a tool from outside the project (QEMU, a kernel, node, the cross compiler) are left
# out, with a warning, when a developer configures without it. scripts/test has just installed
# everything (scripts/setup) and sets RADBAKE_REQUIRE_TEST_TOOLS=1: there a missing tool stops the
# configure, naming it, so no test silently disappears from CI. (The tests' run-time checks do the
# same: tests/support/missing_tool.h.) Read from the environment at every configure, not cached.
function(radbake_test_tool_missing what)
  if("$ENV{RADBAKE_REQUIRE_TEST_TOOLS}" AND NOT "$ENV{RADBAKE_REQUIRE_TEST_TOOLS}" STREQUAL "0")
    message(FATAL_ERROR "${what} is missing, and RADBAKE_REQUIRE_TEST_TOOLS is set (scripts/test): "
                        "scripts/setup should have installed it (scripts/packages.txt)")
  endif()
  message(WARNING "${what} is missing: the tests that need it are left out")
endfunction()
