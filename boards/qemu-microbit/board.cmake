# The board's core, read by cmake/toolchains/arm-none-eabi.cmake before the compiler is tested:
# an nRF51822, Cortex-M0.
set(RADBAKE_ARM_CPU cortex-m0)
