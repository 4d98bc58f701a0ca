# Scenes and meshing: OBJ/MTL (tinyobjloader) and glTF 2.0 (tinygltf) into a Scene, then patches.
# Debian 12 ships CMake config files for these three dependencies, and a pkg-config file for stb.
find_package(glm REQUIRED)             # glm::glm (libglm-dev)
find_package(tinyobjloader REQUIRED)   # tinyobjloader::tinyobjloader_double (libtinyobjloader-dev)
find_package(TinyGLTF REQUIRED)        # TinyGLTF::TinyGLTF (libtinygltf-dev; its own image decoding is off, see gltf_loader.cpp)
find_package(PkgConfig REQUIRED)
pkg_check_modules(RADBAKE_STB REQUIRED IMPORTED_TARGET stb)  # stb_image (libstb-dev): albedo textures of both formats

add_library(radbake_scene STATIC
  diagnostic.cpp
  number_text.cpp
  scene.cpp
  units.cpp
  polygon.cpp
  weld.cpp
  planar_faces.cpp
  coplanar_pairs.cpp
  overlap.cpp
  surface_grouping.cpp
  material_policy.cpp
  build_scene.cpp
  side_files.cpp
  obj_scan.cpp
  obj_loader.cpp
  gltf_loader.cpp
  load_scene.cpp
  texture.cpp
  material_texture.cpp
  texel_coverage.cpp
  patch_albedo.cpp
  quad_grid.cpp
  triangle_refine.cpp
  surface_quads.cpp
  contact_lines.cpp
  delaunay_flip.cpp
  surface_size.cpp
  mesher.cpp
  elements.cpp
)
add_library(radbake::scene ALIAS radbake_scene)
radbake_host_include_root(radbake_scene scene)
# Double precision coordinates: the measured Cornell box has 0.1 mm detail on a 559 mm box.
target_link_libraries(radbake_scene PUBLIC glm::glm PRIVATE tinyobjloader::tinyobjloader_double TinyGLTF::TinyGLTF
                      PkgConfig::RADBAKE_STB)
radbake_warnings(radbake_scene)

