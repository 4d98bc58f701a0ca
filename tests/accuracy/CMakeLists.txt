# Accuracy against independent references on the furnished rooms (issue 16): the references and
# the scenes agree, and today's bake at high stays within what it measures against them.
radbake_test_binary(accuracy SOURCES furnished_rooms_test.cpp LINKS radbake_benchsweep radbake_bake radbake_scene_test_support)

# The committed rooms are what their generator writes (edit scenes/make_rooms.py, not the OBJ).
find_package(Python3 COMPONENTS Interpreter)
if(Python3_FOUND)
  add_test(NAME rooms_are_what_make_rooms_writes
    COMMAND ${CMAKE_COMMAND} -DPYTHON=${Python3_EXECUTABLE} -DSCENES=${PROJECT_SOURCE_DIR}/scenes
            -DOUT=${CMAKE_CURRENT_BINARY_DIR}/rooms -P ${CMAKE_CURRENT_SOURCE_DIR}/check_rooms.cmake)
else()
  radbake_test_tool_missing("python3 (Debian: python3), to check the rooms against scenes/make_rooms.py")
endif()
