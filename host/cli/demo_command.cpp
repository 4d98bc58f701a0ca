// `radbake demo`: solves the built-in test scene on the emulator board (the firmware's fixed-point
// solver, reached through the wire protocol, as a real board would be) and in double precision
// on the host, and prints both side by side.
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>

#include "commands.h"
#include "fixed/fixed_solve.h"
#include "reference/reference_solver.h"
#include "analytic/analytic_scenes.h"
#include "target/emulator_transport.h"
#include "target/remote_solve.h"

namespace radbake::cli {
namespace {

constexpr const char* kFaceNames[6] = {"left (red)", "right (green)", "floor", "ceiling (light)", "back", "front"};

// A unit cube with Cornell-box colours: red −x wall, green +x wall, white elsewhere, and the
// ceiling (+y) emitting. Faces are indexed as cube_room() orders them.
RadiosityProblem demo_room() {
  const double white[3] = {0.725, 0.71, 0.68};
  const double red[3] = {0.63, 0.065, 0.05};
  const double green[3] = {0.14, 0.45, 0.091};
  std::vector<double> rho, e(18, 0.0);
  for (int face = 0; face < 6; ++face) {
    const double* c = face == 0 ? red : face == 1 ? green : white;
    rho.insert(rho.end(), c, c + 3);
  }
  e[3 * 3 + 0] = 17.0, e[3 * 3 + 1] = 12.0, e[3 * 3 + 2] = 4.0;
  return cube_room(3, std::move(rho), std::move(e));
}

struct DemoOptions {
  double tolerance = 1e-6;
  int form_factor_bits = 16;
  bool json = false;
};

int run_demo(const DemoOptions& o) {
  const RadiosityProblem room = demo_room();
  const QuantisedScene q = quantise(room, {o.form_factor_bits, kRadiosityBoundBitsMax});
  EmulatorTransport emulator;
  TargetLink link(emulator);
  const protocol::HelloReply& target = link.handshake();
  RemoteSolveOptions solve_options;
  solve_options.tolerance = o.tolerance;
  const FixedSolveResult fixed = solve_on_target(link, q, TargetMode::automatic, solve_options);
  const ReferenceResult exact = make_reference_solver("direct")->solve(room, {});

  double max_relative = 0;
  for (std::size_t k = 0; k < exact.radiosity.size(); ++k)
    max_relative = std::max(max_relative, std::abs(fixed.radiosity[k] - exact.radiosity[k]) / exact.radiosity[k]);

  if (o.json) {
    nlohmann::json out;
    out["scene"] = {{"name", "built-in Cornell-coloured cube"}, {"patches", room.patch_count}, {"channels", 3}};
    out["target"] = {{"name", target.target_name}, {"arena_bytes", target.arena_bytes}, {"session", target.session}};
    out["link"] = {{"bytes_sent", link.stats().bytes_sent},
                   {"bytes_received", link.stats().bytes_received},
                   {"frames_sent", link.stats().frames_sent},
                   {"retransmits", link.stats().retransmits}};
    out["solve"] = {{"shots", fixed.report.shots},
                    {"stop", fw::stop_reason_name(fixed.report.stop)},
                    {"unshot_fraction", fixed.unshot_fraction},
                    {"residue_fraction", fixed.residue_fraction},
                    {"saturations", fixed.report.saturations},
                    {"max_relative_error_vs_direct", max_relative}};
    out["radiosity"] = {{"fixed", fixed.radiosity}, {"direct", exact.radiosity}};
    std::printf("%s\n", out.dump(2).c_str());
    return 0;
  }
  std::printf("radbake demo: the built-in Cornell-coloured cube, 6 patches, 3 channels, solved on '%s'\n\n", target.target_name);
  std::printf("%-16s %32s %32s\n", "face", "target, fixed point (R G B)", "host, direct double (R G B)");
  for (int f = 0; f < 6; ++f) {
    std::printf("%-16s", kFaceNames[f]);
    for (int c = 0; c < 3; ++c) std::printf(" %10.6f", fixed.radiosity[static_cast<std::size_t>(f) * 3 + c]);
    std::printf(" ");
    for (int c = 0; c < 3; ++c) std::printf(" %10.6f", exact.radiosity[static_cast<std::size_t>(f) * 3 + c]);
    std::printf("\n");
  }
  std::printf("\nshots %u (%s), unshot %.3g of emitted, rounding residue %.3g, saturations %u\n", fixed.report.shots,
              fw::stop_reason_name(fixed.report.stop), fixed.unshot_fraction, fixed.residue_fraction, fixed.report.saturations);
  std::printf("largest relative difference, fixed point vs direct: %.3g\n", max_relative);
  std::printf(
      "link: %llu bytes sent, %llu received, %llu frames, %llu retransmits\n",
      static_cast<unsigned long long>(link.stats().bytes_sent), static_cast<unsigned long long>(link.stats().bytes_received),
      static_cast<unsigned long long>(link.stats().frames_sent), static_cast<unsigned long long>(link.stats().retransmits));
  return 0;
}

}  // namespace

void add_demo_command(CLI::App& app) {
  auto options = std::make_shared<DemoOptions>();
  CLI::App* demo = app.add_subcommand("demo", "Solve the built-in test scene on the host and print the result");
  demo->add_option("--tolerance", options->tolerance, "Unshot fraction of the emitted power at which to stop")
      ->check(CLI::Range(0.0, 1.0));
  demo->add_option("--ff-bits", options->form_factor_bits, "Form-factor mantissa bits")->check(CLI::Range(1, 16));
  demo->add_flag("--json", options->json, "Print a JSON report instead of a table");
  demo->callback([options] {
    const int code = run_demo(*options);
    if (code != 0) throw CLI::RuntimeError(code);
  });
}

}  // namespace radbake::cli
