# Form factors: the folder's own parts (the cache, culling), then one folder per method. The scene
# builders in hemicube/ff_test_scenes.h serve every method's tests.
radbake_test_binary(formfactor SOURCES cache_test.cpp cull_test.cpp element_rows_test.cpp LINKS radbake_formfactor)
target_include_directories(radbake_formfactor_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/hemicube)

add_subdirectory(exact)
add_subdirectory(hemicube)
add_subdirectory(raycast)
add_subdirectory(high)
