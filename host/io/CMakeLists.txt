# Files written so that a reader never sees half of one: atomic files, staged output folders, and
# the missing folders above an output.
radbake_host_library(io atomic_file.cpp staged_directory.cpp missing_folders.cpp)
