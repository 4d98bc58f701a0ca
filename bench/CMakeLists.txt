find_package(benchmark REQUIRED)

# Speed and convergence figures live here, never in timed tests.
add_executable(radbake_bench main.cpp solver_bench.cpp link_bench.cpp formfactor_bench.cpp visibility_bench.cpp bake_bench.cpp)
target_link_libraries(radbake_bench PRIVATE radbake_bake radbake_analytic radbake_reference radbake_formfactor benchmark::benchmark)
# The noisy-link benchmark damages bytes with the tests' fault transport (tests/support).
if(TARGET radbake_test_support)
  target_sources(radbake_bench PRIVATE noisy_link_bench.cpp)
  target_link_libraries(radbake_bench PRIVATE radbake_test_support)
endif()
target_include_directories(radbake_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
radbake_warnings(radbake_bench)
# The form-factor benchmarks measure Embree's raw packet rate through the ray caster's own scene
# (formfactor/raycast/occlusion_scene.h, whose header includes Embree's), on the project's Cornell box.
find_package(embree 3 CONFIG REQUIRED)
target_link_libraries(radbake_bench PRIVATE embree)
target_compile_definitions(radbake_bench PRIVATE RADBAKE_PROJECT_SCENES="${PROJECT_SOURCE_DIR}/scenes")

# Fixed work for callgrind's instruction counts (scripts/bench-instructions).
add_executable(radbake_count_updates count_updates.cpp)
target_link_libraries(radbake_count_updates PRIVATE radbake_fixed radbake_analytic)
radbake_warnings(radbake_count_updates)

# The furnished rooms' references (scripts/room-reference writes scenes/*.reference.json with it):
# minutes of form factors, so a tool and not a test.
find_package(CLI11 REQUIRED)
add_executable(radbake_room_reference room_reference.cpp)
target_link_libraries(radbake_room_reference PRIVATE radbake_benchsweep CLI11::CLI11)
radbake_warnings(radbake_room_reference)
