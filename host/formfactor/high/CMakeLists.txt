# The accurate (`high`) method: exact unoccluded factors from formfactor/exact, times a visibility
# from formfactor/raycast's Embree rays only where a conservative blocker test says something may
# stand between the pair. Users include "formfactor/high/high.h".
find_package(glm CONFIG REQUIRED)
find_package(embree 3 CONFIG REQUIRED)

add_library(radbake_ff_high STATIC high.cpp blocker_index.cpp shadow_clip.cpp clipped_visibility.cpp)
add_library(radbake::ff_high ALIAS radbake_ff_high)
radbake_host_include_root(radbake_ff_high formfactor)
# The exact kernel's quadrature is in the public options; the ray caster's internals and Embree are not.
target_link_libraries(radbake_ff_high PUBLIC radbake_ff_exact glm::glm PRIVATE radbake_ff_raycast radbake_ff_rows embree)
target_compile_features(radbake_ff_high PUBLIC cxx_std_20)
radbake_warnings(radbake_ff_high)
