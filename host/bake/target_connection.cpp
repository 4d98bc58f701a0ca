#include "bake/target_connection.h"

#include <stdexcept>

#include "target/emulator_transport.h"
#include "target/qemu_target.h"
#include "transport/open_transport.h"

namespace radbake::bake {
namespace {

// An emulated Cortex-M answers slower than a board (QEMU on a loaded two-core host): a longer wait
// for each answer before a retransmission.
constexpr std::chrono::milliseconds kQemuAnswerTimeout{2000};

}  // namespace

void check_target_choice(const TargetChoice& choice) {
  const TargetSpec spec = parse_target(choice.spec);
  if (choice.count_instructions && !std::holds_alternative<QemuTarget>(spec)) {
    std::string boards;
    for (const QemuBoard& b : qemu_boards()) boards += (boards.empty() ? "" : " or ") + std::string("qemu:") + b.name;
    const bool emulator = std::holds_alternative<EmulatorTarget>(spec);
    throw std::invalid_argument("--count-instructions needs a qemu: target (" + boards + "); --target '" + choice.spec + "' is " +
                                (emulator ? "the emulator, a host process" : "a device") + " and cannot count instructions");
  }
}

TargetConnection::TargetConnection(const TargetChoice& choice) : spec_(choice.spec) {
  check_target_choice(choice);
  const TargetSpec spec = parse_target(choice.spec);
  LinkOptions link_options;
  link_options.window = choice.window;
  if (std::holds_alternative<EmulatorTarget>(spec)) {
    transport_ = std::make_unique<EmulatorTransport>(choice.emulator_args);
  } else if (const auto* qemu = std::get_if<QemuTarget>(&spec)) {
    QemuOptions options;
    if (choice.count_instructions) {
      counts_file_ = std::make_unique<CountsFile>();
      options.icount_shift = kCountingIcountShift;
      options.counts_file = counts_file_->path();
    }
    auto machine = std::make_unique<QemuMachine>(*qemu, options);
    expected_ticks_per_instruction_ = ticks_per_instruction(machine->board(), kCountingIcountShift);
    transport_ = std::move(machine);
    link_options.timeout = kQemuAnswerTimeout;
  } else {
    transport_ = open_device_transport(spec);
  }
  link_ = std::make_unique<TargetLink>(*transport_, link_options);
  hello_ = link_->handshake();
}

TargetConnection::~TargetConnection() = default;

ShotInstructions TargetConnection::end_and_count(std::uint32_t shots) {
  if (!counting()) throw std::logic_error(spec_ + ": not started counting instructions");
  const std::string target = describe();
  link_.reset();
  transport_.reset();  // QEMU is killed and reaped: every counter line it wrote is in the file
  return solve_instructions(counts_file_->read(), shots, expected_ticks_per_instruction_, target);
}

}  // namespace radbake::bake
