#include "bake/bake_report.h"

namespace radbake::bake {

void BakeReport::reuse_solve_of(const nlohmann::json& previous) {
  for (const char* section : {"form_factors", "target", "solve", "link"})
    if (previous.contains(section)) reused_solve_sections[section] = previous[section];
  scene.patches_solved = previous.value("scene", nlohmann::json::object()).value("patches_solved", scene.patches);
  stages.add("form_factors", false, 0, "reused: same geometry and method as the last bake in this folder");
  stages.add("quantise", false, 0, "reused with the solve");
  stages.add("solve", false, 0, "reused: same materials, bits, tolerance and target as the last bake");
}

nlohmann::json BakeReport::to_json() const {
  nlohmann::json j = reused_solve_sections;
  j["scene"] = scene.to_json();
  j["quality"] = quality;
  if (form_factors) j["form_factors"] = form_factors->to_json();
  if (quantisation) j["form_factors"]["quantisation"] = quantisation->to_json();
  if (target) j["target"] = target->to_json();
  if (solve) j["solve"] = solve->to_json();
  if (link) j["link"] = link->to_json();
  if (display) j["display"] = display->to_json();
  j.update(stages.to_json());
  return j;
}

}  // namespace radbake::bake
