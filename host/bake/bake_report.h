// report.json, assembled from the stages' report parts (README "Baking" lists what it holds). A
// new stage adds its part here as one more field, serialised under its own key.
#pragma once

#include <optional>
#include <string>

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
  std::string quality;  // the preset's name
  // The solve's sections, when this bake solved.
  std::optional<FormFactorReport> form_factors;
  std::optional<QuantisationReport> quantisation;  // written inside "form_factors"
  std::optional<TargetReport> target;
  std::optional<SolveReport> solve;
  std::optional<LinkReport> link;
  // When it reused the solve of the folder's last bake: that bake's "form_factors", "target",
  // "solve" and "link", as it wrote them (those it had).
  nlohmann::json reused_solve_sections = nlohmann::json::object();
  std::optional<DisplayReport> display;
  StageLog stages;

  // Reuse the solve `previous` (the folder's last report.json) made: its sections and the count
  // of patches it solved, and the stage log's entries for the stages that did not run.
  void reuse_solve_of(const nlohmann::json& previous);
  nlohmann::json to_json() const;
};

}  // namespace radbake::bake
