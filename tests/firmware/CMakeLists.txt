# One object per file (no unity build, CMakeLists.txt): files here still define local helpers of the
# same name (kPayload); when one shared helper serves them, drop this line.
set(CMAKE_UNITY_BUILD OFF)
# The firmware's core on the host: the Southwell solver, the session, the board loop, and the
# checks that it stays free of floating point and of the heap (each proven able to fail).
radbake_test_binary(firmware SOURCES southwell_test.cpp session_test.cpp board_loop_test.cpp
                    LINKS radbake_session radbake_board_loop)

# The float check must be able to fail: the same flag on a file with one double in it has to be
# refused by the compiler, or the firmware check proves nothing.
if(RADBAKE_FLOAT_CHECK_FLAG)
  add_test(NAME firmware_float_check_catches_a_double
    COMMAND ${CMAKE_CXX_COMPILER} ${RADBAKE_FLOAT_CHECK_FLAG} -c ${CMAKE_CURRENT_SOURCE_DIR}/float_canary.cpp -o float_canary.o)
  # Passes only on the compiler's own complaint about floating point, not on any failure.
  set_tests_properties(firmware_float_check_catches_a_double PROPERTIES PASS_REGULAR_EXPRESSION "SSE (register|disabled)")
endif()

# No heap in the firmware: the core's objects must not reference an allocator. (Each board's
# image gets the stronger link-time check; this catches it on the host build already.)
if(TARGET radbake_solver_float_check)
  add_test(NAME firmware_core_references_no_allocator
    COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} "-DOBJECTS=$<TARGET_OBJECTS:radbake_solver_float_check>"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/check_no_heap.cmake)
endif()
