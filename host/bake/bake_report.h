// report.json, assembled from the stages' report parts (README "Baking" lists what it holds). A
// new stage adds its part here as one more field, serialised under its own key.
#pragma once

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

  // Takes the solve's sections from `previous` (the folder's last report.json) with the count of
  // patches it solved, and logs the stages that did not run. False when `previous` lacks a section
  // (a report of an older radbake): the solve then runs again and writes every section afresh.
  bool reuse_solve_of(const nlohmann::json& previous);
  nlohmann::json to_json() const;
  // report.json read back, every section by the keys to_json writes (each section's to_json and
  // from_json stand side by side in its stage's file): how the bench reads its points' bakes.
  // Throws nlohmann::json::exception naming a key that is missing or of the wrong type.
  static BakeReport from_json(const nlohmann::json& report);
};

}  // namespace radbake::bake
