// Images the build's checks must refuse, one per -DCANARY_*: each is linked as a board's image is
// (newlib-nano, --gc-sections from the reset entry), so what it does survives into the ELF.
#include <stdint.h>
#include <stdlib.h>

volatile uint32_t g_sink;

#if defined(CANARY_recursion)
uint32_t depth(uint32_t n) { return n == 0 ? 0 : 1 + depth(n - g_sink); }
#elif defined(CANARY_deep)
uint32_t deep() {
  volatile uint8_t buffer[2048];  // more than the 1024 bytes the test allows
  buffer[g_sink] = 1;
  return buffer[0];
}
#endif

extern "C" void radbake_reset() {
#if defined(CANARY_heap)
  g_sink = reinterpret_cast<uintptr_t>(malloc(g_sink));
#elif defined(CANARY_float)
  g_sink = static_cast<uint32_t>(static_cast<float>(g_sink) / 3.0f);
#elif defined(CANARY_recursion)
  g_sink = depth(g_sink);
#elif defined(CANARY_deep)
  g_sink = deep();
#endif
  for (;;) {
  }
}
