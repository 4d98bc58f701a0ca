# One library per host/ folder (as pico-sdk has one per component), each with its own include root.
#
# Code includes a host header by its folder: #include "scene/mesher.h". If every library exported
# host/ as its include directory, any file could include any folder's headers without linking that
# folder's library, and the link lines would say nothing about what depends on what. So each
# library's include root is a folder in the build tree holding one link, <folder> -> host/<folder>:
# a file sees "scene/..." only when its target links radbake_scene (directly or through a library
# that does), and the link lines are the dependency graph the compiler checks.

# radbake_host_library(<folder> [<source>...]): the static library radbake_<folder> (alias
# radbake::<folder>) from host/<folder>, with that folder as its include root. Sub-folders that are
# libraries of their own (formfactor/exact, ...) call radbake_host_include_root with the parent.
function(radbake_host_library folder)
  add_library(radbake_${folder} STATIC ${ARGN})
  add_library(radbake::${folder} ALIAS radbake_${folder})
  radbake_host_include_root(radbake_${folder} ${folder})
  target_compile_features(radbake_${folder} PUBLIC cxx_std_20)
  radbake_warnings(radbake_${folder})
endfunction()

# radbake_host_include_root(<target> <folder>): <target>'s users may include "<folder>/...".
function(radbake_host_include_root target folder)
  set(root ${PROJECT_BINARY_DIR}/include-roots/${folder})
  if(NOT IS_SYMLINK ${root}/${folder})
    file(MAKE_DIRECTORY ${root})
    file(CREATE_LINK ${PROJECT_SOURCE_DIR}/host/${folder} ${root}/${folder} SYMBOLIC)
  endif()
  target_include_directories(${target} PUBLIC ${root})
endfunction()
