# One folder per target. The emulator is built with the host; a cross build (a board's preset,
# cmake/toolchains/arm-none-eabi.cmake) builds the one board RADBAKE_BOARD names, for the core its
# folder's board.cmake sets (the toolchain reads it before the compiler is tested).
if(RADBAKE_BUILD_HOST)
  add_subdirectory(emulator)
endif()

if(CMAKE_CROSSCOMPILING)
  set(RADBAKE_BOARD "" CACHE STRING "The board folder a cross build makes an image for (qemu-m3, qemu-microbit, rp2040-pico)")
  if(NOT RADBAKE_BOARD OR NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${RADBAKE_BOARD}/CMakeLists.txt)
    message(FATAL_ERROR "RADBAKE_BOARD='${RADBAKE_BOARD}' is not a board folder of boards/ (use a board's preset, "
                        "e.g. cmake --preset qemu-m3)")
  endif()
  include(RadbakeFirmwareImage)
  add_subdirectory(cortex-m-common)
  add_subdirectory(${RADBAKE_BOARD})
endif()
