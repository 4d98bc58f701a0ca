# The USB device stack on a fake controller: enumeration, standard requests, the frame paths.
add_executable(radbake_usb_tests fake_dcd.cpp enumeration_test.cpp standard_requests_test.cpp link_test.cpp
                                 halt_recovery_test.cpp)
# tests/ for "usb/...", host/ for the host's report splitting and USB id, which the tests speak and check against.
target_include_directories(radbake_usb_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests ${PROJECT_SOURCE_DIR}/host)
target_link_libraries(radbake_usb_tests PRIVATE radbake_usb radbake_session radbake_transport GTest::gtest_main)
radbake_warnings(radbake_usb_tests)
gtest_discover_tests(radbake_usb_tests DISCOVERY_TIMEOUT 60)
