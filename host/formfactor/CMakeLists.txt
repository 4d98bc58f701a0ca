# Form factors: the methods, each its own library, and what joins them to the mesher.
find_package(glm CONFIG REQUIRED)
add_subdirectory(exact)

# Rows of a matrix over threads, for every method that fills one row by row.
find_package(Threads REQUIRED)
add_library(radbake_ff_rows STATIC row_scheduler.cpp)
radbake_host_include_root(radbake_ff_rows formfactor)
target_link_libraries(radbake_ff_rows PRIVATE Threads::Threads)
radbake_warnings(radbake_ff_rows)

add_subdirectory(hemicube)
add_subdirectory(raycast)
add_subdirectory(high)

add_library(radbake_formfactor STATIC from_mesh.cpp exact_matrix.cpp matrix_stats.cpp cache.cpp method.cpp cull.cpp element_rows.cpp)
add_library(radbake::formfactor ALIAS radbake_formfactor)
radbake_host_include_root(radbake_formfactor formfactor)
target_link_libraries(radbake_formfactor PUBLIC radbake_scene radbake_ff_exact radbake_ff_hemicube radbake_ff_raycast radbake_ff_high radbake_io glm::glm
                      PRIVATE radbake_ff_rows)
radbake_warnings(radbake_formfactor)
