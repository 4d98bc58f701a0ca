// The target's session driven frame by frame in-process: every refusal is answered and changes
// nothing, a retransmission is answered again without acting twice, and the state machine only
// moves the way the protocol says.
#include "session/session.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "radbake/protocol/crc32.h"
#include "radbake/protocol/wire.h"

namespace radbake::fw {
namespace {

using protocol::ErrorCode;
using protocol::MessageType;

constexpr uint16_t kPayload = 256;
constexpr uint32_t kSession = 0xC0FFEE;

struct Harness {
  alignas(8) uint8_t arena[8192];
  uint8_t receive[protocol::frame_wire_bytes(kPayload)];
  uint8_t scratch[kPayload + protocol::kFrameOverhead];
  uint8_t answer[protocol::frame_wire_bytes(kPayload)];
  Session session;
  std::vector<uint8_t> sent;  // everything the target wrote
  uint16_t sequence = 0;

  explicit Harness(uint8_t window = 1) {
    const SessionIdentity id{"test", 1, 2, 3, 0xABCD, protocol::LinkKind::byte_stream, kSession};
    session_init(session, id, {arena, sizeof arena, receive, scratch, answer, kPayload, window}, {this, &Harness::capture});
  }
  static void capture(void* self, const uint8_t* bytes, size_t n) {
    auto* h = static_cast<Harness*>(self);
    h->sent.insert(h->sent.end(), bytes, bytes + n);
  }
  std::vector<uint8_t> frame(MessageType type, const std::vector<uint8_t>& payload, uint16_t seq,
                             uint32_t session_id = kSession) {
    std::vector<uint8_t> scratch_bytes(payload.size() + protocol::kFrameOverhead),
        wire(protocol::frame_wire_bytes(payload.size()));
    const protocol::FrameHeader h{static_cast<uint8_t>(type), 0, seq, session_id, static_cast<uint16_t>(payload.size())};
    wire.resize(protocol::encode_frame(h, payload.data(), scratch_bytes.data(), scratch_bytes.size(), wire.data(), wire.size()));
    return wire;
  }
  // Sends raw bytes and decodes every answer they caused.
  std::vector<std::pair<protocol::FrameHeader, std::vector<uint8_t>>> feed(const std::vector<uint8_t>& bytes) {
    sent.clear();
    session_receive(session, bytes.data(), bytes.size());
    std::vector<uint8_t> buffer(protocol::frame_wire_bytes(kPayload));
    protocol::FrameDecoder d(buffer.data(), buffer.size());
    std::vector<std::pair<protocol::FrameHeader, std::vector<uint8_t>>> answers;
    for (uint8_t b : sent)
      if (d.feed(b) == protocol::DecodeStatus::frame)
        answers.emplace_back(d.frame().header,
                             std::vector<uint8_t>(d.frame().payload, d.frame().payload + d.frame().header.length));
    return answers;
  }
  std::pair<protocol::FrameHeader, std::vector<uint8_t>> ask(MessageType type, const std::vector<uint8_t>& payload) {
    auto answers = feed(frame(type, payload, ++sequence));
    EXPECT_EQ(answers.size(), 1u);
    return answers.empty() ? std::pair<protocol::FrameHeader, std::vector<uint8_t>>{} : answers[0];
  }
  protocol::ErrorReply error_of(const std::pair<protocol::FrameHeader, std::vector<uint8_t>>& a) {
    protocol::ErrorReply e{};
    EXPECT_EQ(a.first.type, static_cast<uint8_t>(MessageType::error));
    EXPECT_TRUE(protocol::decode(a.second.data(), a.second.size(), &e));
    return e;
  }
};

template <typename M>
std::vector<uint8_t> bytes_of(const M& m) {
  std::vector<uint8_t> out(64);
  out.resize(protocol::encode(m, out.data(), out.size()));
  return out;
}

std::vector<uint8_t> patches(uint16_t first, uint16_t count, uint32_t area = 10, uint16_t rho = 30000, uint32_t e = 1000) {
  std::vector<uint8_t> p(4 + count * protocol::patch_record_bytes(1));
  protocol::WireWriter w(p.data(), p.size());
  w.u16(first);
  w.u16(count);
  for (uint16_t k = 0; k < count; ++k) {
    w.u32(area);
    w.u16(rho);
    w.u32(first + k == 0 ? e : 0);
  }
  return p;
}

std::vector<uint8_t> column_header(uint16_t index, uint8_t shift, uint16_t offset, uint16_t count, bool zero_runs) {
  std::vector<uint8_t> p(protocol::kColumnRunHeaderBytes);
  protocol::encode(protocol::ColumnRun{index, shift, zero_runs, offset, count}, p.data(), p.size());
  return p;
}

// A zero-run COLUMN payload with a hand-written body (records as raw bytes).
std::vector<uint8_t> zero_run_column(uint16_t index, uint8_t shift, uint16_t offset, uint16_t count,
                                     const std::vector<uint8_t>& body) {
  std::vector<uint8_t> p = column_header(index, shift, offset, count, true);
  p.insert(p.end(), body.begin(), body.end());
  return p;
}

// The zero-run payload the encoder makes of m[offset..] in one payload of kPayload bytes.
std::vector<uint8_t> encoded_column(uint16_t index, uint8_t shift, uint16_t offset, const std::vector<uint16_t>& m,
                                    uint16_t* covered) {
  std::vector<uint8_t> body(kPayload - protocol::kColumnRunHeaderBytes);
  body.resize(
      protocol::encode_zero_runs(m.data() + offset, static_cast<uint16_t>(m.size() - offset), body.data(), body.size(), covered));
  return zero_run_column(index, shift, offset, *covered, body);
}

std::vector<uint8_t> column(uint16_t index, uint8_t shift, uint16_t offset, std::vector<uint16_t> m) {
  std::vector<uint8_t> p(protocol::kColumnRunHeaderBytes + 2 * m.size());
  protocol::WireWriter w(p.data(), p.size());
  w.u16(index);
  w.u8(shift);
  w.u16(offset);
  w.u16(static_cast<uint16_t>(m.size()));
  for (uint16_t v : m) w.u16(v);
  return p;
}

TEST(Session, HelloAnswersIdentityAndCapacityWhateverTheSessionField) {
  Harness h;
  std::vector<uint8_t> hello(2);
  protocol::encode_hello(protocol::kProtocolVersion, hello.data(), 2);
  const auto answers = h.feed(h.frame(MessageType::hello, hello, 7, 0));
  ASSERT_EQ(answers.size(), 1u);
  protocol::HelloReply r{};
  ASSERT_TRUE(protocol::decode(answers[0].second.data(), answers[0].second.size(), &r));
  EXPECT_EQ(answers[0].first.sequence, 7);
  EXPECT_STREQ(r.target_name, "test");
  EXPECT_EQ(r.session, kSession);
  EXPECT_EQ(r.arena_bytes, 8192u);
  EXPECT_EQ(r.max_payload, kPayload);
  EXPECT_EQ(r.build_id, 0xABCDu);

  EXPECT_EQ(r.window, 1);  // the harness's link holds one request in flight

  protocol::encode_hello(99, hello.data(), 2);
  const auto refused = h.ask(MessageType::hello, hello);
  EXPECT_EQ(h.error_of(refused).code, ErrorCode::bad_version);
  EXPECT_EQ(h.error_of(refused).value, protocol::kProtocolVersion);
}

// ---- The window (protocol 3): several COLUMN runs in flight, go-back-N ----

void begin_scene(Harness& h, uint16_t n, protocol::SolveMode mode);  // below, with the zero runs' tests

protocol::HelloReply hello_of(Harness& h) {
  std::vector<uint8_t> hello(2);
  protocol::encode_hello(protocol::kProtocolVersion, hello.data(), 2);
  const auto a = h.ask(MessageType::hello, hello);
  protocol::HelloReply r{};
  EXPECT_TRUE(protocol::decode(a.second.data(), a.second.size(), &r));
  return r;
}

TEST(SessionWindow, HelloSaysTheBoardsWindowWithinOneToTheMost) {
  for (const auto& [given, said] : {std::pair<uint8_t, uint8_t>{0, 1},
                                    {1, 1},
                                    {8, 8},
                                    {protocol::kMaxWindow, protocol::kMaxWindow},
                                    {255, protocol::kMaxWindow}}) {
    Harness h(given);
    EXPECT_EQ(hello_of(h).window, said) << int{given};
  }
}

TEST(SessionWindow, AHostOfProtocolTwoIsRefusedWithThisVersion) {
  Harness h(8);
  std::vector<uint8_t> hello(2);
  protocol::encode_hello(2, hello.data(), 2);  // the version before the window
  const auto refused = h.ask(MessageType::hello, hello);
  EXPECT_EQ(h.error_of(refused).code, ErrorCode::bad_version);
  EXPECT_EQ(h.error_of(refused).detail, 2);
  EXPECT_EQ(h.error_of(refused).value, 3u);
}

TEST(SessionWindow, AUsbBoardsWindowIsTheAnswersItsSendQueueHolds) {
  EXPECT_EQ(window_for_answer_queue(0), 1);
  EXPECT_EQ(window_for_answer_queue(protocol::frame_wire_bytes(protocol::kStatusReplyBytes) * 5 + 1), 5);
  EXPECT_EQ(window_for_answer_queue(1 << 20), protocol::kMaxWindow);
}

TEST(SessionWindow, RunsInFlightAreAcknowledgedCumulativelyAndAGapIsNotStored) {
  Harness h(8);
  begin_scene(h, 6, protocol::SolveMode::streaming);
  h.ask(MessageType::solve, bytes_of(protocol::SolveRequest{0x80000000u, 10, 0}));
  const uint16_t* slot = h.session.mantissas + h.session.next_slot * 6;  // 12 bytes: 4-aligned, slots adjacent
  const uint16_t unwritten = slot[4];                                    // whatever the arena held
  // Two runs in flight at once, the one between them lost: the first is stored, the one after the
  // gap answered and not stored, both answers saying what the column holds.
  std::vector<uint8_t> bytes;
  for (const auto& run : {column(0, 16, 0, {1, 2}), column(0, 16, 4, {5, 6})}) {
    const std::vector<uint8_t> f = h.frame(MessageType::column, run, ++h.sequence);
    bytes.insert(bytes.end(), f.begin(), f.end());
  }
  const auto answers = h.feed(bytes);
  ASSERT_EQ(answers.size(), 2u);
  for (const auto& a : answers) {
    protocol::StatusReply st{};
    ASSERT_TRUE(protocol::decode(a.second.data(), a.second.size(), &st));
    EXPECT_EQ(st.shooter_received, 2);
    EXPECT_EQ(st.state, protocol::TargetState::need_column);
  }
  EXPECT_EQ(slot[4], unwritten);  // the run past the gap left nothing
  // Resent from the acknowledged count, overlapping it: only what lies past it is written, so a
  // held entry never changes (here the overlap disagrees, as no honest host's would).
  const auto a = h.ask(MessageType::column, column(0, 16, 1, {9, 3, 4}));
  protocol::StatusReply st{};
  ASSERT_TRUE(protocol::decode(a.second.data(), a.second.size(), &st));
  EXPECT_EQ(st.shooter_received, 4);
  EXPECT_EQ(std::vector<uint16_t>(slot, slot + 4), (std::vector<uint16_t>{1, 2, 3, 4}));
  // A late duplicate of a run it holds: answered, nothing changes.
  const auto late = h.ask(MessageType::column, column(0, 16, 0, {7, 7}));
  ASSERT_TRUE(protocol::decode(late.second.data(), late.second.size(), &st));
  EXPECT_EQ(st.shooter_received, 4);
  EXPECT_EQ(slot[0], 1);
  // An overlap with another shift than the held entries' is a bad column, and changes nothing.
  EXPECT_EQ(h.error_of(h.ask(MessageType::column, column(0, 15, 3, {4, 5}))).code, ErrorCode::bad_column);
  EXPECT_EQ(slot[4], unwritten);
  h.ask(MessageType::column, column(0, 16, 4, {5, 6}));
  EXPECT_EQ(h.session.state, protocol::TargetState::solving);
  EXPECT_EQ(std::vector<uint16_t>(slot, slot + 6), (std::vector<uint16_t>{1, 2, 3, 4, 5, 6}));
}

TEST(Session, DamagedFramesAreRefusedUnsequencedAndChangeNothing) {
  Harness h;
  ASSERT_EQ(h.ask(MessageType::begin_scene, bytes_of(protocol::BeginScene{2, 1, protocol::SolveMode::resident})).first.type,
            static_cast<uint8_t>(MessageType::ok));
  std::vector<uint8_t> good = h.frame(MessageType::patches, patches(0, 2), 50);
  struct Case {
    std::vector<uint8_t> bytes;
    ErrorCode code;
  };
  std::vector<uint8_t> flipped = good;
  flipped[5] ^= 0x10;  // a payload bit: the CRC no longer matches
  std::vector<uint8_t> cut(good.begin(), good.begin() + 8);
  cut.push_back(0);  // truncated: shorter than header and CRC, or a CRC over the wrong bytes
  std::vector<uint8_t> huge(protocol::frame_wire_bytes(kPayload) + 10, 0x11);
  huge.push_back(0);
  std::vector<uint8_t> stuffing = {0x05, 0x11, 0x00};  // a code promising four bytes, one present
  for (const Case& c : {Case{flipped, ErrorCode::bad_crc}, Case{cut, ErrorCode::bad_crc}, Case{huge, ErrorCode::too_long},
                        Case{stuffing, ErrorCode::bad_cobs}}) {
    const auto answers = h.feed(c.bytes);
    ASSERT_EQ(answers.size(), 1u);
    EXPECT_TRUE(answers[0].first.flags & protocol::kFlagUnsequenced);
    protocol::ErrorReply e{};
    ASSERT_TRUE(protocol::decode(answers[0].second.data(), answers[0].second.size(), &e));
    EXPECT_TRUE(e.code == c.code || (c.code == ErrorCode::bad_crc && e.code == ErrorCode::bad_length)) << int(e.code);
  }
  EXPECT_EQ(h.session.patches_loaded, 0);  // nothing was acted on
  // A header whose length field lies is refused even with a correct CRC.
  std::vector<uint8_t> raw(protocol::kFrameOverhead + 3);
  protocol::WireWriter w(raw.data(), raw.size());
  w.u8(static_cast<uint8_t>(MessageType::status));
  w.u8(0);
  w.u16(9);
  w.u32(kSession);
  w.u16(7);  // says 7, carries 3
  const uint32_t crc = protocol::crc32(raw.data(), raw.size() - 4);
  protocol::WireWriter tail(raw.data() + raw.size() - 4, 4);
  tail.u32(crc);
  std::vector<uint8_t> wire(protocol::cobs_max_encoded(raw.size()) + 1);
  wire.resize(protocol::cobs_encode(raw.data(), raw.size(), wire.data(), wire.size()) + 1);
  wire.back() = 0;
  const auto lying = h.feed(wire);
  ASSERT_EQ(lying.size(), 1u);
  EXPECT_EQ(h.error_of(lying[0]).code, ErrorCode::bad_length);
  // After all that, the same good frame is still understood.
  const auto ok = h.feed(good);
  ASSERT_EQ(ok.size(), 1u);
  EXPECT_EQ(ok[0].first.type, static_cast<uint8_t>(MessageType::ok));
  EXPECT_EQ(h.session.patches_loaded, 2);
}

TEST(Session, RetransmissionsAreAnsweredAgainButActedOnOnce) {
  Harness h;
  h.ask(MessageType::begin_scene, bytes_of(protocol::BeginScene{4, 1, protocol::SolveMode::resident}));
  const std::vector<uint8_t> first = h.frame(MessageType::patches, patches(0, 2), 100);
  const auto a = h.feed(first);
  const auto b = h.feed(first);  // the answer was lost: the host sends the same frame again
  ASSERT_EQ(a.size(), 1u);
  ASSERT_EQ(b.size(), 1u);
  EXPECT_EQ(a[0].first.sequence, b[0].first.sequence);
  EXPECT_EQ(a[0].first.type, b[0].first.type);
  EXPECT_EQ(h.session.patches_loaded, 2);
  // A refused frame in between does not lose the cached answer.
  h.feed({0x05, 0x11, 0x00});
  const auto c = h.feed(first);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].first.type, static_cast<uint8_t>(MessageType::ok));
  EXPECT_EQ(h.session.patches_loaded, 2);
}

