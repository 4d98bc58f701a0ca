# Lightmaps: an atlas of per-surface charts for a patch mesh, and the bake of a solve into it.
find_package(glm CONFIG REQUIRED)

add_library(radbake_lightmap STATIC
  chart_frame.cpp
  chart_grouping.cpp
  shelf_packer.cpp
  nearest_texel.cpp
  patch_interpolation.cpp
  atlas.cpp
  bake.cpp
  scene_uv_layout.cpp
)
add_library(radbake::lightmap ALIAS radbake_lightmap)
radbake_host_include_root(radbake_lightmap lightmap)
target_link_libraries(radbake_lightmap PUBLIC radbake_scene radbake_image glm::glm)
radbake_warnings(radbake_lightmap)
