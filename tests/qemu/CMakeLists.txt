# The Cortex-M images under qemu-system-arm, driven by the host as a board is (issue 6), and the
# checks their builds make, proven able to fail.
# One QEMU at a time: on a two-core machine two emulated boards slow each other past the link's timeouts.
radbake_test_binary(qemu SOURCES qemu_target_test.cpp LINKS radbake_target radbake_analytic radbake_test_support PROPERTIES TIMEOUT 300 RESOURCE_LOCK qemu)

# Instruction counts and link throughput of the images (scripts/bench-qemu); figures, not a test.
add_executable(radbake_qemu_bench qemu_bench.cpp)
target_link_libraries(radbake_qemu_bench PRIVATE radbake_target radbake_analytic)
target_include_directories(radbake_qemu_bench PRIVATE ${PROJECT_SOURCE_DIR}/bench)
radbake_warnings(radbake_qemu_bench)
# The benchmark script's quick mode: it prints every figure and two -icount runs of each count
# agree (the script fails otherwise); skipped (77) without QEMU or the images.
add_test(NAME qemu_bench_quick_counts_agree
  COMMAND ${CMAKE_COMMAND} -E env RADBAKE_BUILD=${CMAKE_BINARY_DIR} RADBAKE_QEMU_IMAGES_DIR=${RADBAKE_QEMU_IMAGES_DIR}
          ${PROJECT_SOURCE_DIR}/scripts/bench-qemu --quick)
set_tests_properties(qemu_bench_quick_counts_agree PROPERTIES RESOURCE_LOCK qemu TIMEOUT 300 SKIP_RETURN_CODE 77)

# The image checks must be able to fail: canary images, linked the way a board's are, that call
# malloc, use a float, recurse, and take more stack than a board has.
find_program(RADBAKE_ARM_CXX arm-none-eabi-g++)
if(RADBAKE_ARM_CXX)
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  find_program(RADBAKE_ARM_NM_HOST arm-none-eabi-nm REQUIRED)
  find_program(RADBAKE_ARM_OBJDUMP_HOST arm-none-eabi-objdump REQUIRED)
  set(_canary_dir ${CMAKE_CURRENT_BINARY_DIR}/canaries)
  foreach(canary heap float recursion deep)
    add_test(NAME image_check_canary_${canary}_builds
      COMMAND ${CMAKE_COMMAND} -E env ${RADBAKE_ARM_CXX} -mcpu=cortex-m0 -mthumb -O1 -ffunction-sections
              -fcallgraph-info=su -fstack-usage -DCANARY_${canary} --specs=nano.specs --specs=nosys.specs
              -nostartfiles -Wl,--gc-sections -Wl,-e,radbake_reset ${CMAKE_CURRENT_SOURCE_DIR}/image_check_canary.cpp
              -o ${_canary_dir}/${canary}/canary.elf)
    set_tests_properties(image_check_canary_${canary}_builds PROPERTIES FIXTURES_SETUP canary_${canary}
      WORKING_DIRECTORY ${_canary_dir}/${canary})
    file(MAKE_DIRECTORY ${_canary_dir}/${canary})
  endforeach()
  add_test(NAME image_check_refuses_an_allocator
    COMMAND ${CMAKE_COMMAND} -DNM=${RADBAKE_ARM_NM_HOST} -DIMAGE=${_canary_dir}/heap/canary.elf
            -P ${PROJECT_SOURCE_DIR}/cmake/image_symbols_check.cmake)
  set_tests_properties(image_check_refuses_an_allocator PROPERTIES FIXTURES_REQUIRED canary_heap
    PASS_REGULAR_EXPRESSION "references a heap allocator: [^\n]*malloc")
  add_test(NAME image_check_refuses_soft_float
    COMMAND ${CMAKE_COMMAND} -DNM=${RADBAKE_ARM_NM_HOST} -DIMAGE=${_canary_dir}/float/canary.elf
            -P ${PROJECT_SOURCE_DIR}/cmake/image_symbols_check.cmake)
  set_tests_properties(image_check_refuses_soft_float PROPERTIES FIXTURES_REQUIRED canary_float
    PASS_REGULAR_EXPRESSION "links soft-float helpers: [^\n]*__aeabi_fdiv")
  foreach(case recursion:recursion,\ so\ no\ bound deep:exceed\ the\ board's\ stack\ of\ 1024)
    string(REPLACE ":" ";" _parts "${case}")
    list(GET _parts 0 canary)
    list(GET _parts 1 message)
    add_test(NAME image_stack_bound_refuses_${canary}
      COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/cmake/stack_bound.py --elf ${_canary_dir}/${canary}/canary.elf
              --objdump ${RADBAKE_ARM_OBJDUMP_HOST} --ci-root ${_canary_dir}/${canary} --limit 1024 --entry radbake_reset)
    set_tests_properties(image_stack_bound_refuses_${canary} PROPERTIES FIXTURES_REQUIRED canary_${canary}
      PASS_REGULAR_EXPRESSION "${message}")
  endforeach()
else()
  radbake_test_tool_missing("arm-none-eabi-g++ (Debian: gcc-arm-none-eabi), for the image checks' canaries")
endif()
