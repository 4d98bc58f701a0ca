#include "bench/pareto_plot.h"

#include <algorithm>
#include <stdexcept>
#include <vector>

#include "bench/run_program.h"
#include "io/atomic_file.h"

namespace radbake::bench {

namespace {

// A log axis needs positive values: an exact zero error (a point identical to the reference) is
// drawn at this floor.
constexpr double kPlotFloor = 1e-9;

std::string quoted(const std::string& text) {
  std::string q = "\"";
  for (char c : text) q += (c == '"' || c == '\\') ? std::string("\\") + c : std::string(1, c);
  return q + '"';
}

}  // namespace

std::optional<std::filesystem::path> find_gnuplot() {
  const char* path = std::getenv("PATH");
  if (!path) return std::nullopt;
  std::string dirs = path;
  for (std::size_t start = 0; start <= dirs.size();) {
    const std::size_t end = std::min(dirs.find(':', start), dirs.size());
    const std::filesystem::path candidate = std::filesystem::path(dirs.substr(start, end - start)) / "gnuplot";
    std::error_code ec;
    if (end > start && std::filesystem::is_regular_file(candidate, ec)) return candidate;
    start = end + 1;
  }
  return std::nullopt;
}

void write_pareto_plot(const std::filesystem::path& dir, std::span<const BenchRow> rows, const std::filesystem::path& gnuplot,
                       const std::string& title) {
  // Data blocks, in gnuplot's index order: 0 every point, 1 the front sorted by time, 2 the presets.
  std::vector<const BenchRow*> front;
  for (const BenchRow& r : rows)
    if (r.on_front) front.push_back(&r);
  std::sort(front.begin(), front.end(),
            [](const BenchRow* a, const BenchRow* b) { return a->seconds.solution() < b->seconds.solution(); });
  const auto line = [](std::ostream& s, const BenchRow& r) {
    s << r.seconds.solution() << ' ' << std::max(r.trade_error(), kPlotFloor) << ' ' << quoted(r.name) << '\n';
  };
  write_file_atomically(dir / "bench-plot.dat", [&](std::ostream& s) {
    s << "# solution_seconds view_rms name\n";
    for (const BenchRow& r : rows) line(s, r);
    s << "\n\n";
    for (const BenchRow* r : front) line(s, *r);
    s << "\n\n";
    for (const BenchRow& r : rows)
      if (!r.preset.empty()) line(s, r);
  });
  const std::filesystem::path png_temp = dir / "bench.png.tmp";
  write_file_atomically(dir / "bench.gp", [&](std::ostream& s) {
    s << "# Written by radbake bench: error against time of each sweep point (gnuplot bench.gp).\n"
         "set terminal pngcairo size 1000,700 noenhanced font ',10'\n"
      << "set output " << quoted(png_temp.string()) << "\n"
      << "set title " << quoted(title) << "\n"
      << "set xlabel 'time from scene to radiosity (no display stage), s (log)'\n"
         "set ylabel 'view RMS error vs reference (linear luminance, relative to its mean; log)'\n"
         "set logscale xy\n"
         "set grid\n"
         "set key top right\n"
      << "data = " << quoted((dir / "bench-plot.dat").string()) << "\n"
      << "plot data index 0 using 1:2 with points pt 7 ps 1.2 lc rgb '#7f7f7f' title 'sweep point', \\\n"
         "     data index 0 using 1:2:3 with labels offset char 0.8,0.5 left font ',8' tc rgb '#555555' notitle, \\\n"
         "     data index 1 using 1:2 with linespoints lw 2 pt 6 ps 2 lc rgb '#d62728' title 'Pareto front', \\\n"
         "     data index 2 using 1:2 with points pt 5 ps 2 lc rgb '#1f77b4' title 'preset', \\\n"
         "     data index 2 using 1:2:3 with labels offset char 0,-1.3 font ',11' tc rgb '#1f77b4' notitle\n";
  });
  const ProgramRun run = run_program({gnuplot.string(), (dir / "bench.gp").string()}, dir / "gnuplot.log");
  if (!run.ok() || !std::filesystem::exists(png_temp))
    throw std::runtime_error("gnuplot failed on " + (dir / "bench.gp").string() + " (" + run.describe() + "), see " +
                             (dir / "gnuplot.log").string());
  std::filesystem::rename(png_temp, dir / "bench.png");
}

}  // namespace radbake::bench
