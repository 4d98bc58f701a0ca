# The host's side of a target: the link's requests and answers (target_link), a solve run through
# them (remote_solve), and the targets a bake can start itself (the emulator board as a child
# process, the Cortex-M images under QEMU with their instruction counts).
radbake_host_library(target
  child_process.cpp
  emulator_transport.cpp
  target_link.cpp
  retransmit_timer.cpp
  link_damage.cpp
  remote_solve.cpp
  column_window.cpp
  remote_gather.cpp
  qemu_target.cpp
  instruction_counts.cpp
  counts_file.cpp
)
# The solve on the target is checked against the same solve in this process (fixed, session); a stop
# signal ends the children and the waits for an answer (io/interruption).
target_link_libraries(radbake_target PUBLIC radbake_transport radbake_fixed radbake_protocol PRIVATE radbake_session radbake_io)
target_compile_definitions(radbake_target PRIVATE RADBAKE_EMULATOR_PATH="$<TARGET_FILE:radbake-emulator>")
add_dependencies(radbake_target radbake-emulator)
# The Cortex-M images QemuMachine runs: the boards' cross builds (their presets build into build/<board>).
set(RADBAKE_QEMU_IMAGES_DIR ${PROJECT_SOURCE_DIR}/build CACHE PATH
    "Where the boards' cross builds are: <dir>/qemu-m3, <dir>/qemu-microbit (the boards' presets)")
set_source_files_properties(qemu_target.cpp PROPERTIES COMPILE_DEFINITIONS RADBAKE_QEMU_IMAGES_DIR="${RADBAKE_QEMU_IMAGES_DIR}")
