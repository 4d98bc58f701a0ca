# The tests' one convention (README, "Tests"): every test is under tests/, in the folder named after
# the code it tests (tests/scene tests host/scene, tests/firmware tests firmware/), or, for tests of
# the system across libraries, after what they prove (tests/stability, tests/qemu, tests/cli). Each
# folder's CMakeLists.txt lists its files by hand (no globs: a file left out is a visible line) and
# builds its GoogleTest binary with radbake_test_binary.
find_package(GTest REQUIRED)
include(GoogleTest)

# radbake_test_binary(<name> SOURCES <file>... LINKS <target>... [PROPERTIES <ctest properties>...]):
# the binary radbake_<name>_tests from the calling folder's files, linked to what it tests and to
# GoogleTest's main, its tests registered with CTest one by one. The calling folder and tests/ are
# its include roots ("support/...", and the folder's own helpers by name).
function(radbake_test_binary name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "SOURCES;LINKS;PROPERTIES")
  set(binary radbake_${name}_tests)
  add_executable(${binary} ${arg_SOURCES})
  target_include_directories(${binary} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests)
  target_link_libraries(${binary} PRIVATE ${arg_LINKS} GTest::gtest_main)
  target_compile_definitions(${binary} PRIVATE RADBAKE_PROJECT_SCENES="${PROJECT_SOURCE_DIR}/scenes"
                             RADBAKE_SHARED_SCENES="${RADBAKE_SHARED_SCENES}")
  radbake_warnings(${binary})
  if(arg_PROPERTIES)
    gtest_discover_tests(${binary} DISCOVERY_TIMEOUT 60 PROPERTIES ${arg_PROPERTIES})
  else()
    gtest_discover_tests(${binary} DISCOVERY_TIMEOUT 60)
  endif()
endfunction()
