#include "bake/target_connection.h"

#include "target/emulator_transport.h"
#include "target/qemu_target.h"
#include "transport/open_transport.h"

namespace radbake::bake {
namespace {

// An emulated Cortex-M answers slower than a board (QEMU on a loaded two-core host): a longer wait
// for each answer before a retransmission.
constexpr std::chrono::milliseconds kQemuAnswerTimeout{2000};

}  // namespace

TargetConnection::TargetConnection(const TargetChoice& choice) : spec_(choice.spec) {
  const TargetSpec spec = parse_target(choice.spec);
  LinkOptions link_options;
  if (std::holds_alternative<EmulatorTarget>(spec)) {
    transport_ = std::make_unique<EmulatorTransport>(choice.emulator_args);
  } else if (const auto* qemu = std::get_if<QemuTarget>(&spec)) {
    transport_ = std::make_unique<QemuMachine>(*qemu);
    link_options.timeout = kQemuAnswerTimeout;
  } else {
    transport_ = open_device_transport(spec);
  }
  link_ = std::make_unique<TargetLink>(*transport_, link_options);
  hello_ = link_->handshake();
}

}  // namespace radbake::bake