TEST(Session, IndicesOrderAndStateAreCheckedBeforeUse) {
  Harness h;
  EXPECT_EQ(h.error_of(h.ask(MessageType::patches, patches(0, 1))).code, ErrorCode::bad_state);  // no scene yet
  EXPECT_EQ(h.error_of(h.ask(MessageType::begin_scene, bytes_of(protocol::BeginScene{0, 1, protocol::SolveMode::resident}))).code,
            ErrorCode::bad_value);
  EXPECT_EQ(h.error_of(h.ask(MessageType::begin_scene, bytes_of(protocol::BeginScene{4, 4, protocol::SolveMode::resident}))).code,
            ErrorCode::bad_value);
  const auto full = h.error_of(
      h.ask(MessageType::begin_scene, bytes_of(protocol::BeginScene{200, 3, protocol::SolveMode::resident})));
  EXPECT_EQ(full.code, ErrorCode::capacity);
  EXPECT_EQ(full.value, 8192u);
  h.ask(MessageType::begin_scene, bytes_of(protocol::BeginScene{3, 1, protocol::SolveMode::resident}));
  EXPECT_EQ(h.error_of(h.ask(MessageType::patches, patches(0, 4))).code, ErrorCode::out_of_range);
  EXPECT_EQ(h.error_of(h.ask(MessageType::patches, patches(2, 1))).code, ErrorCode::out_of_order);
  std::vector<uint8_t> short_payload = patches(0, 2);
  short_payload.pop_back();
  EXPECT_EQ(h.error_of(h.ask(MessageType::patches, short_payload)).code, ErrorCode::bad_length);
  EXPECT_EQ(h.ask(MessageType::patches, patches(0, 3)).first.type, static_cast<uint8_t>(MessageType::ok));
  EXPECT_EQ(h.error_of(h.ask(MessageType::solve, bytes_of(protocol::SolveRequest{0, 10, 0}))).code,
            ErrorCode::bad_state);  // no columns
  EXPECT_EQ(h.error_of(h.ask(MessageType::column, column(5, 16, 0, {0, 1, 2}))).code, ErrorCode::out_of_range);
  EXPECT_EQ(h.error_of(h.ask(MessageType::column, column(1, 16, 0, {0, 1, 2}))).code, ErrorCode::out_of_order);
  EXPECT_EQ(h.error_of(h.ask(MessageType::column, column(0, 8, 0, {0, 300, 2}))).code, ErrorCode::bad_column);  // > 1
  EXPECT_EQ(h.error_of(h.ask(MessageType::column, column(0, 47, 0, {0, 1, 2}))).code, ErrorCode::bad_column);
  EXPECT_EQ(h.error_of(h.ask(MessageType::read_result, bytes_of(protocol::ResultRequest{0, 1}))).code, ErrorCode::bad_state);
  EXPECT_EQ(h.error_of(h.ask(static_cast<MessageType>(0x42), {})).code, ErrorCode::unknown_type);
  const auto foreign = h.feed(h.frame(MessageType::status, {}, 999, kSession + 1));
  ASSERT_EQ(foreign.size(), 1u);
  EXPECT_EQ(h.error_of(foreign[0]).code, ErrorCode::wrong_session);
  EXPECT_EQ(h.error_of(foreign[0]).value, kSession);
  for (uint16_t i = 0; i < 3; ++i)
    EXPECT_EQ(h.ask(MessageType::column, column(i, 16, 0, {0, 20000, 20000})).first.type, static_cast<uint8_t>(MessageType::ok));
  EXPECT_EQ(h.ask(MessageType::solve, bytes_of(protocol::SolveRequest{0, 10, 0})).first.type,
            static_cast<uint8_t>(MessageType::status_reply));
  while (session_poll(h.session, 1)) {
  }
  EXPECT_EQ(h.session.state, protocol::TargetState::done);
  EXPECT_EQ(h.error_of(h.ask(MessageType::read_result, bytes_of(protocol::ResultRequest{2, 2}))).code, ErrorCode::out_of_range);
  const auto result = h.ask(MessageType::read_result, bytes_of(protocol::ResultRequest{0, 3}));
  EXPECT_EQ(result.first.type, static_cast<uint8_t>(MessageType::result));
  EXPECT_EQ(result.second.size(), protocol::kResultRunHeaderBytes + 3 * 4);
}

