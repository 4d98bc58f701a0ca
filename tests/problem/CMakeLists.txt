# The double-precision radiosity system (host/problem): rows above 1 brought down.
radbake_test_binary(problem SOURCES row_normalise_test.cpp LINKS radbake_problem)
