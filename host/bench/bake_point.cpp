#include "bench/bake_point.h"

#include <fstream>
#include <stdexcept>

#include "bench/run_program.h"

namespace radbake::bench {

BakedPoint bake_point(const std::filesystem::path& radbake_exe, const std::filesystem::path& scene,
                      const std::vector<std::string>& args, const std::filesystem::path& out_dir,
                      const std::filesystem::path& log) {
  std::vector<std::string> command{radbake_exe.string(), "bake", scene.string()};
  command.insert(command.end(), args.begin(), args.end());
  for (const char* a : {"--out", out_dir.c_str(), "--quiet"}) command.emplace_back(a);
  const ProgramRun run = run_program(command, log);
  if (!run.ok())
    throw std::runtime_error("the bake into " + out_dir.string() + " failed (" + run.describe() + "); its output is in " +
                             log.string());

  BakedPoint point;
  std::ifstream report(out_dir / "report.json");
  if (!report) throw std::runtime_error((out_dir / "report.json").string() + ": missing after a successful bake");
  point.report = nlohmann::json::parse(report);
  point.field = read_patch_field(out_dir / "patches.csv");
  point.peak_rss_kib = run.peak_rss_kib;
  return point;
}

}  // namespace radbake::bench
