# With the scene builders of hemicube/ and the shadowed-squares oracle of raycast/.
radbake_test_binary(ff_high
  SOURCES blocker_index_test.cpp high_unoccluded_test.cpp high_occluder_test.cpp high_closed_box_test.cpp
          high_method_key_test.cpp high_cornell_files_test.cpp high_clip_test.cpp
  LINKS radbake_ff_high radbake_ff_exact radbake_ff_raycast radbake_formfactor)
target_include_directories(radbake_ff_high_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../hemicube ${CMAKE_CURRENT_SOURCE_DIR}/../raycast)
