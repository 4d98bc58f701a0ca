# The exact kernels against Howell's catalogue and each other.
radbake_test_binary(ff_exact
  SOURCES howell_test.cpp axis_rectangles_test.cpp gauss_legendre_test.cpp half_space_clip_test.cpp
          point_to_polygon_test.cpp edge_pair_integral_test.cpp polygon_to_polygon_test.cpp cornell_shell_test.cpp
  LINKS radbake_ff_exact)
