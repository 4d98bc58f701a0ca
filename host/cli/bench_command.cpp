// `radbake bench SCENE [--quick] [--sweep knobs|elements] [--out DIR]`: what each knob of the bake buys. A reference solve
// (fine mesh, best form factors, double precision, converged far below any tolerance), then every
// sweep point (bench/sweep.h) baked in a child process, compared with the reference, timed per
// stage, its view compared with the reference's (bench/view_comparison.h); DIR gets bench.csv,
// bench.md and bench.png (error against time, Pareto front, presets).
#include <sys/resource.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "bake/bake_report.h"
#include "bake/display_stage.h"
#include "bake/quality.h"
#include "bake/stage.h"
#include "bench/bake_point.h"
#include "bench/bench_table.h"
#include "bench/double_solve.h"
#include "bench/element_sweep.h"
#include "bench/field_error.h"
#include "bench/pareto.h"
#include "bench/pareto_plot.h"
#include "bench/reference_view.h"
#include "bench/surface_means.h"
#include "bench/sweep.h"
#include "bench/view_comparison.h"
#include "commands.h"
#include "io/atomic_file.h"
#include "scene/load_scene.h"
#include "target/qemu_target.h"

namespace radbake::cli {
namespace {

namespace fs = std::filesystem;
using bench::BenchRow;

struct BenchCommandOptions {
  fs::path scene;
  fs::path out = "bench";
  bool quick = false;
  std::string sweep = "knobs";  // or "elements": the two-level solve's grid (bench/element_sweep.h)
  int repeat = 1;
};

long own_peak_rss_kib() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss;
}

// A stage the log names that is not registered (a report of another radbake) counts before the display.
bake::Phase phase_of(const std::string& name) {
  for (const bake::Stage& stage : bake::registered_stages())
    if (stage.name == name) return stage.phase;
  return bake::Phase::solve;
}

bench::StageSeconds stage_seconds(const bake::StageLog& stages) {
  bench::StageSeconds s;
  for (const bake::StageEntry& stage : stages.entries) {
    const std::string& name = stage.stage;
    const double t = stage.seconds;
    if (name == "load") s.load = t;
    else if (name == "mesh") s.mesh = t;
    else if (name == "form_factors") s.form_factors = t;
    else if (name == "quantise") s.quantise = t;
    else if (name == "solve") s.solve = t;
    else if (name == "display") s.display = t;
    else if (phase_of(name) == bake::Phase::display) s.display += t;
    else s.other += t;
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

double patch_size_of(const bench::SweepPoint& p, double scale) {
  return scale / (p.patches_per_scale > 0 ? p.patches_per_scale : bake::preset(bake::Quality::normal).patches_per_scale);
}

// A point measured but not yet compared: the reference is solved after every bake, since a child
// process's ru_maxrss starts at its parent's peak (Linux carries the spawning process's high-water
// mark through exec: the first full sweep showed the reference's 443 MiB on every point).
struct MeasuredPoint {
  BenchRow row;  // all but the errors
  bench::PatchField field;
  fs::path dir;                                  // the point's folder
  std::optional<bake::BakeReport> report;        // a baked point's report.json
  std::optional<bench::DoubleSolve> in_process;  // the double solve's mesh and radiosity, for its view
};

// The point solved in doubles on the host, with the normal preset's mesh, form factors and tolerance.
MeasuredPoint double_point(const bench::SweepPoint& p, const fs::path& scene, double scale, const fs::path& points_dir) {
  const bake::BakeSettings normal = bake::preset(bake::Quality::normal);
  MeasuredPoint m{row_of(p),
                  {},
                  points_dir / p.name,
                  std::nullopt,
                  bench::solve_in_double(scene, {patch_size_of(p, scale), normal.form_factors, "southwell", normal.tolerance})};
  const bench::DoubleSolve& d = *m.in_process;
  m.field = d.field;
  m.row.patches = static_cast<int>(d.field.size());
  m.row.seconds = d.seconds;
  m.row.shots = static_cast<std::uint64_t>(d.row_ops);  // Southwell: one row operation is one shot
  m.row.stop = d.converged ? "converged" : "limit";
  m.row.peak_rss_kib = own_peak_rss_kib();
  m.row.rss_scope = "bench";
  return m;
}

MeasuredPoint baked_point(const bench::SweepPoint& p, const fs::path& scene, double scale, const fs::path& points_dir) {
  std::vector<std::string> args = p.bake_args;
  if (p.patches_per_scale > 0) args.insert(args.end(), {"--patch-size", std::to_string(patch_size_of(p, scale))});
  args.emplace_back("--no-cache");  // form factors computed every time: their cost is what is measured
  const fs::path dir = points_dir / p.name;
  fs::remove_all(dir);  // a bake into a folder holding an earlier one would reuse its stages (the stage rule)
  bench::BakedPoint baked = bench::bake_point(fs::read_symlink("/proc/self/exe"), scene, args, dir,
                                              points_dir / (p.name + ".log"));
  const bake::BakeReport& r = baked.report;
  MeasuredPoint m{row_of(p), std::move(baked.field), dir, r, std::nullopt};
  m.row.patches = static_cast<int>(r.scene.patches);
  m.row.seconds = stage_seconds(r.stages);
  m.row.shots = r.solve.shots;
  m.row.stop = r.solve.stop;
  m.row.link_bytes = r.link.bytes_sent;
  m.row.link_seconds = r.link.seconds;
  m.row.projected = r.link.projected;
  m.row.peak_rss_kib = baked.peak_rss_kib;
  m.row.rss_scope = "point";
  m.row.instructions = r.solve.instructions;
  return m;
}

// The errors against the reference: fields, and the view (a bake's view.exr, or the double solve's
// rendered here with the display stage's code from the camera a bake takes by default).
BenchRow compared(MeasuredPoint& m, const bench::PatchField& reference, bench::ViewComparison& views) {
  m.row.error = bench::field_error(m.field, reference);
  if (m.report) {
    m.row.view = views.compare_baked(m.dir, m.report->display);
  } else {
    const render::ViewCamera camera = views.default_camera();
    const bake::DisplayOptions display;
    const bench::DoubleSolve& d = *m.in_process;
    m.row.view = views.compare(
        bench::render_field_view(d.scene, d.mesh, d.radiosity, camera, display.view_width, display.view_height).image, camera,
        m.dir);
  }
  return m.row;
}

// Why a point on a QEMU board cannot run here (its image is not built), or empty.
std::string qemu_point_unavailable(const bench::SweepPoint& p) {
  if (p.qemu_board.empty()) return {};
  const QemuBoard* board = find_qemu_board(p.qemu_board);
  if (!board) return "no QEMU board '" + p.qemu_board + "'";
  const std::string image = qemu_image_path(*board);
  if (!fs::exists(image)) return "its image " + image + " is not built (scripts/build qemu-" + p.qemu_board + ")";
  return {};
}

// The point measured `repeat` times, keeping the fastest run: on a shared machine the other load
// only ever adds time, so the least is the nearest to the point's own cost (every other figure is
// the same run to run: the bake is deterministic).
std::optional<MeasuredPoint> measured_point(const bench::SweepPoint& p, const fs::path& scene, double scale,
                                            const fs::path& points_dir, int repeat, const std::string& label) {
  if (const std::string why = qemu_point_unavailable(p); !why.empty()) {
    std::fprintf(stderr, "%s %-24s skipped: %s\n", label.c_str(), p.name.c_str(), why.c_str());
    return std::nullopt;
  }
  std::optional<MeasuredPoint> best;
  for (int run = 0; run < repeat; ++run) {
    try {
      MeasuredPoint m = p.double_solver ? double_point(p, scene, scale, points_dir) : baked_point(p, scene, scale, points_dir);
      if (!best || m.row.seconds.solution() < best->row.seconds.solution()) best = std::move(m);
    } catch (const std::runtime_error& e) {
      if (p.qemu_board.empty() && !p.may_not_fit) throw;  // the sweep's own points must run
      std::fprintf(stderr, "%s %-24s skipped: %s\n", label.c_str(), p.name.c_str(), e.what());
      return std::nullopt;
    }
  }
  // A repeated bake leaves the last run's folder; its figures are the same but for time.
  std::fprintf(stderr, "%s %-24s %5d patches %8.3f s\n", label.c_str(), p.name.c_str(), best->row.patches,
               best->row.seconds.solution());
  return best;
}

int run_bench(const BenchCommandOptions& o) {
  const bench::Sweep sweep = o.sweep == "elements" ? bench::make_element_sweep() : bench::make_sweep(o.quick);
  fs::create_directories(o.out / "points");
  const double scale = bench::scene_mesh_scale(o.scene);

  // The bakes first, then the solves in this process (which raise its peak, and so every later
  // child's, as the reference would), then the reference; the table keeps the sweep's order.
  std::vector<std::pair<std::size_t, MeasuredPoint>> measured;
  for (const bool in_process : {false, true})
    for (std::size_t k = 0; k < sweep.points.size(); ++k) {
      if (sweep.points[k].double_solver != in_process) continue;
      const std::string label = "[" + std::to_string(k + 1) + "/" + std::to_string(sweep.points.size()) + "]";
      if (auto m = measured_point(sweep.points[k], o.scene, scale, o.out / "points", o.repeat, label))
        measured.emplace_back(k, std::move(*m));
    }
  std::sort(measured.begin(), measured.end(), [](const auto& a, const auto& b) { return a.first < b.first; });

  const bench::ReferenceSpec& ref = sweep.reference;
  std::fprintf(stderr, "reference: %s, %d samples, patch size %.4g (scale/%g), gauss-seidel to %g ...\n",
               ref.form_factors.name.c_str(), ref.form_factors.samples, scale / ref.patches_per_scale, ref.patches_per_scale,
               ref.tolerance);
  const bench::DoubleSolve reference = bench::solve_in_double(
      o.scene, {scale / ref.patches_per_scale, ref.form_factors, "gauss-seidel", ref.tolerance});
  std::fprintf(stderr, "reference: %zu patches, form factors %.2f s, solve %.2f s\n", reference.field.size(),
               reference.seconds.form_factors, reference.seconds.solve);

  bench::ViewComparison views(reference);
  std::vector<BenchRow> rows;
  for (auto& [index, m] : measured) {
    rows.push_back(compared(m, reference.field, views));
    const BenchRow& r = rows.back();
    std::fprintf(stderr, "%-24s patch RMS %.3g  surface RMS %.3g  view RMS %.3g  view p99 %.3g\n", r.name.c_str(),
                 r.error.patch_rms, r.error.surface_rms, r.view->rms, r.view->p99);
  }

  // A furnished room (scenes/make_rooms.py) has a reference on a contact-aligned mesh beside it
  // (<scene>.reference.json): each point's surfaces against it too, since the uniform reference
  // above straddles the room's contacts as the bakes do.
  fs::path room_reference = o.scene;
  room_reference.replace_extension(".reference.json");
  if (fs::exists(room_reference)) {
    const bench::RoomReference room = bench::read_room_reference(room_reference);
    const std::vector<std::string> names = bench::surface_names(scene::load_scene(o.scene).scene);
    write_file_atomically(o.out / "reference-surfaces.csv", [&](std::ostream& s) {
      for (std::size_t k = 0; k < measured.size(); ++k) {
        const bench::SurfaceMeans means = bench::surface_means(measured[k].second.field, names);
        bench::write_reference_surfaces_csv(s, rows[k].name, means, room, k == 0);
        const auto [surface, error] = bench::worst_surface(means, room);
        std::fprintf(stderr, "%-24s against %s: worst surface %s %.3g\n", rows[k].name.c_str(),
                     room_reference.filename().string().c_str(), surface.c_str(), error);
      }
    });
    std::printf("wrote %s/reference-surfaces.csv (against %s)\n", o.out.string().c_str(), room_reference.string().c_str());
  }

  std::vector<bench::TradePoint> trade;
  for (const BenchRow& r : rows) trade.push_back({r.seconds.solution(), r.trade_error()});
  const std::vector<bool> front = bench::pareto_front(trade);
  for (std::size_t k = 0; k < rows.size(); ++k) rows[k].on_front = front[k];

  write_file_atomically(o.out / "bench.csv", [&](std::ostream& s) { bench::write_bench_csv(s, rows); });
  write_file_atomically(o.out / "bench.md", [&](std::ostream& s) {
    s << "Sweep of " << o.scene.filename().string() << (o.quick ? " (quick)" : "")
      << (o.sweep == "elements" ? " (elements: shooter size x elements per side)" : "")
      << (o.repeat > 1 ? ", each point's time the fastest of " + std::to_string(o.repeat) + " bakes" : std::string())
      << "; reference: " << ref.form_factors.name << ", " << ref.form_factors.samples << " samples, " << reference.field.size()
      << " patches, Gauss–Seidel to " << ref.tolerance
      << ". Errors are relative to the reference: patch and surface as in bench/field_error.h, view as in "
         "bench/view_difference.h (linear luminance of view.exr against the reference's view from the same camera). "
         "Solution s: scene to radiosity, without the display stage. The front (●): no other point is both faster and "
         "lower in view RMS.\n\n";
    bench::write_bench_markdown(s, rows);
  });
  std::printf("wrote %s/bench.csv and bench.md (%zu points)\n", o.out.string().c_str(), rows.size());
  if (const auto gnuplot = bench::find_gnuplot()) {
    bench::write_pareto_plot(o.out, rows, *gnuplot,
                             "radbake bench: " + o.scene.filename().string() + (o.quick ? " (quick)" : ""));
    std::printf("wrote %s/bench.png\n", o.out.string().c_str());
  } else {
    std::printf("gnuplot is not installed (Debian: gnuplot-nox): bench.png not drawn\n");
  }
  return 0;
}

}  // namespace

void add_bench_command(CLI::App& app) {
  auto o = std::make_shared<BenchCommandOptions>();
  CLI::App* cmd = app.add_subcommand("bench",
                                     "Measure error against time of the bake's knobs and presets, against a reference solve");
  cmd->add_option("SCENE", o->scene, "Scene file (OBJ+MTL, glTF, glb)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--out", o->out,
                  "Output folder: bench.csv, bench.md, bench.png, and each point's bake under points/ (default: bench)");
  cmd->add_flag("--quick", o->quick, "A tiny sweep on coarse patches (seconds; for CI)");
  cmd->add_option("--sweep", o->sweep,
                  "Which sweep: knobs (one knob at a time around the presets; default) or elements (the two-level "
                  "solve: shooter size x elements per side, beside normal)")
      ->check(CLI::IsMember({"knobs", "elements"}));
  cmd->add_option("--repeat", o->repeat, "Bake each point this many times and keep the fastest (default 1; on a loaded machine)")
      ->check(CLI::Range(1, 20));
  cmd->callback([o] { run_bench(*o); });
}

}  // namespace radbake::cli
