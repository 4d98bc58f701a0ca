// report.json, assembled from the stages' report parts (README "Baking" lists what it holds). The
// built-in stages' parts are fields; a stage added later writes its part under its own key through
// `sections`, in its own file, without a field here.
#pragma once

#include <functional>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bake/display_stage.h"
#include "bake/form_factor_stage.h"
#include "bake/link_report.h"
#include "bake/quantise_stage.h"
#include "bake/scene_stage.h"
#include "bake/solve_stage.h"
#include "bake/stage_log.h"

namespace radbake::bake {

// Report parts by report.json key, each written and read as its own type (to_json/from_json beside
// the type, in its stage's file): report.sections.set("links", LinkStats{...}).
struct ReportSections {
  std::map<std::string, nlohmann::json, std::less<>> by_key;
  template <class Part>
  void set(const std::string& key, const Part& part) {
    by_key[key] = part;
  }
  // Throws std::out_of_range naming the key when no stage wrote it, nlohmann::json::exception when
  // it does not read as a Part.
  template <class Part>
  Part get(const std::string& key) const {
    const auto it = by_key.find(key);
    if (it == by_key.end()) throw std::out_of_range("report.json has no section \"" + key + "\"");
    return it->second.get<Part>();
  }
};

struct BakeReport {
  SceneReport scene;
  std::vector<SurfaceReport> surfaces;  // culled: this bake's cull, or the last bake's with its solve
  std::string quality;                  // the preset's name
  // The solve's sections: this bake's, or those of the folder's last bake when its solve is reused.
  FormFactorReport form_factors;
  QuantisationReport quantisation;    // written inside "form_factors"
  NormalisationReport normalisation;  // written inside "form_factors"
  TargetReport target;
  SolveReport solve;
  LinkReport link;
  DisplayReport display;
  StageLog stages;
  ReportSections sections;  // the parts of stages that have no field above (Stage::section)

  nlohmann::json to_json() const;
  // report.json read back, every section by the keys to_json writes (each section's to_json and
  // from_json stand side by side in its stage's file): how the bench reads its points' bakes.
  // Throws nlohmann::json::exception naming a key that is missing or of the wrong type; a registered
  // stage's section is read when the report has it (a report of an older radbake may not).
  static BakeReport from_json(const nlohmann::json& report);
};

}  // namespace radbake::bake
