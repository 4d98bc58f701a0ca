# The Raspberry Pi Pico image (see board.h): an ELF with the image checks of every board, the
# flash image as radbake-rp2040-pico.bin and radbake-rp2040-pico.uf2 for the boot ROM's
# drag-and-drop flashing, and the UF2 read back and checked (also a CTest, with broken copies).
enable_language(ASM)
# The scripts import each other: python -B, so they leave no __pycache__ in the source tree.
set(_scripts ${PROJECT_SOURCE_DIR}/cmake)

# boot2: linked on its own where the boot ROM runs it, then padded and given its CRC-32
# (cmake/rp2040_boot2.py) as an assembly file of bytes in section .boot2.
add_executable(rp2040_boot2 boot2.S)
set_target_properties(rp2040_boot2 PROPERTIES SUFFIX ".elf")
target_link_options(rp2040_boot2 PRIVATE -nostdlib -nostartfiles -T${CMAKE_CURRENT_SOURCE_DIR}/boot2.ld)
set_property(TARGET rp2040_boot2 APPEND PROPERTY LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/boot2.ld)
set(_boot2_block ${CMAKE_CURRENT_BINARY_DIR}/boot2_block.S)
add_custom_command(OUTPUT ${_boot2_block}
  COMMAND ${CMAKE_OBJCOPY} -O binary $<TARGET_FILE:rp2040_boot2> ${CMAKE_CURRENT_BINARY_DIR}/boot2_code.bin
  COMMAND ${Python3_EXECUTABLE} -B ${_scripts}/rp2040_boot2.py ${CMAKE_CURRENT_BINARY_DIR}/boot2_code.bin
          ${_boot2_block}
  DEPENDS rp2040_boot2 ${_scripts}/rp2040_boot2.py
  VERBATIM)
# Bytes, not project code: an object library, so the image's C++ warning flags do not reach it.
add_library(rp2040_boot2_block OBJECT ${_boot2_block})

set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS memory.ld)
file(STRINGS memory.ld _stack REGEX "^__stack_bytes = [0-9]+;")
string(REGEX REPLACE "[^0-9]" "" _stack "${_stack}")
set(_image radbake-rp2040-pico)
radbake_firmware_image(${_image}
  SOURCES main.cpp clocks.cpp flash_unique_id.cpp irq_vectors.cpp reboot.cpp ${RADBAKE_CORTEX_M_COMMON_DIR}/startup.cpp
          $<TARGET_OBJECTS:rp2040_boot2_block>
  LINKER_SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/memory.ld
  COMMON_DIR ${RADBAKE_CORTEX_M_COMMON_DIR}
  STACK_BYTES ${_stack}
  INDIRECT_TARGETS radbake_board_link_write)
# The USB stack and the chip's controller driver for it.
target_link_libraries(${_image} PRIVATE radbake_usb radbake_usb_dcd_rp2040)

set(_bin ${CMAKE_CURRENT_BINARY_DIR}/${_image}.bin)
set(_uf2 ${CMAKE_CURRENT_BINARY_DIR}/${_image}.uf2)
add_custom_command(TARGET ${_image} POST_BUILD
  COMMAND ${CMAKE_OBJCOPY} -O binary $<TARGET_FILE:${_image}> ${_bin}
  COMMAND ${Python3_EXECUTABLE} -B ${_scripts}/uf2.py ${_bin} ${_uf2}
  COMMAND ${Python3_EXECUTABLE} -B ${_scripts}/uf2_check.py ${_uf2} --expect-bytes-of ${_bin}
  VERBATIM)

enable_testing()
# Run with ctest --test-dir build/rp2040-pico/boards/rp2040-pico (a cross build has no top-level tests).
add_test(NAME rp2040_uf2_reads_back
  COMMAND ${Python3_EXECUTABLE} -B ${_scripts}/uf2_check.py ${_uf2} --expect-bytes-of ${_bin})
add_test(NAME rp2040_uf2_checker_refuses_broken_files
  COMMAND ${Python3_EXECUTABLE} -B ${_scripts}/uf2_check_test.py ${_uf2} ${_bin})
