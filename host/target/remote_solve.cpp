#include "target/remote_solve.h"

#include <algorithm>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>

#include "radbake/protocol/wire.h"
#include "target/column_window.h"
#include "session/session.h"

namespace radbake {
namespace {

using protocol::MessageType;
using protocol::SolveMode;

constexpr std::uint32_t kMaxPatches = 65535;  // a patch count is a u16 on the wire

template <typename Message>
std::vector<std::uint8_t> payload_of(const Message& m) {
  std::vector<std::uint8_t> out(64);
  out.resize(protocol::encode(m, out.data(), out.size()));
  return out;
}

}  // namespace

std::uint16_t largest_scene(std::uint32_t arena_bytes, std::uint8_t channels, TargetMode requested) {
  const SolveMode mode = requested == TargetMode::resident ? SolveMode::resident : SolveMode::streaming;
  const auto fits = [&](std::uint32_t n) {
    const std::size_t bytes = fw::session_arena_bytes(mode, static_cast<std::uint16_t>(n), channels);
    return bytes != 0 && bytes <= arena_bytes;
  };
  // The bytes grow with the count: bisect for the last count that fits (at most 17 steps).
  std::uint32_t lo = 0, hi = kMaxPatches;  // lo fits (0 trivially), hi + 1 does not
  if (fits(hi)) return static_cast<std::uint16_t>(hi);
  while (hi - lo > 1) {
    const std::uint32_t mid = lo + (hi - lo) / 2;
    (fits(mid) ? lo : hi) = mid;
  }
  return static_cast<std::uint16_t>(lo);
}

SolveMode choose_mode(const protocol::HelloReply& target, std::size_t n, std::uint8_t channels, TargetMode requested) {
  const std::string name = target.target_name;
  if (channels > target.max_channels)
    throw std::runtime_error("target '" + name + "' solves at most " + std::to_string(target.max_channels) + " channels");
  // One record of each run must fit a payload, or the runs would be empty (and never end).
  const std::size_t smallest = std::max({4 + protocol::patch_record_bytes(channels), protocol::kColumnRunHeaderBytes + 2,
                                         protocol::kResultRunHeaderBytes + 4u * channels});
  if (target.max_payload < smallest)
    throw std::runtime_error("target '" + name + "' takes payloads of " + std::to_string(target.max_payload) +
                             " bytes; a scene of " + std::to_string(channels) + " channels needs at least " +
                             std::to_string(smallest));
  const std::string scene = std::to_string(n) + " patches and " + std::to_string(channels) + " channels";
  const std::uint16_t most = largest_scene(target.arena_bytes, channels, requested);
  const std::string largest = "; the most it takes is " + std::to_string(most) + " patches";
  if (n > kMaxPatches)
    throw CapacityError(
        "a scene of " + scene + " is more than the " + std::to_string(kMaxPatches) + " patches a target addresses" + largest, 0,
        target.arena_bytes, most);
  const auto count = static_cast<std::uint16_t>(n);
  const std::size_t resident = fw::session_arena_bytes(SolveMode::resident, count, channels);
  const std::size_t streaming = fw::session_arena_bytes(SolveMode::streaming, count, channels);
  const auto fits = [&](std::size_t bytes) { return bytes != 0 && bytes <= target.arena_bytes; };
  if (requested == TargetMode::resident && !fits(resident))
    throw CapacityError("resident mode needs " + std::to_string(resident) + " bytes for " + scene + "; target '" + name +
                            "' has " + std::to_string(target.arena_bytes) + largest,
                        resident, target.arena_bytes, most);
  if (requested != TargetMode::streaming && fits(resident)) return SolveMode::resident;
  if (fits(streaming)) return SolveMode::streaming;
  throw CapacityError("a scene of " + scene + " needs " + std::to_string(streaming) + " bytes even streaming; target '" + name +
                          "' has " + std::to_string(target.arena_bytes) + largest,
                      streaming, target.arena_bytes, most);
}

RemoteScene::RemoteScene(TargetLink& link, const QuantisedScene& scene, TargetMode mode, ColumnEncoding encoding)
    : link_(link),
      scene_(&scene),
      mode_(choose_mode(link.target(), scene.patch_count, scene.channel_count, mode)),
      encoding_(encoding) {
  link_.request(MessageType::begin_scene, payload_of(protocol::BeginScene{scene.patch_count, scene.channel_count, mode_}));
  send_patches();
  if (mode_ == SolveMode::resident)
    for (std::uint16_t i = 0; i < scene.patch_count; ++i) send_column(i);
}

void RemoteScene::update_materials(const QuantisedScene& scene) {
  if (scene.patch_count != scene_->patch_count || scene.channel_count != scene_->channel_count)
    throw std::invalid_argument("a material change keeps the patches: a new geometry needs a new RemoteScene");
  scene_ = &scene;
  send_patches();
}

// Whether an out_of_order refusal of the run at `at` says that the target took one of the runs
// abandoned there (PayloadShrunk: each may or may not have been acted on, its answer lost), and
// which: the entries it held. The target's `value` is where it expects the next run; `detail`
// names the field it checked (the index of the run, or of the column when a run completed it).
std::optional<std::uint16_t> RemoteScene::taken_abandoned(const TargetError& e, std::uint16_t at, std::uint16_t column,
                                                          const std::vector<std::uint16_t>& abandoned) const {
  if (e.reply().code != protocol::ErrorCode::out_of_order) return std::nullopt;
  for (const std::uint16_t count : abandoned) {
    const std::uint32_t end = std::uint32_t{at} + count;
    const bool completes_column = column != protocol::kNoPatch && end == scene_->patch_count;
    if (completes_column ? (e.reply().detail == column && e.reply().value == column + 1u)
                         : (e.reply().detail == at && e.reply().value == end))
      return count;
  }
  return std::nullopt;
}

void RemoteScene::send_patches() {
  const QuantisedScene& q = *scene_;
  const std::uint8_t channels = q.channel_count;
  std::vector<std::uint16_t> abandoned;  // runs from `first` given up on since the last answer
  for (std::uint32_t first = 0; first < q.patch_count;) {
    const std::uint16_t per_run = protocol::patches_per_payload(link_.payload_budget(), channels);
    const auto count = static_cast<std::uint16_t>(std::min<std::uint32_t>(per_run, q.patch_count - first));
    std::vector<std::uint8_t> payload(4 + count * protocol::patch_record_bytes(channels));
    protocol::WireWriter w(payload.data(), payload.size());
    w.u16(static_cast<std::uint16_t>(first));
    w.u16(count);
    for (std::uint32_t i = first; i < first + count; ++i) {
      w.u32(q.area[i]);
      for (std::uint8_t c = 0; c < channels; ++c) w.u16(q.reflectance[i * channels + c]);
      for (std::uint8_t c = 0; c < channels; ++c) w.u32(q.emission[i * channels + c]);
    }
    try {
      link_.request(MessageType::patches, payload, payload.size());
      first += count;
    } catch (const PayloadShrunk&) {
      abandoned.push_back(count);  // again from `first`, smaller (from 0 the target always starts over)
      continue;
    } catch (const TargetError& e) {
      const auto taken = taken_abandoned(e, static_cast<std::uint16_t>(first), protocol::kNoPatch, abandoned);
      if (!taken) throw;
      first += *taken;
    }
    abandoned.clear();
  }
}

// One payload of the column from `offset`: zero runs when they take fewer bytes per entry than
// dense mantissas (then they also hold more entries), else dense.
std::vector<std::uint8_t> RemoteScene::column_run_payload(std::uint16_t column, std::uint16_t offset,
                                                          std::uint16_t* count) const {
  const QuantisedScene& q = *scene_;
  const FormFactorColumn f = q.column(column);
  const std::uint16_t max_payload = link_.payload_budget();
  const auto remaining = static_cast<std::uint16_t>(q.patch_count - offset);
  protocol::ColumnRun run{column, f.shift, false, offset, std::min(protocol::mantissas_per_payload(max_payload), remaining)};
  std::vector<std::uint8_t> payload(max_payload);
  std::uint8_t* body = payload.data() + protocol::kColumnRunHeaderBytes;
  std::size_t body_bytes = 2u * run.count;
  if (encoding_ == ColumnEncoding::smallest) {
    std::uint16_t covered = 0;
    const std::size_t bytes = protocol::encode_zero_runs(f.mantissa + offset, remaining, body,
                                                         max_payload - protocol::kColumnRunHeaderBytes, &covered);
    if (bytes < 2u * covered) {
      run.zero_runs = true;
      run.count = covered;
      body_bytes = bytes;
    }
  }
  if (!run.zero_runs) {
    protocol::WireWriter w(body, body_bytes);
    for (std::uint32_t j = offset; j < std::uint32_t{offset} + run.count; ++j) w.u16(f.mantissa[j]);
  }
  protocol::encode(run, payload.data(), protocol::kColumnRunHeaderBytes);
  payload.resize(protocol::kColumnRunHeaderBytes + body_bytes);
  *count = run.count;
  return payload;
}

// Resident: run after run, each starting where the target's count of the column will be.
void RemoteScene::send_column(std::uint16_t column) {
  std::vector<std::uint16_t> abandoned;  // runs from `offset` given up on since the last answer
  for (std::uint32_t offset = 0; offset < scene_->patch_count;) {
    std::uint16_t count = 0;
    const auto at = static_cast<std::uint16_t>(offset);
    try {
      const std::vector<std::uint8_t> payload = column_run_payload(column, at, &count);
      link_.request(MessageType::column, payload, payload.size());
      offset += count;  // at least one: a payload holds a record or a mantissa
    } catch (const PayloadShrunk&) {
      abandoned.push_back(count);
      continue;
    } catch (const TargetError& e) {
      const auto taken = taken_abandoned(e, at, column, abandoned);
      if (!taken) throw;
      offset += *taken;
    }
    abandoned.clear();
  }
}

FixedSolveResult RemoteScene::solve(const RemoteSolveOptions& options) {
  const protocol::SolveRequest request{to_fraction_q32(options.tolerance), options.max_shots,
                                       static_cast<std::uint8_t>(options.lookahead ? protocol::kSolveLookahead : 0)};
  const std::uint16_t n = scene_->patch_count;
  protocol::StatusReply status = status_of(link_.request(MessageType::solve, payload_of(request)), n);
  const auto report = [&] {
    if (options.progress) options.progress(status);
  };
  report();
  if (mode_ == SolveMode::streaming) {
    // The columns through the window (column_window.h): its answers follow the target's own
    // account of what it holds, so a lost or repeated frame never confuses the two sides.
    ColumnWindow window(link_, n, [this](std::uint16_t column, std::uint16_t offset, std::uint16_t* count) {
      return column_run_payload(column, offset, count);
    });
    status = window.drive(status, options.progress);
    runs_sent_ahead_ += window.runs_sent_ahead();
  }
  // Resident: polled until the target stops (at max_shots at the latest).
  while (status.state == protocol::TargetState::solving) {
    std::this_thread::sleep_for(options.poll_interval);
    status = status_of(link_.request(MessageType::status, {}), n);
    report();
  }
  if (status.state != protocol::TargetState::done)
    throw std::runtime_error(std::string("target '") + link_.target().target_name +
                             "' failed the solve: " + fw::solver_error_name(static_cast<fw::SolverError>(status.solver_error)));

  FixedSolveResult result;
  result.radiosity_lsb = read_results();
  result.radiosity.resize(result.radiosity_lsb.size());
  for (std::size_t k = 0; k < result.radiosity.size(); ++k)
    result.radiosity[k] = result.radiosity_lsb[k] / scene_->radiosity_scale;
  result.report.shots = status.shots;
  result.report.emitted_power = status.emitted_power;
  result.report.unshot_power = status.unshot_power;
  result.report.residue_q16 = status.residue_q16;
  result.report.saturations = status.saturations;
  result.report.stop = static_cast<fw::StopReason>(status.stop);
  result.report.error = static_cast<fw::SolverError>(status.solver_error);
  const double emitted = static_cast<double>(status.emitted_power);
  result.unshot_fraction = emitted > 0 ? static_cast<double>(status.unshot_power) / emitted : 0.0;
  result.residue_fraction = emitted > 0 ? static_cast<double>(status.residue_q16) / 65536.0 / emitted : 0.0;
  return result;
}

std::vector<std::uint32_t> RemoteScene::read_results() {
  const QuantisedScene& q = *scene_;
  const std::uint8_t channels = q.channel_count;
  std::vector<std::uint32_t> values;
  values.reserve(static_cast<std::size_t>(q.patch_count) * channels);
  for (std::uint32_t first = 0; first < q.patch_count;) {
    const std::uint16_t per_run = protocol::results_per_payload(link_.payload_budget(), channels);
    const auto count = static_cast<std::uint16_t>(std::min<std::uint32_t>(per_run, q.patch_count - first));
    Answer a;
    try {
      a = link_.request(MessageType::read_result, payload_of(protocol::ResultRequest{static_cast<std::uint16_t>(first), count}),
                        protocol::kResultRunHeaderBytes + 4u * channels * count);  // the answer's size
    } catch (const PayloadShrunk&) {
      continue;  // reading changes nothing: ask again for fewer
    }
    protocol::ResultRun run{};
    if (a.type != MessageType::result || !protocol::decode(a.payload.data(), a.payload.size(), &run) || run.first != first ||
        run.count != count || run.channels != channels)
      throw LinkError("READ_RESULT answered with a malformed or mismatched RESULT");
    protocol::WireReader r(a.payload.data() + protocol::kResultRunHeaderBytes,
                           a.payload.size() - protocol::kResultRunHeaderBytes);
    for (std::size_t k = 0; k < std::size_t{count} * channels; ++k) values.push_back(r.u32());
    first += count;
  }
  return values;
}

FixedSolveResult solve_on_target(TargetLink& link, const QuantisedScene& scene, TargetMode mode,
                                 const RemoteSolveOptions& options) {
  try {
    RemoteScene remote(link, scene, mode, options.column_encoding);
    return remote.solve(options);
  } catch (const TargetResetError&) {
    link.handshake();  // a new session: everything the target had is gone, so start over once
    RemoteScene remote(link, scene, mode, options.column_encoding);
    return remote.solve(options);
  }
}

}  // namespace radbake
