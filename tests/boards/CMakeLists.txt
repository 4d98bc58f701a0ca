# What boards/ declares outside code: the udev rule must match the shared USB identity.
radbake_test_binary(boards SOURCES udev_rules_test.cpp LINKS radbake_shared)
# The udev rule cannot include the shared USB identity; its test reads it.
target_compile_definitions(radbake_boards_tests PRIVATE RADBAKE_UDEV_RULES="${PROJECT_SOURCE_DIR}/boards/udev/60-radbake.rules")

# The Pico image under rp2040js (tools/rp2040js, installed by scripts/setup; the image from
# RADBAKE_QEMU_IMAGES_DIR like the QEMU images'). One harness at a time: a second emulated chip on a
# two-core machine halves both, and the draft bake over bulk already takes minutes.
find_program(RADBAKE_NODE node)
if(NOT RADBAKE_NODE)
  radbake_test_tool_missing("node (Debian: nodejs npm), for the Pico image under rp2040js")
  set(RADBAKE_NODE "")
endif()
radbake_test_binary(rp2040js SOURCES rp2040js_test.cpp pico_harness.cpp
                    LINKS radbake_bake radbake_target radbake_analytic radbake_flash radbake_test_support
                    PROPERTIES TIMEOUT 1800 RESOURCE_LOCK rp2040js)
target_compile_definitions(radbake_rp2040js_tests PRIVATE RADBAKE_NODE="${RADBAKE_NODE}"
                           RADBAKE_RP2040JS_DIR="${PROJECT_SOURCE_DIR}/tools/rp2040js"
                           RADBAKE_PICO_IMAGES_DIR="${RADBAKE_QEMU_IMAGES_DIR}")
