# The host's side of the link (requests, retries, whole-frame faults, byte-level noise and how the
# link adapts to it) and a solve through it on the emulator board and over TCP and a pty; the
# reading of the images' instruction counters.
radbake_test_binary(target
  SOURCES target_link_test.cpp link_adaptation_test.cpp noisy_link_test.cpp hostile_target_test.cpp remote_solve_test.cpp
          instruction_counts_test.cpp scene_capacity_test.cpp column_window_test.cpp remote_gather_test.cpp
  LINKS radbake_target radbake_analytic radbake_ff_raycast radbake_test_support)
