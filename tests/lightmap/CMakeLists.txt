radbake_test_binary(lightmap
  SOURCES shelf_packer_test.cpp nearest_texel_test.cpp patch_interpolation_test.cpp atlas_test.cpp bake_test.cpp
          cornell_atlas_test.cpp atlas_pages_test.cpp chart_grouping_test.cpp scene_uv_layout_test.cpp atlas_checks.cpp
          small_meshes.cpp
  LINKS radbake_lightmap radbake_scene_test_support)
