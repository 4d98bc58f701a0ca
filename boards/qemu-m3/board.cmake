# The board's core, read by cmake/toolchains/arm-none-eabi.cmake before the compiler is tested:
# a Stellaris LM3S6965, Cortex-M3.
set(RADBAKE_ARM_CPU cortex-m3)
