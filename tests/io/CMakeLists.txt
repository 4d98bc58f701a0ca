radbake_test_binary(io SOURCES missing_folders_test.cpp LINKS radbake_io)