TEST(Session, StreamingWithLookaheadTakesTheFollowingColumnEarlyAndAColumnAfterTheEnd) {
  Harness h;
  h.ask(MessageType::begin_scene, bytes_of(protocol::BeginScene{3, 1, protocol::SolveMode::streaming}));
  h.ask(MessageType::patches, patches(0, 3));
  // Tolerance 1/2 of the emitted power: one shot of patch 0 ends it.
  const auto start = h.ask(MessageType::solve, bytes_of(protocol::SolveRequest{0x80000000u, 10, protocol::kSolveLookahead}));
  protocol::StatusReply st{};
  ASSERT_TRUE(protocol::decode(start.second.data(), start.second.size(), &st));
  EXPECT_EQ(st.state, protocol::TargetState::need_column);
  EXPECT_EQ(st.shooter, 0);
  EXPECT_EQ(st.following, 1);  // all others are dark: the lowest index
  // The following column's first run may come before the next one's.
  auto a = h.ask(MessageType::column, column(1, 16, 0, {20000}));
  ASSERT_TRUE(protocol::decode(a.second.data(), a.second.size(), &st));
  EXPECT_EQ(st.following_received, 1);
  EXPECT_EQ(st.shooter_received, 0);
  // Not scheduled (the window: in flight across a shot): answered with STATUS, nothing stored.
  a = h.ask(MessageType::column, column(2, 16, 0, {1}));
  ASSERT_EQ(a.first.type, static_cast<uint8_t>(MessageType::status_reply));
  ASSERT_TRUE(protocol::decode(a.second.data(), a.second.size(), &st));
  EXPECT_EQ(st.following_received, 1);
  EXPECT_EQ(st.shooter_received, 0);
  a = h.ask(MessageType::column, column(0, 16, 0, {0, 20000, 20000}));
  ASSERT_TRUE(protocol::decode(a.second.data(), a.second.size(), &st));
  EXPECT_EQ(st.state, protocol::TargetState::solving);  // the shot is pending: answered before it runs
  EXPECT_EQ(st.shots, 0u);
  while (session_poll(h.session, 1)) {
  }
  EXPECT_EQ(h.session.state, protocol::TargetState::done);
  a = h.ask(MessageType::column, column(1, 16, 1, {0, 20000}));  // crossed the last shot on the wire
  ASSERT_EQ(a.first.type, static_cast<uint8_t>(MessageType::status_reply));
  ASSERT_TRUE(protocol::decode(a.second.data(), a.second.size(), &st));
  EXPECT_EQ(st.state, protocol::TargetState::done);
  EXPECT_EQ(st.shots, 1u);
}

