find_package(benchmark REQUIRED)

# Speed and convergence figures live here, never in timed tests.
add_executable(radbake_bench main.cpp solver_bench.cpp link_bench.cpp formfactor_bench.cpp bake_bench.cpp)
target_link_libraries(radbake_bench PRIVATE radbake_bake radbake_host radbake_formfactor benchmark::benchmark)
target_include_directories(radbake_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
radbake_warnings(radbake_bench)

# Fixed work for callgrind's instruction counts (scripts/bench-instructions).
add_executable(radbake_count_updates count_updates.cpp)
target_link_libraries(radbake_count_updates PRIVATE radbake_host)
radbake_warnings(radbake_count_updates)
