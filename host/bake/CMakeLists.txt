# The bake: the stages from a scene file to lightmaps (bake/stage.h; each registered in its own
# file in stages/, calling the stage functions of *_stage.cpp, which the other commands share), the
# stage rule, and the Baker that runs them.
find_package(nlohmann_json 3 REQUIRED)
add_library(radbake_bake STATIC
  quality.cpp
  lightmap_settings.cpp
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
  element_stage.cpp
  display_lightmap.cpp
  display_stage.cpp
  bake_report.cpp
  stage.cpp
  baker.cpp
)
add_library(radbake::bake ALIAS radbake_bake)
radbake_host_include_root(radbake_bake bake)
target_link_libraries(radbake_bake PUBLIC radbake_target radbake_formfactor radbake_scene radbake_fixed radbake_io nlohmann_json::nlohmann_json
                      PRIVATE radbake_display radbake_lightmap radbake_render radbake_export radbake_image)
radbake_warnings(radbake_bake)

# The stages register themselves from their files and nothing else names them: hence the glob (a
# new stage is a new file in stages/, nothing more), and objects that every program linking
# radbake_bake links directly, as an archive's member that nothing refers to would be left out.
file(GLOB radbake_bake_stage_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/stages/*.cpp)
add_library(radbake_bake_stages OBJECT ${radbake_bake_stage_sources})
target_include_directories(radbake_bake_stages PRIVATE ${PROJECT_BINARY_DIR}/include-roots/bake)
target_link_libraries(radbake_bake_stages PRIVATE radbake_target radbake_formfactor radbake_scene radbake_fixed radbake_io
                      nlohmann_json::nlohmann_json radbake_display radbake_lightmap radbake_render radbake_export radbake_image)
target_compile_features(radbake_bake_stages PRIVATE cxx_std_20)
radbake_warnings(radbake_bake_stages)
target_sources(radbake_bake INTERFACE $<TARGET_OBJECTS:radbake_bake_stages>)
