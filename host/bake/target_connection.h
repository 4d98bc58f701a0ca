// The target a bake runs on, from its --target spelling: the emulator board (started here, the
// default), or a device (serial, tcp, usb, hid). Owns the transport and the link; the handshake is
// done on construction, so a target that is absent or silent fails here with its name.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "target/target_link.h"
#include "transport/target_spec.h"
#include "transport/transport.h"

namespace radbake::bake {

struct TargetChoice {
  std::string spec = "emulator";
  std::vector<std::string> emulator_args;  // e.g. {"--profile", "16k"}
};

class TargetConnection {
 public:
  // Throws std::invalid_argument for a bad spec, TransportError when the target cannot be reached.
  explicit TargetConnection(const TargetChoice& choice);
  TargetLink& link() { return *link_; }
  const protocol::HelloReply& hello() const { return hello_; }
  std::string describe() const { return transport_->describe(); }
  const std::string& spec() const { return spec_; }

 private:
  std::string spec_;
  std::unique_ptr<Transport> transport_;
  std::unique_ptr<TargetLink> link_;
  protocol::HelloReply hello_{};
};

}  // namespace radbake::bake
