# The bake: the stages from a scene file to lightmaps (one file each: *_stage.cpp, with their parts of
# the report), the stage rule, and the Baker that runs them.
find_package(nlohmann_json 3 REQUIRED)
add_library(radbake_bake STATIC
  quality.cpp
  resolved_settings.cpp
  solve_problem.cpp
  target_connection.cpp
  capacity_check.cpp
  output_inputs.cpp
  bake_state.cpp
  stage_rule.cpp
  stage_log.cpp
  patch_table.cpp
  scene_stage.cpp
  form_factor_stage.cpp
  quantise_stage.cpp
  link_report.cpp
  solve_stage.cpp
  display_stage.cpp
  bake_report.cpp
  baker.cpp
)
add_library(radbake::bake ALIAS radbake_bake)
radbake_host_include_root(radbake_bake bake)
target_link_libraries(radbake_bake PUBLIC radbake_target radbake_formfactor radbake_scene radbake_fixed radbake_io nlohmann_json::nlohmann_json
                      PRIVATE radbake_display radbake_lightmap radbake_render radbake_export radbake_image)
radbake_warnings(radbake_bake)
