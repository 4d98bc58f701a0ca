# The fixed-point problem and solve against the double-precision reference: quantisation, the error
# bound, and energy balance.
radbake_test_binary(fixed SOURCES quantise_test.cpp fixed_vs_reference_test.cpp energy_balance_test.cpp element_gather_test.cpp
                    LINKS radbake_fixed radbake_reference radbake_analytic radbake_test_support)
