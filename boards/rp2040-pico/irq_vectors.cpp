// The RP2040's 32 external interrupt slots of the vector table, after the 16 system entries of
// cortex-m-common/startup.cpp (sections.ld places .vectors.irq right behind them; memory.ld checks
// the table's size). The image runs with every interrupt masked (main.cpp: the USB interrupt only
// ends the loop's WFI), so none is ever taken on the chip; but a table that stopped after the
// system entries would send one that is into whatever code follows. Each slot leads to a loop of
// its own name, which a debugger finds, as the core's faults lead to radbake_fault.
extern "C" [[noreturn]] void radbake_unexpected_interrupt() {
  for (;;) {
  }
}

namespace {

using Handler = void (*)();

constexpr int kIrqSlots = 32;  // the M0+'s NVIC; the RP2040 wires 26 of them (datasheet 2.3.2)

struct IrqTable {
  Handler slots[kIrqSlots];
};

constexpr IrqTable every_slot() {
  IrqTable t{};
  for (Handler& h : t.slots) h = radbake_unexpected_interrupt;
  return t;
}

__attribute__((section(".vectors.irq"), used)) const IrqTable kIrqVectors = every_slot();

}  // namespace
