# Oracles and fakes several folders' tests (and the noisy-link benchmark) share: the fixed-point
# error bound, the bit-for-bit comparison of two solves, a transport that loses, damages and
# repeats whole frames, one that damages bytes, and the check that turns a skip for a missing tool
# into a failure under scripts/test ("support/..." from tests/).
add_library(radbake_test_support STATIC fixed_error_bound.cpp faulty_transport.cpp byte_fault_transport.cpp)
target_include_directories(radbake_test_support PUBLIC ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(radbake_test_support PUBLIC radbake_fixed radbake_transport)
radbake_warnings(radbake_test_support)
