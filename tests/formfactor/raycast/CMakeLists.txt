# The tests reach the internal headers (sampler, random numbers, Embree scene) as well as the API.
find_package(embree 3 CONFIG REQUIRED)
radbake_test_binary(ff_raycast
  SOURCES occlusion_scene_test.cpp polygon_sampler_test.cpp pair_random_test.cpp raycast_howell_test.cpp
          raycast_occluder_test.cpp raycast_reciprocity_test.cpp raycast_convergence_test.cpp raycast_threads_test.cpp
  LINKS radbake_ff_raycast radbake_ff_exact embree)
target_include_directories(radbake_ff_raycast_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../hemicube)
