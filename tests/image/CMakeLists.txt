# Images: tone mapping, exposure, and the PNG and EXR files, each checked by an independent second
# reader (libpng's and OpenEXR's own command-line checkers).
find_program(RADBAKE_PNGCHECK pngcheck REQUIRED)
find_program(RADBAKE_EXRHEADER exrheader REQUIRED)
radbake_test_binary(image
  SOURCES tone_map_test.cpp auto_exposure_test.cpp png_file_test.cpp exr_file_test.cpp second_reader_test.cpp
  LINKS radbake_image radbake_scene_test_support)
target_compile_definitions(radbake_image_tests PRIVATE RADBAKE_PNGCHECK="${RADBAKE_PNGCHECK}" RADBAKE_EXRHEADER="${RADBAKE_EXRHEADER}")
