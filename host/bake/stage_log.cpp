#include "bake/stage_log.h"

#include <utility>

namespace radbake::bake {

void StageLog::add(std::string stage, bool ran, double seconds, std::string note) {
  entries.push_back({std::move(stage), ran, seconds, std::move(note)});
}

std::vector<std::string> StageLog::ran() const {
  std::vector<std::string> names;
  for (const StageEntry& e : entries)
    if (e.ran) names.push_back(e.stage);
  return names;
}

std::vector<std::string> StageLog::reused() const {
  std::vector<std::string> names;
  for (const StageEntry& e : entries)
    if (!e.ran && e.note.rfind(kStageOffNote, 0) != 0) names.push_back(e.stage);
  return names;
}

nlohmann::json StageLog::to_json() const {
  nlohmann::json stages = nlohmann::json::array();
  for (const StageEntry& e : entries) {
    nlohmann::json j{{"stage", e.stage}, {"ran", e.ran}, {"seconds", e.seconds}};
    if (!e.note.empty()) j["note"] = e.note;
    stages.push_back(std::move(j));
  }
  return {{"stages", stages}, {"stages_ran", ran()}, {"stages_reused", reused()}};
}

StageLog StageLog::from_json(const nlohmann::json& report) {
  StageLog log;
  for (const nlohmann::json& e : report.at("stages"))
    log.add(e.at("stage").get<std::string>(), e.at("ran").get<bool>(), e.at("seconds").get<double>(), e.value("note", ""));
  return log;
}

}  // namespace radbake::bake
