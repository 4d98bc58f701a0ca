# radbake bench: its library parts on hand-made inputs (own binary), and the command end to end.
radbake_test_binary(bench
  SOURCES pareto_test.cpp field_error_test.cpp bench_table_test.cpp patch_field_test.cpp view_difference_test.cpp
          reference_view_test.cpp surface_means_test.cpp element_sweep_test.cpp
  LINKS radbake_benchsweep radbake_render)

# The quick sweep as CI runs it: the command works and writes a CSV with the header and one row per
# point (its figures are not asserted: they are measurements).
set(_bench_out ${CMAKE_CURRENT_BINARY_DIR}/bench-quick)
add_test(NAME cli_bench_quick_sweep_runs
  COMMAND radbake bench ${PROJECT_SOURCE_DIR}/scenes/cornell-box.obj --quick --out ${_bench_out})
set_tests_properties(cli_bench_quick_sweep_runs PROPERTIES FIXTURES_SETUP bench_quick TIMEOUT 120)
add_test(NAME cli_bench_quick_sweep_writes_the_csv
  COMMAND ${CMAKE_COMMAND} -DCSV=${_bench_out}/bench.csv -DROWS=4 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_bench_csv.cmake)
set_tests_properties(cli_bench_quick_sweep_writes_the_csv PROPERTIES FIXTURES_REQUIRED bench_quick)

# On a furnished room the quick sweep also compares each point's surfaces with the room's reference
# beside the scene (scenes/long-room.reference.json): 4 points × the room's 16 surfaces.
set(_room_out ${CMAKE_CURRENT_BINARY_DIR}/bench-quick-room)
add_test(NAME cli_bench_quick_sweep_on_a_room_runs
  COMMAND radbake bench ${PROJECT_SOURCE_DIR}/scenes/long-room.obj --quick --out ${_room_out})
set_tests_properties(cli_bench_quick_sweep_on_a_room_runs PROPERTIES FIXTURES_SETUP bench_quick_room TIMEOUT 120)
add_test(NAME cli_bench_quick_sweep_on_a_room_writes_its_surfaces
  COMMAND ${CMAKE_COMMAND} -DCSV=${_room_out}/reference-surfaces.csv -DROWS=64 -P
          ${CMAKE_CURRENT_SOURCE_DIR}/check_reference_surfaces.cmake)
set_tests_properties(cli_bench_quick_sweep_on_a_room_writes_its_surfaces PROPERTIES FIXTURES_REQUIRED bench_quick_room)
