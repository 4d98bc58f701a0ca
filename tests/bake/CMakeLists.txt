# The bake end to end (host/bake): its own binary, since each test runs the emulator board.
add_executable(radbake_bake_tests baker_test.cpp ${CMAKE_CURRENT_SOURCE_DIR}/../scene/temp_dir.cpp)
target_include_directories(radbake_bake_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../scene)
target_link_libraries(radbake_bake_tests PRIVATE radbake_bake GTest::gtest_main)
target_compile_definitions(radbake_bake_tests PRIVATE RADBAKE_SHARED_SCENES="${RADBAKE_SHARED_SCENES}"
                           RADBAKE_PROJECT_SCENES="${PROJECT_SOURCE_DIR}/scenes")
radbake_warnings(radbake_bake_tests)
# One QEMU at a time (tests/qemu): one of these tests runs the Cortex-M3 image.
gtest_discover_tests(radbake_bake_tests DISCOVERY_TIMEOUT 60 PROPERTIES RESOURCE_LOCK qemu)
