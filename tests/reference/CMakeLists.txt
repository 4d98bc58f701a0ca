# The reference solvers agree with each other and with closed forms.
radbake_test_binary(reference SOURCES reference_solvers_test.cpp LINKS radbake_reference radbake_analytic)
