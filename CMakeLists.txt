cmake_minimum_required(VERSION 3.25)
project(radbake VERSION 0.1.0 DESCRIPTION "Radiosity lightmap baking with the solve on a small board" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(RADBAKE_BUILD_HOST "Build the host tool and library" ON)
option(RADBAKE_BUILD_TESTS "Build the tests" ON)
option(RADBAKE_BUILD_BENCHMARKS "Build the Google Benchmark targets" ON)
option(RADBAKE_BUILD_FUZZERS "Build the libFuzzer targets (clang)" OFF)
option(RADBAKE_UNITY_BUILD "Compile the host's and the tests' files in batches (unity build)" ON)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(RadbakeWarnings)
include(RadbakeTestTools)

# The real files under ../shared/scenes are read in place by the tests, never copied into the project.
set(RADBAKE_SHARED_SCENES "${CMAKE_SOURCE_DIR}/../shared/scenes" CACHE PATH
    "Scenes written elsewhere (shared/scenes beside the project), read in place by the tests")

add_subdirectory(shared)
add_subdirectory(firmware)
add_subdirectory(boards)

if(RADBAKE_BUILD_HOST)
  # The host's libraries, the tests and the benchmarks are compiled in batches of 16 files (unity
  # build; a test folder whose files still repeat each other's local names opts out), not
  # firmware/ and boards/, whose stack bound reads each function's .su beside its own object. Most of
  # a host file's compile time is the same headers (nlohmann-json, GLM) instantiated again: under the
  # sanitizers host/bake's files take 41 s of CPU in two batches where they took 110 s one by one,
  # and CI builds everything twice on two cores. So a name in one file's anonymous namespace must not
  # repeat another's in its library: where two files need the same helper, one header serves both.
  set(CMAKE_UNITY_BUILD ${RADBAKE_UNITY_BUILD})
  set(CMAKE_UNITY_BUILD_BATCH_SIZE 16)
  if(RADBAKE_BUILD_TESTS)
    # Before host/, although its folders register no tests since they moved to tests/: CMake writes
    # each folder's CTestTestfile only where testing is on, so a build tree from before the move
    # would otherwise keep running the old test binaries registered in build/*/host/.
    enable_testing()
  endif()
  add_subdirectory(host)
  if(RADBAKE_BUILD_BENCHMARKS)
    add_subdirectory(bench)
  endif()
  if(RADBAKE_BUILD_TESTS)
    add_subdirectory(tests)
  endif()
endif()

# After host/: the host's fuzz targets link its libraries.
if(RADBAKE_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()
