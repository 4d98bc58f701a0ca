radbake_test_binary(ff_hemicube
  SOURCES delta_factors_test.cpp face_raster_test.cpp hemicube_howell_test.cpp hemicube_closed_box_test.cpp
          hemicube_occluder_test.cpp hemicube_convergence_test.cpp hemicube_threads_test.cpp
  LINKS radbake_ff_hemicube radbake_ff_exact)
