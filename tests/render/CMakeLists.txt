# One object per file (no unity build, CMakeLists.txt): files here still define local helpers of the
# same name (error_of()); when one shared helper serves them, drop this line.
set(CMAKE_UNITY_BUILD OFF)
radbake_test_binary(render SOURCES view_camera_test.cpp rasteriser_test.cpp choose_camera_test.cpp
                    LINKS radbake_render radbake_display)
