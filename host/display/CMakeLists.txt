# Display: patch radiosity carried to the mesh's vertices. Users include "display/...".
find_package(glm CONFIG REQUIRED)

add_library(radbake_display STATIC vertex_radiosity.cpp)
add_library(radbake::display ALIAS radbake_display)
radbake_host_include_root(radbake_display display)
target_link_libraries(radbake_display PUBLIC radbake_scene glm::glm)
radbake_warnings(radbake_display)
