# Hemicube form factors (Cohen and Greenberg 1985), rasterised on the CPU. Users include
# "formfactor/hemicube/hemicube.h". The exact kernels give the delta factors (each pixel's exact
# point-to-square factor) and, in the tests, the oracles.
find_package(glm CONFIG REQUIRED)
find_package(Threads REQUIRED)

add_library(radbake_ff_hemicube STATIC
  hemicube.cpp
  hemicube_renderer.cpp
  hemicube_faces.cpp
  face_raster.cpp
  delta_factors.cpp
  matrix_checks.cpp
)
add_library(radbake::ff_hemicube ALIAS radbake_ff_hemicube)
radbake_host_include_root(radbake_ff_hemicube formfactor)
target_link_libraries(radbake_ff_hemicube PUBLIC glm::glm PRIVATE radbake_ff_rows radbake_ff_exact Threads::Threads)
target_compile_features(radbake_ff_hemicube PUBLIC cxx_std_20)
radbake_warnings(radbake_ff_hemicube)
