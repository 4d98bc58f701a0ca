# The emulator board: the same firmware as a host executable, the default target in tests and CI.
add_executable(radbake-emulator main.cpp)
target_link_libraries(radbake-emulator PRIVATE radbake_session util)
target_include_directories(radbake-emulator PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
include(RadbakeBuildId)
radbake_build_id(radbake-emulator)
radbake_warnings(radbake-emulator)
