# Every test of the project (the convention: cmake/RadbakeTests.cmake, and the README's "Tests").
include(RadbakeTests)

# Helpers several folders' tests share.
add_subdirectory(support)

# Unit tests, one folder per code folder: firmware/ and shared/ first, then host/ in dependency order.
add_subdirectory(firmware)
add_subdirectory(protocol)
add_subdirectory(usb)
add_subdirectory(usbredir)
add_subdirectory(boards)
add_subdirectory(io)
add_subdirectory(reference)
add_subdirectory(problem)
add_subdirectory(fixed)
add_subdirectory(transport)
add_subdirectory(flash)
add_subdirectory(target)
add_subdirectory(scene)
add_subdirectory(image)
add_subdirectory(formfactor)
add_subdirectory(display)
add_subdirectory(render)
add_subdirectory(lightmap)
add_subdirectory(export)
add_subdirectory(bake)
add_subdirectory(bench)

# System tests, one folder per thing they prove: stability at the extremes, the Cortex-M images
# under QEMU, and the CLI as a user runs it.
add_subdirectory(stability)
add_subdirectory(qemu)
add_subdirectory(cli)
add_subdirectory(accuracy)

# The tree keeps its format: scripts/format --check lists any source .clang-format would change.
find_program(RADBAKE_CLANG_FORMAT clang-format)
if(RADBAKE_CLANG_FORMAT)
  add_test(NAME tree_is_formatted COMMAND ${PROJECT_SOURCE_DIR}/scripts/format --check WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
else()
  radbake_test_tool_missing("clang-format (Debian: clang-format), for the format check")
endif()
