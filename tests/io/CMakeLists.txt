# Outputs written whole, the staging folder's lock, and stop signals (with the target's children, which a
# stop must end).
radbake_test_binary(io SOURCES missing_folders_test.cpp staged_directory_test.cpp interruption_test.cpp LINKS radbake_io radbake_target)
