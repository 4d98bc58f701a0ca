// The target a bake runs on, from its --target spelling: the emulator board (started here, the
// default), or a device (serial, tcp, usb, hid). Owns the transport and the link; the handshake is
// done on construction, so a target that is absent or silent fails here with its name.
//
// A qemu: target can also count the instructions its solve runs (--count-instructions): QEMU then
// runs with -icount at kCountingIcountShift and the image's counters go to a private temp file
// (target/counts_file.h), which end_and_count() reads once QEMU has ended. The emulator and the
// devices cannot count (a host process and real silicon have no instruction-exact clock to read)
// and refuse to by name.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "target/counts_file.h"
#include "target/instruction_counts.h"
#include "target/qemu_target.h"
#include "target/target_link.h"
#include "transport/target_spec.h"
#include "transport/transport.h"

namespace radbake::bake {

struct TargetChoice {
  std::string spec = "emulator";
  std::vector<std::string> emulator_args;      // e.g. {"--profile", "16k"}
  bool count_instructions = false;             // only a qemu: target can
  std::uint8_t window = protocol::kMaxWindow;  // LinkOptions::window
};

// Throws std::invalid_argument for a bad spec, and for counting asked of a target that cannot
// count (naming --count-instructions and the target). Connects to nothing: a bake checks its
// choice with this before its expensive stages.
void check_target_choice(const TargetChoice& choice);

class TargetConnection {
 public:
  // Throws what check_target_choice throws, TransportError when the target cannot be reached.
  explicit TargetConnection(const TargetChoice& choice);
  ~TargetConnection();
  TargetLink& link() { return *link_; }
  const protocol::HelloReply& hello() const { return hello_; }
  std::string describe() const { return transport_->describe(); }
  const std::string& spec() const { return spec_; }

  bool counting() const { return counts_file_ != nullptr; }
  int icount_shift() const { return kCountingIcountShift; }
  // Ends the target (so its counters are complete) and returns the instructions of the one solve
  // it ran, of `shots` shots (solve_instructions: a count that is not that solve's throws
  // std::runtime_error). Only when counting(); the connection is unusable afterwards.
  ShotInstructions end_and_count(std::uint32_t shots);

 private:
  std::string spec_;
  std::unique_ptr<CountsFile> counts_file_;  // outlives the QEMU that writes it
  double expected_ticks_per_instruction_ = 0;
  std::unique_ptr<Transport> transport_;
  std::unique_ptr<TargetLink> link_;
  protocol::HelloReply hello_{};
};

}  // namespace radbake::bake
