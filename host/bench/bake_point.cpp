#include "bench/bake_point.h"

#include <fstream>
#include <stdexcept>
#include <string>

#include "bench/run_program.h"

namespace radbake::bench {
namespace {

// The last non-empty line of `file` (a refused bake's reason), or "" when there is none.
std::string last_line_of(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  return last;
}

}  // namespace

BakedPoint bake_point(const std::filesystem::path& radbake_exe, const std::filesystem::path& scene,
                      const std::vector<std::string>& args, const std::filesystem::path& out_dir,
                      const std::filesystem::path& log) {
  std::vector<std::string> command{radbake_exe.string(), "bake", scene.string()};
  command.insert(command.end(), args.begin(), args.end());
  for (const char* a : {"--out", out_dir.c_str(), "--quiet"}) command.emplace_back(a);
  const ProgramRun run = run_program(command, log);
  if (!run.ok())
    throw std::runtime_error("the bake into " + out_dir.string() + " failed (" + run.describe() + "): " + last_line_of(log) +
                             " (its output is in " + log.string() + ")");

  BakedPoint point;
  const std::filesystem::path report_path = out_dir / "report.json";
  std::ifstream report(report_path);
  if (!report) throw std::runtime_error(report_path.string() + ": missing after a successful bake");
  try {
    point.report = bake::BakeReport::from_json(nlohmann::json::parse(report));
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(report_path.string() + ": not a report this radbake reads: " + e.what());
  }
  point.field = read_patch_field(out_dir / "patches.csv");
  point.peak_rss_kib = run.peak_rss_kib;
  return point;
}

}  // namespace radbake::bench
