# The bake end to end (host/bake): its own binary, since each test runs the emulator board.
add_executable(radbake_bake_tests baker_test.cpp form_factor_stage_test.cpp ${CMAKE_CURRENT_SOURCE_DIR}/../scene/temp_dir.cpp)
target_include_directories(radbake_bake_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../scene ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(radbake_bake_tests PRIVATE radbake_bake GTest::gtest_main)
target_compile_definitions(radbake_bake_tests PRIVATE RADBAKE_SHARED_SCENES="${RADBAKE_SHARED_SCENES}"
                           RADBAKE_PROJECT_SCENES="${PROJECT_SOURCE_DIR}/scenes")
radbake_warnings(radbake_bake_tests)
# One QEMU at a time (tests/qemu): one of these tests runs the Cortex-M3 image.
gtest_discover_tests(radbake_bake_tests DISCOVERY_TIMEOUT 60 PROPERTIES RESOURCE_LOCK qemu)

# `bake --count-instructions` on the Cortex-M images under QEMU (skipped without them).
add_executable(radbake_counted_bake_tests counted_bake_test.cpp ${CMAKE_CURRENT_SOURCE_DIR}/../scene/temp_dir.cpp)
target_include_directories(radbake_counted_bake_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../scene ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(radbake_counted_bake_tests PRIVATE radbake_bake GTest::gtest_main)
target_compile_definitions(radbake_counted_bake_tests PRIVATE RADBAKE_SHARED_SCENES="${RADBAKE_SHARED_SCENES}"
                           RADBAKE_PROJECT_SCENES="${PROJECT_SOURCE_DIR}/scenes")
radbake_warnings(radbake_counted_bake_tests)
gtest_discover_tests(radbake_counted_bake_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300 RESOURCE_LOCK qemu)
# The flag as a user gives it: refused on the emulator with a non-zero exit and a message naming the
# flag and the target (two tests: CTest checks either the status or the output).
set(_count_args ${PROJECT_SOURCE_DIR}/scenes/cornell-box.obj --out ${CMAKE_CURRENT_BINARY_DIR}/count-x --target emulator
    --count-instructions --quiet)
add_test(NAME cli_bake_count_instructions_refuses_the_emulator COMMAND radbake bake ${_count_args})
set_tests_properties(cli_bake_count_instructions_refuses_the_emulator PROPERTIES WILL_FAIL TRUE)
add_test(NAME cli_bake_count_instructions_names_the_flag_and_the_target COMMAND radbake bake ${_count_args})
set_tests_properties(cli_bake_count_instructions_names_the_flag_and_the_target PROPERTIES
  PASS_REGULAR_EXPRESSION "--count-instructions needs a qemu: target \\(qemu:m3 or qemu:microbit\\); --target 'emulator' is the emulator")

# radbake bake stopped by signals, and its staging folders' lock (issue 19): real radbake processes.
add_executable(radbake_exit_paths_tests exit_paths_test.cpp ${CMAKE_CURRENT_SOURCE_DIR}/../scene/temp_dir.cpp)
target_include_directories(radbake_exit_paths_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../scene ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(radbake_exit_paths_tests PRIVATE radbake_bake GTest::gtest_main)
target_compile_definitions(radbake_exit_paths_tests PRIVATE RADBAKE_CLI="$<TARGET_FILE:radbake>"
                           RADBAKE_EXIT_PATHS_CACHE="${CMAKE_CURRENT_BINARY_DIR}/exit-paths-cache"
                           RADBAKE_SHARED_SCENES="${RADBAKE_SHARED_SCENES}" RADBAKE_PROJECT_SCENES="${PROJECT_SOURCE_DIR}/scenes")
add_dependencies(radbake_exit_paths_tests radbake)
radbake_warnings(radbake_exit_paths_tests)
gtest_discover_tests(radbake_exit_paths_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300 RESOURCE_LOCK qemu)
