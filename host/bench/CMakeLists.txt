# radbake bench as a library: the sweep, the reference and double-precision solve, the error
# metrics (fields and views), the Pareto front, and the CSV, markdown and plot writers (the CLI command only joins them).
find_package(nlohmann_json 3 REQUIRED)
add_library(radbake_benchsweep STATIC
  sweep.cpp
  element_sweep.cpp
  patch_field.cpp
  field_error.cpp
  pareto.cpp
  bench_table.cpp
  run_program.cpp
  bake_point.cpp
  double_solve.cpp
  pareto_plot.cpp
  view_difference.cpp
  reference_view.cpp
  view_comparison.cpp
  surface_means.cpp
)
radbake_host_include_root(radbake_benchsweep bench)
target_link_libraries(radbake_benchsweep PUBLIC radbake_bake radbake_reference radbake_formfactor radbake_scene nlohmann_json::nlohmann_json
                      radbake_render radbake_display radbake_image)
radbake_warnings(radbake_benchsweep)
