# Cross-compiling for a bare-metal Cortex-M with Debian's gcc-arm-none-eabi and newlib.
# The core is the board's: RADBAKE_BOARD (which a board's preset sets) names a folder of boards/,
# whose board.cmake sets RADBAKE_ARM_CPU (a -mcpu value, e.g. cortex-m3, cortex-m0); every object
# of the image (firmware, protocol, board) is built for it.
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)

set(CMAKE_C_COMPILER arm-none-eabi-gcc)
set(CMAKE_CXX_COMPILER arm-none-eabi-g++)
set(CMAKE_ASM_COMPILER arm-none-eabi-gcc)
# No executable can run at configure time: compiler checks build a static library instead.
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)

set(_board_file ${CMAKE_CURRENT_LIST_DIR}/../../boards/${RADBAKE_BOARD}/board.cmake)
if(NOT RADBAKE_BOARD OR NOT EXISTS ${_board_file})
  message(FATAL_ERROR "RADBAKE_BOARD='${RADBAKE_BOARD}' is not a board folder of boards/ with a board.cmake "
                      "(use a board's preset, e.g. cmake --preset qemu-m3)")
endif()
include(${_board_file})
if(NOT RADBAKE_ARM_CPU)
  message(FATAL_ERROR "${_board_file} does not set RADBAKE_ARM_CPU")
endif()
# The board must reach the compiler checks' own projects too (they run this file again).
list(APPEND CMAKE_TRY_COMPILE_PLATFORM_VARIABLES RADBAKE_BOARD)

# Soft-float ABI with no FPU: a float operation becomes a libgcc call, which the image check
# refuses. Function and data sections let the linker drop what nothing reaches. The stack-usage
# and call-graph files (.su, .ci beside each object) feed the image's stack bound.
set(CMAKE_CXX_FLAGS_INIT
    "-mcpu=${RADBAKE_ARM_CPU} -mthumb -mfloat-abi=soft -ffunction-sections -fdata-sections -fstack-usage -fcallgraph-info=su")
set(CMAKE_C_FLAGS_INIT "${CMAKE_CXX_FLAGS_INIT}")
set(CMAKE_EXE_LINKER_FLAGS_INIT "-mcpu=${RADBAKE_ARM_CPU} -mthumb -mfloat-abi=soft -Wl,--gc-sections")

# Tools the image checks use, from the same toolchain.
find_program(RADBAKE_ARM_NM arm-none-eabi-nm REQUIRED)
find_program(RADBAKE_ARM_SIZE arm-none-eabi-size REQUIRED)
find_program(RADBAKE_ARM_OBJDUMP arm-none-eabi-objdump REQUIRED)

set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
