// One sweep point baked by `radbake bake` in a child process of its own, so that its peak memory
// (wait4's ru_maxrss) is the point's alone and a crash or a refused solve is the point's failure,
// not the bench's.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "bake/bake_report.h"
#include "bench/patch_field.h"

namespace radbake::bench {

struct BakedPoint {
  bake::BakeReport report;  // the bake's report.json, read back (BakeReport::from_json)
  PatchField field;         // its patches.csv
  long peak_rss_kib = 0;
};

// Runs `radbake_exe bake scene args... --out out_dir`, its stdout and stderr into `log`. Throws
// std::runtime_error naming the point and the log when the bake cannot start or exits non-zero, and
// naming the report when it is missing or lacks a key.
BakedPoint bake_point(const std::filesystem::path& radbake_exe, const std::filesystem::path& scene,
                      const std::vector<std::string>& args, const std::filesystem::path& out_dir,
                      const std::filesystem::path& log);

}  // namespace radbake::bench
