# The bake end to end (host/bake): its own binary, since each test runs the emulator board.
# One QEMU at a time (tests/qemu): one of these tests runs the Cortex-M3 image.
radbake_test_binary(bake SOURCES baker_test.cpp form_factor_stage_test.cpp bake_report_test.cpp white_walls_test.cpp surfaces_test.cpp textures_test.cpp
                    capacity_check_test.cpp stage_test.cpp link_report_test.cpp elements_bake_test.cpp contact_grading_test.cpp LINKS radbake_bake radbake_scene_test_support
                    PROPERTIES RESOURCE_LOCK qemu)

# A stage added as a new one is, in its own binary: every bake there runs it.
radbake_test_binary(added_stage SOURCES added_stage_test.cpp LINKS radbake_bake radbake_scene_test_support
                    PROPERTIES RESOURCE_LOCK qemu)
# The lightmap's flags through the bake (--texels-per-unit, --lightmap-max-size, --uv scene).
find_package(TinyGLTF REQUIRED)
radbake_test_binary(lightmap_flags SOURCES lightmap_flags_test.cpp
                    LINKS radbake_bake radbake_display radbake_image radbake_scene_test_support TinyGLTF::TinyGLTF
                    PROPERTIES RESOURCE_LOCK qemu)

# `bake --count-instructions` on the Cortex-M images under QEMU (skipped without them).
radbake_test_binary(counted_bake SOURCES counted_bake_test.cpp LINKS radbake_bake radbake_scene_test_support
                    PROPERTIES TIMEOUT 300 RESOURCE_LOCK qemu)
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
radbake_test_binary(exit_paths SOURCES exit_paths_test.cpp LINKS radbake_bake radbake_scene_test_support
                    PROPERTIES TIMEOUT 300 RESOURCE_LOCK qemu)
target_compile_definitions(radbake_exit_paths_tests PRIVATE RADBAKE_CLI="$<TARGET_FILE:radbake>"
                           RADBAKE_EXIT_PATHS_CACHE="${CMAKE_CURRENT_BINARY_DIR}/exit-paths-cache")
add_dependencies(radbake_exit_paths_tests radbake)
