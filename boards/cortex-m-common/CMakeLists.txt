# What the Cortex-M boards share. Every Cortex-M image (the QEMU boards and the Pico): startup and
# vector table (startup.cpp) and the section layout (sections.ld, through COMMON_DIR). The QEMU
# boards also: the main loop over the firmware session and a UART (main.cpp, board_link.h), the boot
# parameters, the instruction counter and semihosting output. A QEMU board folder adds its
# description (board.h), its link and clock drivers and its memory map, then calls
# radbake_qemu_board(); the Pico has its own main over USB and lists startup.cpp itself.
set(RADBAKE_CORTEX_M_COMMON_DIR ${CMAKE_CURRENT_SOURCE_DIR} CACHE INTERNAL "")

function(radbake_qemu_board target)
  cmake_parse_arguments(PARSE_ARGV 1 QB "" "STACK_BYTES" "SOURCES")
  radbake_firmware_image(${target}
    SOURCES ${QB_SOURCES}
            ${RADBAKE_CORTEX_M_COMMON_DIR}/startup.cpp
            ${RADBAKE_CORTEX_M_COMMON_DIR}/main.cpp
            ${RADBAKE_CORTEX_M_COMMON_DIR}/instruction_counter.cpp
            ${RADBAKE_CORTEX_M_COMMON_DIR}/semihosting.cpp
    LINKER_SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/memory.ld
    COMMON_DIR ${RADBAKE_CORTEX_M_COMMON_DIR}
    STACK_BYTES ${QB_STACK_BYTES}
    INDIRECT_TARGETS radbake_board_link_write)
endfunction()
