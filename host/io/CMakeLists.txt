# Files written so that a reader never sees half of one: atomic files, staged output folders (and
# the lock that says which bake owns one), the missing folders above an output; and the stop
# signals that end a bake cleanly (interruption).
radbake_host_library(io atomic_file.cpp staged_directory.cpp missing_folders.cpp interruption.cpp)