// ---- Zero runs: COLUMN bodies with their zeros as counts ----

// The entries a COLUMN payload stands for, read back with the protocol's own decoder and reader.
std::vector<uint16_t> entries_of(const uint8_t* payload, size_t size) {
  protocol::ColumnRun run{};
  EXPECT_TRUE(protocol::decode(payload, size, &run));
  std::vector<uint16_t> out;
  const uint8_t* body = payload + protocol::kColumnRunHeaderBytes;
  if (!run.zero_runs) {
    for (uint16_t k = 0; k < run.count; ++k) out.push_back(protocol::load_u16(body + 2 * k));
    return out;
  }
  protocol::ZeroRunReader reader(body, size - protocol::kColumnRunHeaderBytes, run.count);
  protocol::ZeroRunRecord r{};
  while (reader.next(&r)) {
    out.insert(out.end(), r.zeros, 0);
    for (uint8_t l = 0; l < r.literal_count; ++l) out.push_back(protocol::load_u16(r.literals + 2 * l));
  }
  EXPECT_TRUE(reader.complete());
  return out;
}

struct Shape {
  const char* name;
  std::vector<uint16_t> m;
};

std::vector<Shape> column_shapes() {
  std::vector<Shape> shapes{{"all zero", std::vector<uint16_t>(600, 0)},
                            {"no zero", {}},
                            {"alternating", {}},
                            {"long runs", {}},
                            {"one zero", {0}},
                            {"one literal", {7}}};
  for (uint16_t k = 0; k < 600; ++k) shapes[1].m.push_back(static_cast<uint16_t>(k + 1));
  for (uint16_t k = 0; k < 601; ++k) shapes[2].m.push_back(k % 2 ? 0 : static_cast<uint16_t>(0xFF00 + k % 200));
  // Runs longer than one record can count, both kinds, and single ones between them.
  std::vector<uint16_t>& runs = shapes[3].m;
  runs.insert(runs.end(), 300, 0);
  for (uint16_t k = 0; k < 300; ++k) runs.push_back(static_cast<uint16_t>(0x100 + k));
  runs.insert(runs.end(), {0, 9, 0, 0, 5});
  runs.insert(runs.end(), 256, 0);
  return shapes;
}

