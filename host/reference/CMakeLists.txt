# The double-precision reference solvers (Jacobi, Gauss-Seidel, Southwell, and a direct solve with
# Eigen's LU) that the fixed-point solve is checked against.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
radbake_host_library(reference reference_solver.cpp jacobi.cpp gauss_seidel.cpp southwell.cpp direct.cpp)
target_link_libraries(radbake_reference PUBLIC radbake_problem PRIVATE Eigen3::Eigen)
