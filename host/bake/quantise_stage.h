// The quantise stage: the radiosity system of the patches that are solved, in the target's fixed
// point (fixed/quantise.h). Its report parts are report.json's "form_factors"."quantisation": what
// quantising cost, and "form_factors"."normalisation": the rows above 1 it brought down first
// (problem/row_normalise.h). It normalises here, not in the form-factor stage, so the cache keeps
// the method's own estimate and a material change re-solves without recomputing the geometry.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "fixed/quantise.h"
#include "formfactor/matrix_stats.h"
#include "formfactor/patch_geometry.h"
#include "problem/row_normalise.h"
#include "scene/mesher.h"
#include "scene/scene.h"

namespace radbake {
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(RowNormalisation, rows, max_row_sum_before, max_row_sum_after, max_excess,
                                   removed_energy_fraction, max_reciprocity_change)
}  // namespace radbake

namespace radbake::bake {

// The rows brought down, and the warning a bake gives when there were any (empty when none).
struct NormalisationReport {
  RowNormalisation rows;
  std::string warning;
};
void to_json(nlohmann::json& j, const NormalisationReport& r);
void from_json(const nlohmann::json& j, NormalisationReport& r);  // throws nlohmann::json::exception

struct QuantisationReport {
  int bits = 0;
  double max_column_energy_error = 0;
  std::uint64_t zeroed_form_factors = 0;
  double zero_fraction = 0;
  double energy_error_fraction = 0, energy_error_abs_fraction = 0, zeroed_energy_fraction = 0;
  std::uint32_t zeroed_emitters = 0;
  double zeroed_emission_fraction = 0;
  double max_row_sum = 0, max_reflectance_error = 0;
};
// Its fields are report.json's keys: one list for writing and reading back.
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(QuantisationReport, bits, max_column_energy_error, zeroed_form_factors, zero_fraction,
                                   energy_error_fraction, energy_error_abs_fraction, zeroed_energy_fraction, zeroed_emitters,
                                   zeroed_emission_fraction, max_row_sum, max_reflectance_error)

struct QuantiseStageResult {
  QuantisedScene quantised;
  int channel_count = 0;  // of the system: 1 for a grey mesh, else 3
  QuantisationReport report;
  NormalisationReport normalisation;
};

struct QuantiseStageInput {
  const scene::Scene& scene;
  const scene::PatchMesh& mesh;
  const FormFactorMatrix& form_factors;  // every mesh patch
  const std::vector<int>& solved;        // mesh patch indices, ascending
  int form_factor_bits = 16;
  // For the refusal's hint: which method made the form factors, and their row sums.
  const std::string& method_key;
  const MatrixStats& stats;
};

// Throws std::domain_error when the scene cannot be quantised (ρ·r ≥ 1), with what the user can
// change when the form factors' row sums are to blame.
QuantiseStageResult run_quantise_stage(const QuantiseStageInput& input);

}  // namespace radbake::bake
