# A Cortex-M firmware image and the guarantees its build checks (issue 6):
#   - no heap: the image must not define or reference an allocator (malloc, free and their
#     reentrant forms, operator new and delete), nor any soft-float helper (__aeabi_f*, __aeabi_d*
#     and libgcc's *sf*/*df* routines): cmake/image_symbols_check.cmake;
#   - stack: the worst case along the call graph (GCC's -fcallgraph-info=su for compiled code,
#     the disassembly for library code) within the board's stack: cmake/stack_bound.py;
#   - size: text, data and bss printed and written to <build>/size.json: cmake/image_size.cmake.
# Each runs after the link and fails the build; the ELF is left for inspection.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
include(RadbakeBuildId)

set(RADBAKE_IMAGE_CMAKE_DIR ${CMAKE_CURRENT_LIST_DIR})

# radbake_firmware_image(TARGET SOURCES... LINKER_SCRIPT file STACK_BYTES n INDIRECT_TARGETS names...)
#   INDIRECT_TARGETS: the functions an indirect call in the firmware can reach (the board's
#   link writer); the stack bound refuses an indirect call it cannot resolve.
function(radbake_firmware_image target)
  cmake_parse_arguments(PARSE_ARGV 1 IMG "" "LINKER_SCRIPT;STACK_BYTES;COMMON_DIR" "SOURCES;INDIRECT_TARGETS")
  add_executable(${target} ${IMG_SOURCES})
  set_target_properties(${target} PROPERTIES SUFFIX ".elf")
  target_link_libraries(${target} PRIVATE radbake_board_loop)  # and through it the session
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${IMG_COMMON_DIR})
  radbake_warnings(${target})
  radbake_firmware_flags(${target})
  radbake_build_id(${target})
  get_filename_component(_script_dir ${IMG_LINKER_SCRIPT} DIRECTORY)
  # nano.specs: newlib-nano's small memcpy/memset; nosys.specs: no system calls behind them.
  # -nostartfiles: the board's startup is the only one.
  target_link_options(${target} PRIVATE -T${IMG_LINKER_SCRIPT} -L${_script_dir} -L${IMG_COMMON_DIR}
    --specs=nano.specs --specs=nosys.specs -nostartfiles -Wl,-Map=$<TARGET_FILE_DIR:${target}>/${target}.map)
  set_property(TARGET ${target} APPEND PROPERTY LINK_DEPENDS ${IMG_LINKER_SCRIPT} ${IMG_COMMON_DIR}/sections.ld)

  add_custom_command(TARGET ${target} POST_BUILD
    COMMAND ${CMAKE_COMMAND} -DNM=${RADBAKE_ARM_NM} -DIMAGE=$<TARGET_FILE:${target}>
            -P ${RADBAKE_IMAGE_CMAKE_DIR}/image_symbols_check.cmake
    COMMAND ${Python3_EXECUTABLE} ${RADBAKE_IMAGE_CMAKE_DIR}/stack_bound.py
            --elf $<TARGET_FILE:${target}> --objdump ${RADBAKE_ARM_OBJDUMP} --ci-root ${CMAKE_BINARY_DIR}
            --limit ${IMG_STACK_BYTES} --entry radbake_reset --indirect ${IMG_INDIRECT_TARGETS}
            --out ${CMAKE_BINARY_DIR}/stack.json
    COMMAND ${CMAKE_COMMAND} -DSIZE=${RADBAKE_ARM_SIZE} -DNM=${RADBAKE_ARM_NM} -DIMAGE=$<TARGET_FILE:${target}>
            -DOUT=${CMAKE_BINARY_DIR}/size.json -P ${RADBAKE_IMAGE_CMAKE_DIR}/image_size.cmake
    VERBATIM)
endfunction()
