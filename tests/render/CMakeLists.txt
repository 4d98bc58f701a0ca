radbake_test_binary(render SOURCES view_camera_test.cpp rasteriser_test.cpp choose_camera_test.cpp
                    LINKS radbake_render radbake_display)
