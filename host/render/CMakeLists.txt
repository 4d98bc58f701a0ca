# The rendered view: a software rasteriser, the camera it looks through and the checks on where
# that camera stands. Users include "render/...".
find_package(glm CONFIG REQUIRED)

add_library(radbake_render STATIC
  view_camera.cpp
  view_triangles.cpp
  camera_placement.cpp
  choose_camera.cpp
  rasteriser.cpp
)
add_library(radbake::render ALIAS radbake_render)
radbake_host_include_root(radbake_render render)
target_link_libraries(radbake_render PUBLIC radbake_scene radbake_image glm::glm)
radbake_warnings(radbake_render)
