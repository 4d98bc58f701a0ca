# Exact form-factor kernels: Howell's catalogue closed forms (the test oracles), the point-to-polygon
# contour formula and the polygon-to-polygon double contour integral. Users include
# "formfactor/exact/polygon_to_polygon.h" and friends.
#
# Debian's libglm-dev ships a CMake package (/usr/share/cmake/glm/glmConfig.cmake) with the
# header-only imported target glm::glm; its include directory is /usr/include.
find_package(glm CONFIG REQUIRED)

add_library(radbake_ff_exact STATIC
  howell.cpp
  axis_rectangles.cpp
  gauss_legendre.cpp
  polygon_plane.cpp
  half_space_clip.cpp
  point_to_polygon.cpp
  edge_pair_integral.cpp
  prepared_polygon.cpp
  polygon_to_polygon.cpp
)
add_library(radbake::ff_exact ALIAS radbake_ff_exact)
radbake_host_include_root(radbake_ff_exact formfactor)
# Public: the polygon spans in the headers are std::span<const glm::dvec3>.
target_link_libraries(radbake_ff_exact PUBLIC glm::glm)
target_compile_features(radbake_ff_exact PUBLIC cxx_std_20)
radbake_warnings(radbake_ff_exact)
