# The bake: the stages from a scene file to lightmaps, joined, with the stage rule and the report.
find_package(nlohmann_json 3 REQUIRED)
add_library(radbake_bake STATIC
  quality.cpp
  solve_problem.cpp
  target_connection.cpp
  bake_state.cpp
  patch_table.cpp
  display_stage.cpp
  baker.cpp
)
add_library(radbake::bake ALIAS radbake_bake)
target_include_directories(radbake_bake PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(radbake_bake PUBLIC radbake_host radbake_formfactor radbake_scene nlohmann_json::nlohmann_json
                      PRIVATE radbake_display radbake_lightmap radbake_render radbake_export radbake_image)
radbake_warnings(radbake_bake)
