// A target that answers every frame it is sent with the next scripted answer (the request's
// sequence echoed), or not at all once the script is done: for the link's answers a real target
// would only give when something is wrong.
#pragma once

#include <deque>
#include <string>
#include <utility>
#include <vector>

#include "radbake/protocol/frame.h"
#include "radbake/protocol/messages.h"
#include "transport/transport.h"

namespace radbake::testing {

class ScriptedTarget : public Transport {
 public:
  std::deque<std::pair<protocol::MessageType, std::vector<std::uint8_t>>> answers;
  int frames_seen = 0;
  std::string describe() const override { return "scripted"; }
  void write(std::span<const std::uint8_t> bytes) override {
    for (std::uint8_t b : bytes) {
      if (decoder_.feed(b) != protocol::DecodeStatus::frame) continue;
      ++frames_seen;
      if (answers.empty()) continue;
      const auto [type, payload] = answers.front();
      answers.pop_front();
      const protocol::FrameHeader h{static_cast<std::uint8_t>(type), 0, decoder_.frame().header.sequence, 77,
                                    static_cast<std::uint16_t>(payload.size())};
      std::vector<std::uint8_t> scratch(payload.size() + protocol::kFrameOverhead),
          wire(protocol::frame_wire_bytes(payload.size()));
      wire.resize(protocol::encode_frame(h, payload.data(), scratch.data(), scratch.size(), wire.data(), wire.size()));
      out_.insert(out_.end(), wire.begin(), wire.end());
    }
  }
  std::size_t read(std::span<std::uint8_t> out, std::chrono::milliseconds) override {
    std::size_t n = 0;
    while (n < out.size() && !out_.empty()) out[n++] = out_.front(), out_.pop_front();
    return n;
  }

 private:
  std::vector<std::uint8_t> buffer_ = std::vector<std::uint8_t>(protocol::frame_wire_bytes(4096));
  protocol::FrameDecoder decoder_{buffer_.data(), buffer_.size()};
  std::deque<std::uint8_t> out_;
};

}  // namespace radbake::testing
