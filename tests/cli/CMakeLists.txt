# The CLI as a user runs it: exit status and the shape of what it prints.
add_test(NAME cli_devices_lists_as_json COMMAND radbake devices --json)
set_tests_properties(cli_devices_lists_as_json PROPERTIES PASS_REGULAR_EXPRESSION "\"devices\": \\[")
add_test(NAME cli_demo_solves_on_the_emulator COMMAND radbake demo)
set_tests_properties(cli_demo_solves_on_the_emulator PROPERTIES
  PASS_REGULAR_EXPRESSION "solved on 'emulator'.*shots [0-9]+ \\(converged\\).*largest relative difference, fixed point vs direct: [0-9.e-]+")
add_test(NAME cli_rejects_a_bad_option COMMAND radbake demo --tolerance 2)
set_tests_properties(cli_rejects_a_bad_option PROPERTIES WILL_FAIL TRUE)
set(_scenes ${RADBAKE_SHARED_SCENES})
add_test(NAME cli_scene_loads_the_measured_cornell_box COMMAND radbake scene ${_scenes}/cornell_box.obj)
# 2418: the floor split along the two turned blocks' footprints (scene/contact_lines.h; 1898 before),
# at the mesh scale's patch size (Scene::mesh_scale: 2403 at the extent's).
set_tests_properties(cli_scene_loads_the_measured_cornell_box PROPERTIES PASS_REGULAR_EXPRESSION "2418 patches, 3 channels")
# A bad file: a non-zero exit, and a message naming the file and line (two tests, since CTest
# checks either the status or the output, not both).
foreach(bad_line invalid-face-definition:15 invalid-relative-face-index:1)
  string(REPLACE ":" ";" _parts ${bad_line})
  list(GET _parts 0 bad)
  list(GET _parts 1 line)
  add_test(NAME cli_scene_refuses_${bad} COMMAND radbake scene ${_scenes}/bad/${bad}.obj)
  set_tests_properties(cli_scene_refuses_${bad} PROPERTIES WILL_FAIL TRUE)
  add_test(NAME cli_scene_names_the_line_of_${bad} COMMAND radbake scene ${_scenes}/bad/${bad}.obj)
  set_tests_properties(cli_scene_names_the_line_of_${bad} PROPERTIES PASS_REGULAR_EXPRESSION "${bad}.obj:${line}: ")
endforeach()

# radbake formfactors end to end, and its cache: a miss, then a hit on the same geometry.
set(_ffcache ${CMAKE_CURRENT_BINARY_DIR}/ffcache)
add_test(NAME cli_formfactors_cache_cleared COMMAND ${CMAKE_COMMAND} -E rm -rf ${_ffcache})
set_tests_properties(cli_formfactors_cache_cleared PROPERTIES FIXTURES_SETUP ffcache)
add_test(NAME cli_formfactors_computes_and_caches
  COMMAND radbake formfactors ${PROJECT_SOURCE_DIR}/scenes/cornell-box.obj --patch-size 140 --quiet
          --cache ${_ffcache} --out ${CMAKE_CURRENT_BINARY_DIR}/ff.csv)
set_tests_properties(cli_formfactors_computes_and_caches PROPERTIES FIXTURES_REQUIRED ffcache FIXTURES_SETUP ffcache_filled
  PASS_REGULAR_EXPRESSION "exact-unoccluded \\(cache miss\\).*reciprocity error [0-9.e-]+, ")
add_test(NAME cli_formfactors_hits_the_cache
  COMMAND radbake formfactors ${PROJECT_SOURCE_DIR}/scenes/cornell-box.obj --patch-size 140 --quiet
          --cache ${_ffcache} --out ${CMAKE_CURRENT_BINARY_DIR}/ff.csv)
set_tests_properties(cli_formfactors_hits_the_cache PROPERTIES FIXTURES_REQUIRED "ffcache;ffcache_filled"
  PASS_REGULAR_EXPRESSION "cache hit")

# Both shared scenes load, mesh and produce form factors with the methods that see occlusion.
foreach(case cornell_box:140 CornellBox-Original:0.5)
  string(REPLACE ":" ";" _parts ${case})
  list(GET _parts 0 name)
  list(GET _parts 1 size)
  foreach(method raycast hemicube high)
    add_test(NAME cli_formfactors_${method}_${name}
      COMMAND radbake formfactors ${_scenes}/${name}.obj --method ${method} --samples 4 --resolution 32
              --patch-size ${size} --no-cache --quiet --out ${CMAKE_CURRENT_BINARY_DIR}/ff-${method}-${name}.csv)
    set_tests_properties(cli_formfactors_${method}_${name} PROPERTIES
      PASS_REGULAR_EXPRESSION "[0-9]+ patches, ${method} \\(cache off\\).*row sums [0-9.]+\\.\\.[0-9.]+ .*reciprocity error.*culled [0-9]+ patches")
  endforeach()
