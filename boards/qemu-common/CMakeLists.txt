# What every QEMU board shares: startup and vector table, the section layout, the main loop over
# the firmware session, the instruction counter and semihosting output. A board folder adds its
# description (board.h), its link and clock drivers and its memory map, then calls
# radbake_qemu_board().
set(RADBAKE_QEMU_COMMON_DIR ${CMAKE_CURRENT_SOURCE_DIR} CACHE INTERNAL "")

function(radbake_qemu_board target)
  cmake_parse_arguments(PARSE_ARGV 1 QB "" "STACK_BYTES" "SOURCES")
  radbake_firmware_image(${target}
    SOURCES ${QB_SOURCES}
            ${RADBAKE_QEMU_COMMON_DIR}/startup.cpp
            ${RADBAKE_QEMU_COMMON_DIR}/main.cpp
            ${RADBAKE_QEMU_COMMON_DIR}/instruction_counter.cpp
            ${RADBAKE_QEMU_COMMON_DIR}/semihosting.cpp
    LINKER_SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/memory.ld
    COMMON_DIR ${RADBAKE_QEMU_COMMON_DIR}
    STACK_BYTES ${QB_STACK_BYTES}
    INDIRECT_TARGETS radbake_board_link_write)
endfunction()
