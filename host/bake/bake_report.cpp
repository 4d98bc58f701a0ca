#include "bake/bake_report.h"

namespace radbake::bake {

bool BakeReport::reuse_solve_of(const nlohmann::json& previous) {
  try {
    const nlohmann::json& ff = previous.at("form_factors");
    ff.get_to(form_factors);
    ff.at("quantisation").get_to(quantisation);
    ff.at("normalisation").get_to(normalisation);
    previous.at("target").get_to(target);
    previous.at("solve").get_to(solve);
    previous.at("link").get_to(link);
    scene.patches_solved = previous.at("scene").value("patches_solved", scene.patches);
    // The same geometry, so the same surfaces: their culled counts are the reused cull's.
    const auto last = previous.at("surfaces").get<std::vector<SurfaceReport>>();
    if (last.size() != surfaces.size()) return false;
    for (std::size_t i = 0; i < last.size(); ++i) surfaces[i].culled = last[i].culled;
  } catch (const nlohmann::json::exception&) {
    return false;
  }
  stages.add("form_factors", false, 0, "reused: same geometry and method as the last bake in this folder");
  stages.add("quantise", false, 0, "reused with the solve");
  stages.add("solve", false, 0, "reused: same materials, bits, tolerance and target as the last bake");
  return true;
}

nlohmann::json BakeReport::to_json() const {
  nlohmann::json j{{"scene", scene},   {"surfaces", surfaces}, {"quality", quality}, {"form_factors", form_factors},
                   {"target", target}, {"solve", solve},       {"link", link},       {"display", display}};
  j["form_factors"]["quantisation"] = quantisation;
  j["form_factors"]["normalisation"] = normalisation;
  j.update(stages.to_json());
  return j;
}

BakeReport BakeReport::from_json(const nlohmann::json& report) {
  BakeReport r;
  report.at("scene").get_to(r.scene);
  report.at("surfaces").get_to(r.surfaces);
  report.at("quality").get_to(r.quality);
  const nlohmann::json& ff = report.at("form_factors");
  ff.get_to(r.form_factors);
  ff.at("quantisation").get_to(r.quantisation);
  ff.at("normalisation").get_to(r.normalisation);
  report.at("target").get_to(r.target);
  report.at("solve").get_to(r.solve);
  report.at("link").get_to(r.link);
  report.at("display").get_to(r.display);
  r.stages = StageLog::from_json(report);
  return r;
}

}  // namespace radbake::bake