endforeach()
# Floor patches wholly under the blocks are culled, and named by surface.
add_test(NAME cli_formfactors_high_culls_under_the_blocks
  COMMAND radbake formfactors ${PROJECT_SOURCE_DIR}/scenes/cornell-box.obj --method high --samples 4 --patch-size 55
          --no-cache --quiet --out ${CMAKE_CURRENT_BINARY_DIR}/ff-high-culled.csv)
set_tests_properties(cli_formfactors_high_culls_under_the_blocks PROPERTIES
  PASS_REGULAR_EXPRESSION "culled [1-9][0-9]* patches, area [0-9.e+]+ \\(floor [0-9]+\\)")

# radbake bake as a user runs it: a small Cornell box end to end, and each kind of bad input failing
# with a non-zero exit and a message that names what is wrong (two tests each: CTest checks either
# the status or the output).
set(_bake_text "${PROJECT_SOURCE_DIR}/scenes/cornell-box.obj --patch-size 140 --ff-samples 4 --quiet --cache ${CMAKE_CURRENT_BINARY_DIR}/bakecache")
separate_arguments(_bake_args UNIX_COMMAND "${_bake_text}")
add_test(NAME cli_bake_bakes_the_cornell_box COMMAND radbake bake ${_bake_args} --out ${CMAKE_CURRENT_BINARY_DIR}/bake-cli)
# 184 patches: the floor split along the blocks' footprints (scene/contact_lines.h); 153 before.
set_tests_properties(cli_bake_bakes_the_cornell_box PROPERTIES
  PASS_REGULAR_EXPRESSION "184 patches.*converged.*view.png, lightmap.png, lightmap.exr, scene.glb")
foreach(case
    "missing_scene|${CMAKE_CURRENT_BINARY_DIR}/no-such-scene.obj --out ${CMAKE_CURRENT_BINARY_DIR}/bake-x|no-such-scene.obj"
    "unknown_target|${_bake_text} --target bluetooth:1 --out ${CMAKE_CURRENT_BINARY_DIR}/bake-x|bluetooth"
    "unknown_preset|${_bake_text} --quality ultra --out ${CMAKE_CURRENT_BINARY_DIR}/bake-x|ultra"
    "unwritable_output|${_bake_text} --out /proc/radbake-bake|/proc"
    "camera_inside_a_wall|${_bake_text} --camera 278,274,559.2,278,274,0,0,1,0,40 --out ${CMAKE_CURRENT_BINARY_DIR}/bake-x|back_wall")
  string(REPLACE "|" ";" _parts "${case}")
  list(GET _parts 0 name)
  list(GET _parts 1 args)
  list(GET _parts 2 says)
  separate_arguments(args UNIX_COMMAND "${args}")
  add_test(NAME cli_bake_refuses_${name} COMMAND radbake bake ${args})
  set_tests_properties(cli_bake_refuses_${name} PROPERTIES WILL_FAIL TRUE)
  add_test(NAME cli_bake_names_the_problem_of_${name} COMMAND radbake bake ${args})
  set_tests_properties(cli_bake_names_the_problem_of_${name} PROPERTIES PASS_REGULAR_EXPRESSION "${says}")
endforeach()

# The lightmap's flags as a user gives them: a bad value refused with a non-zero exit and a message
# naming the flag (two tests: CTest checks either the status or the output), before any work.
set(_lightmap_args ${PROJECT_SOURCE_DIR}/scenes/cornell-box.obj --out ${CMAKE_CURRENT_BINARY_DIR}/lightmap-x --quiet
    --lightmap-max-size 8)
add_test(NAME cli_bake_refuses_a_lightmap_max_size_of_8 COMMAND radbake bake ${_lightmap_args})
set_tests_properties(cli_bake_refuses_a_lightmap_max_size_of_8 PROPERTIES WILL_FAIL TRUE)
add_test(NAME cli_bake_names_the_lightmap_max_size_flag COMMAND radbake bake ${_lightmap_args})
set_tests_properties(cli_bake_names_the_lightmap_max_size_flag PROPERTIES
  PASS_REGULAR_EXPRESSION "--lightmap-max-size 8: a page side must be in \\[16, 16384\\] texels")

# `radbake flash`: a file that is not a UF2 and a missing board are named errors, exit 1 (the
# flashing itself is tested against a model of the boot ROM in tests/flash).
add_test(NAME cli_flash_names_a_bad_image COMMAND radbake flash ${PROJECT_SOURCE_DIR}/README.md --quiet)
set_tests_properties(cli_flash_names_a_bad_image PROPERTIES PASS_REGULAR_EXPRESSION
                     "radbake: flash: bad_image: .*README.md: [0-9]+ bytes is not a whole number of 512-byte UF2 blocks")
set(_pico_uf2 ${RADBAKE_QEMU_IMAGES_DIR}/rp2040-pico/boards/rp2040-pico/radbake-rp2040-pico.uf2)
add_test(NAME cli_flash_without_a_board_says_no_device COMMAND radbake flash ${_pico_uf2} --quiet)
set_tests_properties(cli_flash_without_a_board_says_no_device PROPERTIES PASS_REGULAR_EXPRESSION
                     "radbake: flash: no_device: no RP2040 board \\(radbake firmware or BOOTSEL\\) attached")
