# One object per file (no unity build, CMakeLists.txt): files here still define local helpers of the
# same name (fresh_dir()); when one shared helper serves them, drop this line.
set(CMAKE_UNITY_BUILD OFF)
# Outputs written whole, the staging folder's lock, and stop signals (with the target's children, which a
# stop must end).
radbake_test_binary(io SOURCES missing_folders_test.cpp staged_directory_test.cpp interruption_test.cpp LINKS radbake_io radbake_target)
