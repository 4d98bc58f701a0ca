# The radiosity system in double precision, as the reference solvers and the quantiser read it.
radbake_host_library(problem radiosity_problem.cpp row_normalise.cpp)
