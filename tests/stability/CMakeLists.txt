# One object per file (no unity build, CMakeLists.txt): files here still define local helpers of the
# same name (kReflectance, kCells, solve(), gamma_of()); when one shared helper serves them, drop this line.
set(CMAKE_UNITY_BUILD OFF)
# Stability at the extremes (issue 7): each case converges within a bound it derives, or fails
# with a named reason. Its own binary: some cases run the emulator board, others solve scenes of
# thousands of patches. Each case prints "[stability] case ..." figures for docs/stability.md.
radbake_test_binary(stability
  SOURCES rectangle_room.cpp reference_solution.cpp closed_room_balance.cpp solve_checks.cpp reflectance_test.cpp
          emission_range_test.cpp geometry_test.cpp capacity_test.cpp coarse_form_factors_test.cpp
  LINKS radbake_target radbake_reference radbake_analytic radbake_ff_exact radbake_io radbake_session radbake_test_support)
