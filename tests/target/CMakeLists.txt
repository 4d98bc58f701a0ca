# The host's side of the link (requests, retries, faults) and a solve through it on the emulator
# board and over TCP and a pty; the reading of the images' instruction counters.
radbake_test_binary(target
  SOURCES target_link_test.cpp remote_solve_test.cpp instruction_counts_test.cpp
  LINKS radbake_target radbake_analytic radbake_ff_raycast radbake_test_support)
