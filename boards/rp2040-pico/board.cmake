# The board's core, read by cmake/toolchains/arm-none-eabi.cmake before the compiler is tested:
# an RP2040, two Cortex-M0+ cores (the image uses one).
set(RADBAKE_ARM_CPU cortex-m0plus)
