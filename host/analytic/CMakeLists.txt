# Radiosity problems with known answers (two parallel plates, a closed box, ...), for the demo and
# the tests.
radbake_host_library(analytic analytic_scenes.cpp)
target_link_libraries(radbake_analytic PUBLIC radbake_problem)
