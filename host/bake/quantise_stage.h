// The quantise stage: the radiosity system of the patches that are solved, in the target's fixed
// point (fixed/quantise.h). Its report part is report.json's "form_factors"."quantisation": what
// quantising cost.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "fixed/quantise.h"
#include "formfactor/matrix_stats.h"
#include "formfactor/patch_geometry.h"
#include "scene/mesher.h"
#include "scene/scene.h"

namespace radbake::bake {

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
