find_package(Eigen3 3.3 REQUIRED NO_MODULE)

add_subdirectory(transport)
add_subdirectory(scene)
add_subdirectory(formfactor)
add_subdirectory(image)
add_subdirectory(lightmap)
add_subdirectory(display)
add_subdirectory(render)
add_subdirectory(export)

# The host library: everything the CLI does, so tests and benchmarks drive the same code.
add_library(radbake_host STATIC
  radiosity_problem.cpp
  scenes/analytic_scenes.cpp
  reference/reference_solver.cpp
  reference/jacobi.cpp
  reference/gauss_seidel.cpp
  reference/southwell.cpp
  reference/direct.cpp
  fixed/quantise.cpp
  fixed/fixed_solve.cpp
  target/child_process.cpp
  target/emulator_transport.cpp
  target/target_link.cpp
  target/remote_solve.cpp
  target/qemu_target.cpp
  target/instruction_counts.cpp
  target/counts_file.cpp
  io/atomic_file.cpp
  io/staged_directory.cpp
  io/interruption.cpp
  io/missing_folders.cpp
)
add_library(radbake::host ALIAS radbake_host)
target_include_directories(radbake_host PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(radbake_host PUBLIC radbake_transport radbake_session radbake_solver radbake_protocol radbake_shared Eigen3::Eigen)
target_compile_definitions(radbake_host PRIVATE RADBAKE_EMULATOR_PATH="$<TARGET_FILE:radbake-emulator>")
add_dependencies(radbake_host radbake-emulator)
# The Cortex-M images QemuMachine runs: the boards' cross builds (their presets build into build/<board>).
set(RADBAKE_QEMU_IMAGES_DIR ${PROJECT_SOURCE_DIR}/build CACHE PATH
    "Where the boards' cross builds are: <dir>/qemu-m3, <dir>/qemu-microbit (the boards' presets)")
set_source_files_properties(target/qemu_target.cpp PROPERTIES
  COMPILE_DEFINITIONS RADBAKE_QEMU_IMAGES_DIR="${RADBAKE_QEMU_IMAGES_DIR}")
radbake_warnings(radbake_host)

add_subdirectory(bake)
add_subdirectory(bench)
add_subdirectory(cli)