TEST(ZeroRuns, EncoderAndReaderRoundTripEveryShapeAtEveryPayloadSize) {
  for (const Shape& shape : column_shapes()) {
    const auto available = static_cast<uint16_t>(shape.m.size());
    for (size_t capacity : {size_t{4}, size_t{5}, size_t{6}, size_t{248}, size_t{249}, size_t{4089}}) {
      std::vector<uint16_t> back;
      while (back.size() < shape.m.size()) {
        const auto offset = static_cast<uint16_t>(back.size());
        std::vector<uint8_t> payload(protocol::kColumnRunHeaderBytes + capacity);
        uint16_t covered = 0;
        const size_t bytes = protocol::encode_zero_runs(shape.m.data() + offset, static_cast<uint16_t>(available - offset),
                                                        payload.data() + protocol::kColumnRunHeaderBytes, capacity, &covered);
        ASSERT_GE(covered, 1u) << shape.name << " capacity " << capacity;  // 4 bytes hold any one entry
        ASSERT_LE(bytes, capacity);
        // It stops early only for want of room: not even a record of zeros, or of one literal, fits.
        if (offset + covered < available) {
          EXPECT_LT(capacity - bytes, shape.m[offset + covered] == 0 ? 2u : 4u) << shape.name << " capacity " << capacity;
        }
        protocol::encode(protocol::ColumnRun{3, 16, true, offset, covered}, payload.data(), protocol::kColumnRunHeaderBytes);
        payload.resize(protocol::kColumnRunHeaderBytes + bytes);
        const std::vector<uint16_t> part = entries_of(payload.data(), payload.size());
        ASSERT_EQ(part.size(), covered);
        back.insert(back.end(), part.begin(), part.end());
      }
      EXPECT_EQ(back, shape.m) << shape.name << " capacity " << capacity;
    }
  }
}

