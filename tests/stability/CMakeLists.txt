# Stability at the extremes (issue 7): each case converges within a bound it derives, or fails
# with a named reason. Its own binary: some cases run the emulator board, others solve scenes of
# thousands of patches. Each case prints "[stability] case ..." figures for docs/stability.md.
add_executable(radbake_stability_tests
  rectangle_room.cpp
  reference_solution.cpp
  closed_room_balance.cpp
  solve_checks.cpp
  reflectance_test.cpp
  emission_range_test.cpp
  geometry_test.cpp
  capacity_test.cpp
  coarse_form_factors_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/../support/fixed_error_bound.cpp
)
# tests/, so that the support oracles and these helpers are "support/..." and "stability/...".
target_include_directories(radbake_stability_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(radbake_stability_tests PRIVATE radbake_host radbake_ff_exact GTest::gtest_main)
radbake_warnings(radbake_stability_tests)
gtest_discover_tests(radbake_stability_tests DISCOVERY_TIMEOUT 60)
