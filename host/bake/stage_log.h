// report.json's "stages", "stages_ran" and "stages_reused": the stages of a bake in the order they
// ran (or would have), each with whether it ran, its time and, when it says something, why.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

namespace radbake::bake {

// A stage that is off in this bake (the two-level stages without --elements) runs nothing and
// reuses nothing: it is logged, not run, with a note beginning with this, and is in neither list.
inline constexpr std::string_view kStageOffNote = "off: ";

struct StageEntry {
  std::string stage;
  bool ran = false;
  double seconds = 0;
  std::string note;  // empty: none in the report
};

struct StageLog {
  std::vector<StageEntry> entries;
  void add(std::string stage, bool ran, double seconds, std::string note = {});
  std::vector<std::string> ran() const;     // names, in order: "stages_ran"
  std::vector<std::string> reused() const;  // "stages_reused": not run, and not off (kStageOffNote)
  // {"stages": [...], "stages_ran": [names], "stages_reused": [names]}, merged into the report.
  nlohmann::json to_json() const;
  // From a report's "stages" (the names' lists follow from it); throws nlohmann::json::exception.
  static StageLog from_json(const nlohmann::json& report);
};

}  // namespace radbake::bake