TEST(ZeroRuns, BodiesTakeTwoBytesARecordAndTwoALiteral) {
  const std::vector<Shape> shapes = column_shapes();
  const auto bytes_of_shape = [](const std::vector<uint16_t>& m) {
    std::vector<uint8_t> out(4096);
    uint16_t covered = 0;
    const size_t n = protocol::encode_zero_runs(m.data(), static_cast<uint16_t>(m.size()), out.data(), out.size(), &covered);
    EXPECT_EQ(covered, m.size());
    return n;
  };
  EXPECT_EQ(bytes_of_shape(shapes[0].m), 2u * 3);            // 600 zeros: records of 255, 255, 90
  EXPECT_EQ(bytes_of_shape(shapes[1].m), 2u * 600 + 2 * 3);  // 600 literals: three records' headers
  EXPECT_EQ(bytes_of_shape(shapes[2].m), 2u * 601 + 2);      // x (0 x)…: a record per pair, as dense
  // 300 zeros + 300 literals: (255, 0) (45, 255) (0, 45); then (1, 1) (2, 1) (256 zeros:) (255, 0) (1, 0).
  EXPECT_EQ(bytes_of_shape(shapes[3].m), 2u * 7 + 2 * 302);
  EXPECT_EQ(bytes_of_shape(shapes[4].m), 2u);
  EXPECT_EQ(bytes_of_shape(shapes[5].m), 4u);
}

