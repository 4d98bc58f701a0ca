// `radbake bench SCENE [--quick] [--out DIR]`: what each knob of the bake buys. A reference solve
// (fine mesh, best form factors, double precision, converged far below any tolerance), then every
// sweep point (bench/sweep.h) baked in a child process, compared with the reference, timed per
// stage; DIR gets bench.csv, bench.md and bench.png (error against time, Pareto front, presets).
#include <sys/resource.h>

#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "bake/quality.h"
#include "bench/bake_point.h"
#include "bench/bench_table.h"
#include "bench/double_solve.h"
#include "bench/field_error.h"
#include "bench/pareto.h"
#include "bench/pareto_plot.h"
#include "bench/sweep.h"
#include "commands.h"
#include "io/atomic_file.h"

namespace radbake::cli {
namespace {

namespace fs = std::filesystem;
using bench::BenchRow;

struct BenchCommandOptions {
  fs::path scene;
  fs::path out = "bench";
  bool quick = false;
};

long own_peak_rss_kib() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss;
}

bench::StageSeconds stage_seconds(const nlohmann::json& report) {
  bench::StageSeconds s;
  for (const nlohmann::json& stage : report.at("stages")) {
    const std::string name = stage.at("stage");
    const double t = stage.at("seconds");
    if (name == "load") s.load = t;
    else if (name == "mesh") s.mesh = t;
    else if (name == "form_factors") s.form_factors = t;
    else if (name == "quantise") s.quantise = t;
    else if (name == "solve") s.solve = t;
    else if (name == "display") s.display = t;
  }
  return s;
}

BenchRow row_of(const bench::SweepPoint& p) {
  BenchRow row;
  row.name = p.name;
  row.knob = p.knob;
  row.value = p.value;
  row.preset = p.preset;
  return row;
}

double patch_size_of(const bench::SweepPoint& p, double extent) {
  return extent / (p.patches_per_extent > 0 ? p.patches_per_extent : bake::preset(bake::Quality::normal).patches_per_extent);
}

// The point solved in doubles on the host, with the normal preset's mesh, form factors and tolerance.
BenchRow double_point(const bench::SweepPoint& p, const fs::path& scene, double extent, const bench::PatchField& reference) {
  const bake::BakeSettings normal = bake::preset(bake::Quality::normal);
  const bench::DoubleSolve d = bench::solve_in_double(scene, {patch_size_of(p, extent), normal.form_factors, "southwell", normal.tolerance});
  BenchRow row = row_of(p);
  row.patches = static_cast<int>(d.field.size());
  row.seconds = d.seconds;
  row.shots = static_cast<std::uint64_t>(d.row_ops);  // Southwell: one row operation is one shot
  row.stop = d.converged ? "converged" : "limit";
  row.peak_rss_kib = own_peak_rss_kib();
  row.rss_scope = "bench";
  row.error = bench::field_error(d.field, reference);
  return row;
}

BenchRow baked_point(const bench::SweepPoint& p, const fs::path& scene, double extent, const bench::PatchField& reference,
                     const fs::path& points_dir) {
  std::vector<std::string> args = p.bake_args;
  if (p.patches_per_extent > 0) args.insert(args.end(), {"--patch-size", std::to_string(patch_size_of(p, extent))});
  args.emplace_back("--no-cache");  // form factors computed every time: their cost is what is measured
  const fs::path dir = points_dir / p.name;
  fs::remove_all(dir);  // a bake into a folder holding an earlier one would reuse its stages (the stage rule)
  const bench::BakedPoint baked = bench::bake_point(fs::read_symlink("/proc/self/exe"), scene, args, dir, points_dir / (p.name + ".log"));
  const nlohmann::json& r = baked.report;
  BenchRow row = row_of(p);
  row.patches = r.at("scene").at("patches");
  row.seconds = stage_seconds(r);
  row.shots = r.at("solve").at("shots");
  row.stop = r.at("solve").at("stop");
  row.link_bytes = r.at("link").at("bytes_sent");
  row.peak_rss_kib = baked.peak_rss_kib;
  row.rss_scope = "point";
  row.error = bench::field_error(baked.field, reference);
  return row;
}

int run_bench(const BenchCommandOptions& o) {
  const bench::Sweep sweep = bench::make_sweep(o.quick);
  fs::create_directories(o.out / "points");
  const double extent = bench::scene_extent(o.scene);

  const bench::ReferenceSpec& ref = sweep.reference;
  std::fprintf(stderr, "reference: %s, %d samples, patch size %.4g (extent/%g), gauss-seidel to %g ...\n", ref.form_factors.name.c_str(),
               ref.form_factors.samples, extent / ref.patches_per_extent, ref.patches_per_extent, ref.tolerance);
  const bench::DoubleSolve reference =
      bench::solve_in_double(o.scene, {extent / ref.patches_per_extent, ref.form_factors, "gauss-seidel", ref.tolerance});
  std::fprintf(stderr, "reference: %zu patches, form factors %.2f s, solve %.2f s\n", reference.field.size(),
               reference.seconds.form_factors, reference.seconds.solve);

  std::vector<BenchRow> rows;
  for (std::size_t k = 0; k < sweep.points.size(); ++k) {
    const bench::SweepPoint& p = sweep.points[k];
    rows.push_back(p.double_solver ? double_point(p, o.scene, extent, reference.field)
                                   : baked_point(p, o.scene, extent, reference.field, o.out / "points"));
    const BenchRow& r = rows.back();
    std::fprintf(stderr, "[%zu/%zu] %-24s %5d patches %8.3f s  patch RMS %.3g  surface RMS %.3g\n", k + 1, sweep.points.size(),
                 p.name.c_str(), r.patches, r.seconds.solution(), r.error.patch_rms, r.error.surface_rms);
  }

  std::vector<bench::TradePoint> trade;
  for (const BenchRow& r : rows) trade.push_back({r.seconds.solution(), r.error.patch_rms});
  const std::vector<bool> front = bench::pareto_front(trade);
  for (std::size_t k = 0; k < rows.size(); ++k) rows[k].on_front = front[k];

  write_file_atomically(o.out / "bench.csv", [&](std::ostream& s) { bench::write_bench_csv(s, rows); });
  write_file_atomically(o.out / "bench.md", [&](std::ostream& s) {
    s << "Sweep of " << o.scene.filename().string() << (o.quick ? " (quick)" : "") << "; reference: " << ref.form_factors.name << ", "
      << ref.form_factors.samples << " samples, " << reference.field.size() << " patches, Gauss–Seidel to " << ref.tolerance
      << ". Errors are relative to the reference (bench/field_error.h).\n\n";
    bench::write_bench_markdown(s, rows);
  });
  std::printf("wrote %s/bench.csv and bench.md (%zu points)\n", o.out.string().c_str(), rows.size());
  if (const auto gnuplot = bench::find_gnuplot()) {
    bench::write_pareto_plot(o.out, rows, *gnuplot, "radbake bench: " + o.scene.filename().string() + (o.quick ? " (quick)" : ""));
    std::printf("wrote %s/bench.png\n", o.out.string().c_str());
  } else {
    std::printf("gnuplot is not installed (Debian: gnuplot-nox): bench.png not drawn\n");
  }
  return 0;
}

}  // namespace

void add_bench_command(CLI::App& app) {
  auto o = std::make_shared<BenchCommandOptions>();
  CLI::App* cmd = app.add_subcommand("bench", "Measure error against time of the bake's knobs and presets, against a reference solve");
  cmd->add_option("SCENE", o->scene, "Scene file (OBJ+MTL, glTF, glb)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--out", o->out, "Output folder: bench.csv, bench.md, bench.png, and each point's bake under points/ (default: bench)");
  cmd->add_flag("--quick", o->quick, "A tiny sweep on coarse patches (seconds; for CI)");
  cmd->callback([o] { run_bench(*o); });
}

}  // namespace radbake::cli
