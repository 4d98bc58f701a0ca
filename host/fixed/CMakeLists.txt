# A radiosity problem in the target's fixed-point formats, and the firmware's solver run on it in
# the host's process (the same code the boards run).
radbake_host_library(fixed quantise.cpp fixed_solve.cpp element_gather.cpp)
target_link_libraries(radbake_fixed PUBLIC radbake_problem radbake_solver radbake_shared)