TEST(ZeroRuns, AHeaderWithoutRoomForALiteralCoversOnlyTheZerosBeforeIt) {
  const std::vector<uint16_t> m{0, 0, 4, 0};
  uint8_t out[3];
  uint16_t covered = 99;
  EXPECT_EQ(protocol::encode_zero_runs(m.data(), 4, out, 3, &covered), 2u);
  EXPECT_EQ(covered, 2u);
  EXPECT_EQ(protocol::encode_zero_runs(m.data() + 2, 2, out, 3, &covered), 0u);  // a literal needs 4 bytes
  EXPECT_EQ(covered, 0u);
}

// BEGIN_SCENE and every patch, in as many PATCHES as the payload needs.
void begin_scene(Harness& h, uint16_t n, protocol::SolveMode mode) {
  ASSERT_EQ(h.ask(MessageType::begin_scene, bytes_of(protocol::BeginScene{n, 1, mode})).first.type,
            static_cast<uint8_t>(MessageType::ok));
  const uint16_t per_run = protocol::patches_per_payload(kPayload, 1);
  for (uint16_t first = 0; first < n; first = static_cast<uint16_t>(first + per_run))
    ASSERT_EQ(
        h.ask(MessageType::patches, patches(first, std::min<uint16_t>(per_run, static_cast<uint16_t>(n - first)))).first.type,
        static_cast<uint8_t>(MessageType::ok));
}

// Sends a column's runs until the target holds it, zero runs or dense.
void upload_resident_column(Harness& h, uint16_t index, const std::vector<uint16_t>& m, bool zero_runs) {
  for (uint16_t offset = 0; offset < m.size();) {
    uint16_t count = std::min<uint16_t>(protocol::mantissas_per_payload(kPayload), static_cast<uint16_t>(m.size() - offset));
    const std::vector<uint8_t> payload = zero_runs
                                             ? encoded_column(index, 16, offset, m, &count)
                                             : column(index, 16, offset,
                                                      std::vector<uint16_t>(m.begin() + offset, m.begin() + offset + count));
    ASSERT_EQ(h.ask(MessageType::column, payload).first.type, static_cast<uint8_t>(MessageType::ok));
    offset = static_cast<uint16_t>(offset + count);
  }
}

TEST(Session, ZeroRunColumnsFillTheResidentMatrixExactlyAsDenseOnes) {
  constexpr uint16_t n = 40;
  Harness dense, runs;
  for (Harness* h : {&dense, &runs}) begin_scene(*h, n, protocol::SolveMode::resident);
  for (uint16_t i = 0; i < n; ++i) {
    std::vector<uint16_t> m(n);  // zeros in runs, on the diagonal and alone
    for (uint16_t j = 0; j < n; ++j)
      m[j] = (j % 9 < 4 || j == i || j == (i * 7) % n) ? 0 : static_cast<uint16_t>(900 + 13 * j + i);
    upload_resident_column(dense, i, m, false);
    upload_resident_column(runs, i, m, true);
  }
  ASSERT_EQ(runs.session.columns_loaded, n);
  EXPECT_TRUE(std::equal(runs.session.mantissas, runs.session.mantissas + n * n, dense.session.mantissas));
  EXPECT_TRUE(std::equal(runs.session.shifts, runs.session.shifts + n, dense.session.shifts));
  std::vector<uint8_t> results[2];
  for (Harness* h : {&dense, &runs}) {
    ASSERT_EQ(h->ask(MessageType::solve, bytes_of(protocol::SolveRequest{1u << 16, 1000, 0})).first.type,
              static_cast<uint8_t>(MessageType::status_reply));
    while (session_poll(h->session, 1)) {
    }
    results[h == &runs] = h->ask(MessageType::read_result, bytes_of(protocol::ResultRequest{0, n})).second;
  }
  EXPECT_EQ(results[1], results[0]);
  EXPECT_GT(runs.session.solver.report.shots, 1u);
}

