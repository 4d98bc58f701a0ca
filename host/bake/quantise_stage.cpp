#include "bake/quantise_stage.h"

#include <cstdio>
#include <stdexcept>

#include "bake/solve_problem.h"

namespace radbake::bake {
namespace {

// The quantised scene, or the quantiser's refusal with what the user can change: row sums above 1
// come from form factors that overestimate (ray casting with few samples between patches that
// share an edge), not from the scene.
QuantisedScene quantise_for_target(const RadiosityProblem& problem, const QuantiseStageInput& in) {
  try {
    return quantise(problem, {in.form_factor_bits, kRadiosityBoundBitsMax});
  } catch (const std::domain_error& e) {
    std::string hint;
    if (in.stats.max_row_sum > 1.0)
      hint = "; the form factors' row sums reach " + std::to_string(in.stats.max_row_sum) + " with " + in.method_key +
             ": try a more accurate method (--quality high, --ff-method high, or more --ff-samples)";
    throw std::domain_error(e.what() + hint);
  }
}

std::string normalisation_warning(const RowNormalisation& n) {
  if (n.rows == 0) return "";
  char text[320];
  std::snprintf(text, sizeof text,
                "form factors: %u row%s summed above 1 (at most %.6g), an estimation error no scene can have: scaled to 1, "
                "removing %.3g %% of the energy the rows carry; reciprocity moved by at most %.3g %%",
                n.rows, n.rows == 1 ? "" : "s", n.max_row_sum_before, 100.0 * n.removed_energy_fraction,
                100.0 * n.max_reciprocity_change);
  return text;
}

}  // namespace

void to_json(nlohmann::json& j, const NormalisationReport& r) {
  j = r.rows;
  j["warning"] = r.warning;
}

void from_json(const nlohmann::json& j, NormalisationReport& r) {
  r.rows = j.get<RowNormalisation>();
  r.warning = j.at("warning").get<std::string>();
}

QuantiseStageResult run_quantise_stage(const QuantiseStageInput& in) {
  RadiosityProblem problem = solve_problem(in.scene, in.mesh, in.form_factors, in.solved);
  const RowNormalisation normalised = normalise_rows(problem);
  QuantiseStageResult r{
      quantise_for_target(problem, in), problem.channel_count, {}, {normalised, normalisation_warning(normalised)}};
  const QuantisedScene& q = r.quantised;
  r.report = {.bits = in.form_factor_bits,
              .max_column_energy_error = q.max_column_energy_error,
              .zeroed_form_factors = q.zeroed_form_factors,
              .zero_fraction = q.zero_fraction,
              .energy_error_fraction = q.energy_error_fraction,
              .energy_error_abs_fraction = q.energy_error_abs_fraction,
              .zeroed_energy_fraction = q.zeroed_energy_fraction,
              .zeroed_emitters = q.zeroed_emitters,
              .zeroed_emission_fraction = q.zeroed_emission_fraction,
              .max_row_sum = q.max_row_sum,
              .max_reflectance_error = q.max_reflectance_error};
  return r;
}

}  // namespace radbake::bake
