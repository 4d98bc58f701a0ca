# What boards/ declares outside code: the udev rule must match the shared USB identity.
radbake_test_binary(boards SOURCES udev_rules_test.cpp LINKS radbake_shared)
# The udev rule cannot include the shared USB identity; its test reads it.
target_compile_definitions(radbake_boards_tests PRIVATE RADBAKE_UDEV_RULES="${PROJECT_SOURCE_DIR}/boards/udev/60-radbake.rules")
