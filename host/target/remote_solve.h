// Solving a quantised scene on a target: the mode chosen from the target's capacity, the scene
// uploaded once, the solve driven (polled when resident, served column by column when
// streaming), the result read back. A material change re-sends reflectance and emission only.
#pragma once

#include <chrono>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "fixed/fixed_solve.h"
#include "target/target_link.h"

namespace radbake {

enum class TargetMode { automatic, resident, streaming };

// How COLUMN runs are sent: `smallest` picks per run between dense mantissas and zero runs
// (protocol/messages.h), whichever takes fewer bytes an entry; `dense` never uses zero runs (for
// comparisons: the target stores the same column either way).
enum class ColumnEncoding { smallest, dense };

// A scene the target cannot hold: what it needs (0 past the 65535 patches a target addresses), the
// target's arena, and the most patches of its channels that would fit (0: none).
class CapacityError : public std::runtime_error {
 public:
  CapacityError(const std::string& what, std::size_t needed, std::uint32_t arena, std::uint16_t largest)
      : std::runtime_error(what), needed_bytes(needed), arena_bytes(arena), largest_fit(largest) {}
  std::size_t needed_bytes;
  std::uint32_t arena_bytes;
  std::uint16_t largest_fit;
};

// Resident when the matrix fits beside the patches, else streaming, else a CapacityError that
// names the scene's and the target's sizes and the most patches that fit. A requested mode that
// does not fit is refused too. Pure: a bake calls it with the mesh's count before the form factors.
protocol::SolveMode choose_mode(const protocol::HelloReply& target, std::size_t patches, std::uint8_t channels,
                                TargetMode requested);

// The most patches of `channels` that an arena of `arena_bytes` holds in `requested` (automatic:
// either mode, so streaming's); 0 when not even one does.
std::uint16_t largest_scene(std::uint32_t arena_bytes, std::uint8_t channels, TargetMode requested);

struct RemoteSolveOptions {
  double tolerance = 1e-4;
  std::uint32_t max_shots = 1'000'000;
  std::chrono::milliseconds poll_interval{5};  // between STATUS requests of a resident solve
  // Choose each shooter one shot early, so that streaming sends the following column while the
  // target shoots (link and solver overlap). The in-process twin is solve_fixed with lookahead.
  bool lookahead = true;
  ColumnEncoding column_encoding = ColumnEncoding::smallest;   // solve_on_target's RemoteScene
  std::function<void(const protocol::StatusReply&)> progress;  // after every STATUS
};

class RemoteScene {
 public:
  // BEGIN_SCENE, PATCHES and (resident) every COLUMN. The link must have done its handshake.
  RemoteScene(TargetLink& link, const QuantisedScene& scene, TargetMode mode = TargetMode::automatic,
              ColumnEncoding encoding = ColumnEncoding::smallest);

  // SOLVE, then drive it to the end, then READ_RESULT. unshot_lsb and shooters stay empty: the
  // target keeps them.
  FixedSolveResult solve(const RemoteSolveOptions& options);

  // New reflectance and emission for the same geometry: PATCHES only, no form factors.
  void update_materials(const QuantisedScene& scene);

  protocol::SolveMode mode() const { return mode_; }
  // Streaming: column runs sent while their patch was only the following shooter, ahead of need.
  std::uint64_t runs_sent_ahead() const { return runs_sent_ahead_; }

 private:
  void send_patches();
  void send_column(std::uint16_t column);  // resident: the whole column, run by run
  // Runs are built at the link's payload budget, which shrinks while damage persists; a run given
  // up on for a smaller one (PayloadShrunk) may have reached the target all the same.
  std::optional<std::uint16_t> taken_abandoned(const TargetError& e, std::uint16_t at, std::uint16_t column,
                                               const std::vector<std::uint16_t>& abandoned) const;
  // The COLUMN payload of the run from `offset`; *count: the entries it holds.
  std::vector<std::uint8_t> column_run_payload(std::uint16_t column, std::uint16_t offset, std::uint16_t* count) const;
  std::vector<std::uint32_t> read_results();
  TargetLink& link_;
  const QuantisedScene* scene_;
  protocol::SolveMode mode_;
  ColumnEncoding encoding_;
  std::uint64_t runs_sent_ahead_ = 0;
};

// The whole job with recovery: if the target resets mid-session, handshake again and redo the
// upload and solve once; a second reset is an error.
FixedSolveResult solve_on_target(TargetLink& link, const QuantisedScene& scene, TargetMode mode,
                                 const RemoteSolveOptions& options);

}  // namespace radbake
