// libFuzzer: the host's side of the link against a broken or hostile board. A fake transport
// answers the host's real request/answer code (TargetLink, then solve_on_target: HELLO, BEGIN_SCENE,
// PATCHES, COLUMN, SOLVE, STATUS, READ_RESULT) with frames built from the input, so the fuzzer
// reaches the answer parsing past the CRC. Input:
//   4 bytes of setup: patches (1 + b0 % 24), channels (b1 & 1 ? 3 : 1), mode (b2 % 3), b3 bit 0
//   lookahead, bit 1 dense columns
//   then records, one per answer: u8 type, u8 flags, u8 how, u16 length (LE, modulo what is
//   left), payload. `how`: bit 0 a stale sequence number, bit 1 a damaged byte, bit 2 the payload
//   raw on the wire (no framing), bits 4..7 the answer handed out in 1 + that many reads.
// What must hold whatever the board says: no crash, no hang (every answer is used once), only
// the link's and the solve's own exceptions (std::runtime_error and its kin; a logic_error is a
// finding), every frame the host sends decodable and within the
// board's stated max_payload, HELLO's name printable, and a solve that returns has every value.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <stdexcept>
#include <vector>

#include "radbake/protocol/frame.h"
#include "target/remote_solve.h"
#include "target/target_link.h"

namespace {

using namespace radbake;

[[noreturn]] void finding(const char* what) {
  std::fprintf(stderr, "fuzz_link: %s\n", what);
  std::abort();
}

class FakeBoard : public Transport {
 public:
  FakeBoard(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  const TargetLink* link = nullptr;  // for the max_payload the board announced

  std::string describe() const override { return "fuzz"; }

  void write(std::span<const std::uint8_t> bytes) override {
    for (std::uint8_t b : bytes) {
      const protocol::DecodeStatus status = decoder_.feed(b);
      if (status == protocol::DecodeStatus::none) continue;
      if (status != protocol::DecodeStatus::frame) finding("the host sent a frame it cannot decode itself");
      const protocol::FrameHeader& h = decoder_.frame().header;
      if (h.type != static_cast<std::uint8_t>(protocol::MessageType::hello) && link && h.length > link->target().max_payload)
        finding("the host sent a payload larger than the board's max_payload");
      sequence_ = h.sequence;
    }
  }

  std::size_t read(std::span<std::uint8_t> out, std::chrono::milliseconds) override {
    // The input used up: the board is gone (silence would cost the link's timeout in real time).
    if (out_.empty() && !next_answer()) throw TransportError(TransportError::Kind::gone, "fuzz: the input ended");
    std::size_t n = std::min({out.size(), out_.size(), chunk_});
    for (std::size_t k = 0; k < n; ++k) out[k] = out_.front(), out_.pop_front();
    return n;
  }

 private:
  bool next_answer() {
    if (size_ - at_ < 5) return false;
    const std::uint8_t type = data_[at_], flags = data_[at_ + 1], how = data_[at_ + 2];
    std::size_t length = static_cast<std::size_t>(data_[at_ + 3] | (data_[at_ + 4] << 8));
    at_ += 5;
    length %= size_ - at_ + 1;
    const std::uint8_t* payload = data_ + at_;
    at_ += length;
    std::vector<std::uint8_t> wire;
    if (how & 4) {
      wire.assign(payload, payload + length);
    } else {
      const auto sequence = static_cast<std::uint16_t>(sequence_ - (how & 1));
      const protocol::FrameHeader h{type, flags, sequence, 0x5EED, static_cast<std::uint16_t>(length)};
      std::vector<std::uint8_t> scratch(length + protocol::kFrameOverhead);
      wire.resize(protocol::frame_wire_bytes(length));
      wire.resize(protocol::encode_frame(h, payload, scratch.data(), scratch.size(), wire.data(), wire.size()));
      if ((how & 2) && wire.size() > 2) wire[wire.size() / 2] ^= 0x20;
    }
    out_.assign(wire.begin(), wire.end());
    chunk_ = std::max<std::size_t>(1, (out_.size() + (how >> 4)) / (1u + (how >> 4)));
    return true;
  }

  const std::uint8_t* data_;
  std::size_t size_, at_ = 0;
  std::uint16_t sequence_ = 0;
  std::deque<std::uint8_t> out_;
  std::size_t chunk_ = 1;
  std::vector<std::uint8_t> buffer_ = std::vector<std::uint8_t>(protocol::frame_wire_bytes(0xFFFF));
  protocol::FrameDecoder decoder_{buffer_.data(), buffer_.size()};
};

// A small scene with every field filled: the bytes the host sends do not matter to the fuzzer,
// only their sizes and the runs they are cut into.
QuantisedScene scene_of(std::uint16_t n, std::uint8_t channels) {
  QuantisedScene q;
  q.patch_count = n;
  q.channel_count = channels;
  q.area.assign(n, 100);
  q.reflectance.assign(std::size_t{n} * channels, 0x8000);
  q.emission.assign(std::size_t{n} * channels, 0);
  q.emission[0] = 1000;
  q.mantissa.assign(std::size_t{n} * n, 0);
  for (std::size_t k = 0; k < q.mantissa.size(); k += 3) q.mantissa[k] = 0x1000;  // dense and zero runs both
  q.shift.assign(n, 4);
  q.radiosity_scale = 1;
  return q;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 4) return 0;
  const auto patches = static_cast<std::uint16_t>(1 + data[0] % 24);
  const std::uint8_t channels = (data[1] & 1) ? 3 : 1;
  const TargetMode mode = static_cast<TargetMode>(data[2] % 3);
  RemoteSolveOptions options;
  options.max_shots = 64;
  options.poll_interval = std::chrono::milliseconds(0);
  options.lookahead = data[3] & 1;
  options.column_encoding = (data[3] & 2) ? ColumnEncoding::dense : ColumnEncoding::smallest;

  FakeBoard board(data + 4, size - 4);
  TargetLink link(board, {std::chrono::seconds(10), 2});  // never waited out: every read answers or throws
  board.link = &link;
  const QuantisedScene scene = scene_of(patches, channels);
  try {
    const protocol::HelloReply& hello = link.handshake();
    if (hello.target_name[protocol::kTargetNameBytes - 1] != '\0') finding("HELLO's name is not terminated");
    for (const char* c = hello.target_name; *c; ++c)
      if (*c < 0x20 || *c > 0x7E) finding("HELLO's name holds a byte that is not printable ASCII");
    const FixedSolveResult r = solve_on_target(link, scene, mode, options);
    if (r.radiosity_lsb.size() != std::size_t{patches} * channels) finding("a solve returned the wrong number of values");
  } catch (const std::runtime_error&) {  // LinkError, TargetError, choose_mode's refusals: each names what
  }
  return 0;
}