TEST(Session, StreamingZeroRunsSpanPayloadsAndRunsLongerThanARecordAndAreRetransmittedOnce) {
  constexpr uint16_t n = 300;
  Harness h;
  begin_scene(h, n, protocol::SolveMode::streaming);
  h.ask(MessageType::solve, bytes_of(protocol::SolveRequest{0x80000000u, 10, 0}));
  ASSERT_EQ(h.session.state, protocol::TargetState::need_column);
  std::vector<uint16_t> m(n, 0);
  for (uint16_t j = 1; j < 4; ++j) m[j] = 100;
  for (uint16_t j = 264; j < n; ++j) m[j] = static_cast<uint16_t>(j);  // 260 zeros between
  const uint8_t next = h.session.next_slot;
  for (uint16_t offset = 0; offset < n;) {
    uint16_t covered = 0;
    const std::vector<uint8_t> wire = h.frame(MessageType::column, encoded_column(0, 16, offset, m, &covered), ++h.sequence);
    const auto first = h.feed(wire);
    const auto again = h.feed(wire);  // the answer was lost: answered again, stored once
    ASSERT_EQ(first.size(), 1u);
    ASSERT_EQ(again.size(), 1u);
    EXPECT_EQ(again[0].second, first[0].second);
    protocol::StatusReply st{};
    ASSERT_TRUE(protocol::decode(first[0].second.data(), first[0].second.size(), &st));
    offset = static_cast<uint16_t>(offset + covered);
    EXPECT_EQ(st.shooter_received, offset);
  }
  EXPECT_EQ(h.session.state, protocol::TargetState::solving);
  const uint16_t* slot = h.session.mantissas + next * n;  // n · 2 bytes is 4-aligned: slots are adjacent
  EXPECT_TRUE(std::equal(m.begin(), m.end(), slot));
}

TEST(Session, MalformedZeroRunRecordsAreRefusedSayingWhereAndChangeNothing) {
  Harness h;
  h.ask(MessageType::begin_scene, bytes_of(protocol::BeginScene{4, 1, protocol::SolveMode::resident}));
  h.ask(MessageType::patches, patches(0, 4));
  const size_t body = protocol::kColumnRunHeaderBytes;  // record offsets below are from the body's start
  struct Case {
    const char* what;
    uint8_t shift;
    uint16_t count;
    std::vector<uint8_t> records;
    ErrorCode code;
    size_t detail;
  };
  const Case cases[] = {
      {"a record header cut short", 16, 4, {2, 1, 0x10, 0x00, 0x01}, ErrorCode::bad_length, body + 4},
      {"literals missing", 16, 4, {1, 3, 1, 0, 2, 0}, ErrorCode::bad_length, body},
      {"records past the count", 16, 4, {3, 2, 1, 0, 2, 0}, ErrorCode::bad_length, body},
      {"records short of the count", 16, 4, {2, 1, 1, 0}, ErrorCode::bad_length, body + 4},
      {"an empty record", 16, 4, {0, 0, 4, 0}, ErrorCode::bad_length, body},
      {"a byte after the count", 16, 4, {4, 0, 9}, ErrorCode::bad_length, body + 2},
      {"a record after the count", 16, 4, {4, 0, 0, 1, 5, 0}, ErrorCode::bad_length, body + 2},
      {"a dense body under the flag", 16, 4, {1, 0, 2, 0, 3, 0, 4, 0}, ErrorCode::bad_length, body + 4},
      {"no body at all", 16, 4, {}, ErrorCode::bad_length, body},
      {"a literal above 1", 8, 4, {1, 1, 0x01, 0x02, 2, 0}, ErrorCode::bad_column, 0},  // 513 > 2^8
      {"more entries than patches", 16, 5, {5, 0}, ErrorCode::out_of_range, 0},
  };
  for (const Case& c : cases) {
    const protocol::ErrorReply e = h.error_of(h.ask(MessageType::column, zero_run_column(0, c.shift, 0, c.count, c.records)));
    EXPECT_EQ(e.code, c.code) << c.what;
    if (c.code == ErrorCode::bad_length) {
      EXPECT_EQ(e.detail, c.detail) << c.what;
    }
    EXPECT_EQ(h.session.columns_loaded, 0) << c.what;  // nothing acted on
    EXPECT_EQ(h.session.column_offset, 0) << c.what;
  }
  // The same column, well formed, after all that: two zeros, a literal, a zero.
  EXPECT_EQ(h.ask(MessageType::column, zero_run_column(0, 16, 0, 4, {2, 1, 0x34, 0x12, 1, 0})).first.type,
            static_cast<uint8_t>(MessageType::ok));
  EXPECT_EQ(h.session.columns_loaded, 1);
  EXPECT_EQ(std::vector<uint16_t>(h.session.mantissas, h.session.mantissas + 4), (std::vector<uint16_t>{0, 0, 0x1234, 0}));
}

}  // namespace
}  // namespace radbake::fw
