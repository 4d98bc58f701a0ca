# Ray-cast form factors with Embree 3: exact unoccluded point-to-polygon kernels (from
# formfactor/exact) weighted by shadow-ray visibility, each unordered pair once. Users include
# "formfactor/raycast/raycast.h".
#
# Debian's libembree-dev (3.13.5) ships a CMake package, /usr/lib/x86_64-linux-gnu/cmake/
# embree-3.13.5/embree-config.cmake, with the imported shared target `embree` (headers in
# /usr/include/embree3); its config calls find_package(TBB), which libtbb-dev (a dependency of
# libembree-dev) provides. Built with ray masks, filter functions and 4/8/16-wide packets on.
find_package(glm CONFIG REQUIRED)
find_package(embree 3 CONFIG REQUIRED)
find_package(Threads REQUIRED)

add_library(radbake_ff_raycast STATIC
  raycast.cpp
  pair_estimator.cpp
  occlusion_scene.cpp
  polygon_sampler.cpp
)
add_library(radbake::ff_raycast ALIAS radbake_ff_raycast)
radbake_host_include_root(radbake_ff_raycast formfactor)
# Embree and the exact kernels appear only in the internal headers, so they stay private (a static
# library's private link dependencies are still carried to the final link).
target_link_libraries(radbake_ff_raycast PUBLIC glm::glm PRIVATE radbake_ff_rows radbake_ff_exact embree Threads::Threads)
target_compile_features(radbake_ff_raycast PUBLIC cxx_std_20)
radbake_warnings(radbake_ff_raycast)
