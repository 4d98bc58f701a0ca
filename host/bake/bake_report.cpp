#include "bake/bake_report.h"

#include "bake/stage.h"

namespace radbake::bake {

nlohmann::json BakeReport::to_json() const {
  nlohmann::json j{{"scene", scene},   {"surfaces", surfaces}, {"quality", quality}, {"form_factors", form_factors},
                   {"target", target}, {"solve", solve},       {"link", link},       {"display", display}};
  j["form_factors"]["quantisation"] = quantisation;
  j["form_factors"]["normalisation"] = normalisation;
  for (const auto& [key, part] : sections.by_key) j[key] = part;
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
  for (const Stage& stage : registered_stages()) {
    const std::string key(stage.section);
    if (!key.empty() && report.contains(key)) r.sections.by_key[key] = report.at(key);
  }
  return r;
}

}  // namespace radbake::bake
