// The form-factor stage, the one every command runs (bake, formfactors, the bench's double solve):
// the matrix from the cache or computed (and stored), what it says about its own quality, and the
// patches it shows see nothing, which leave the solve (formfactor/cull.h).
//
// Its report parts: FormFactorReport is report.json's "form_factors" (quantisation aside: the
// quantise stage adds it), CullReport is report.json's "scene"."culled".
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "formfactor/cull.h"
#include "formfactor/matrix_stats.h"
#include "formfactor/method.h"
#include "formfactor/patch_geometry.h"
#include "scene/mesher.h"
#include "scene/scene.h"

namespace radbake::bake {

enum class CacheOutcome { off, hit, miss };
const char* to_string(CacheOutcome outcome);  // "off", "hit", "miss", as the reports spell them

struct FormFactorStageOptions {
  FormFactorMethod method;
  bool use_cache = true;            // false: compute afresh and do not store
  std::filesystem::path cache_dir;  // empty: FormFactorCache::default_directory()
  // The bench's double-precision reference solves every patch (its figures predate culling), and
  // skips the cull's copy of the matrix.
  bool cull = true;
  std::function<void(double fraction)> progress;
};

struct FormFactorStageResult {
  FormFactorMatrix matrix;  // every patch of the mesh
  std::string method_key;   // form_factor_method_key(method): the method and the parameters that change the numbers
  std::uint64_t key = 0;    // the cache key (form_factor_stage_key)
  CacheOutcome cache = CacheOutcome::off;
  FormFactorRunStats run;  // zero on a cache hit: nothing ran
  MatrixStats stats;
  std::optional<CullResult> cull;  // when options.cull
  double seconds = 0;              // cache, computation, store and stats; not the cull
  std::string not_cached;          // why a computed matrix could not be stored; empty when it was (or not asked)
};

// The cache key of the form factors of `scene` by `method`; the bake's geometry key.
std::uint64_t form_factor_stage_key(const FormFactorScene& scene, const FormFactorMethod& method);

// `ff_scene` is form_factor_scene(mesh), which the caller has (its key decides the stage rule).
// Throws what compute_form_factors throws (bad method or parameters).
FormFactorStageResult run_form_factor_stage(const scene::PatchMesh& mesh, const FormFactorScene& ff_scene,
                                            const FormFactorStageOptions& options);

// The same result from a matrix made elsewhere (a two-level solve's area mean of its element rows,
// bake/element_stage.h), which stands in for the computed one: nothing computed, nothing stored
// (`cache` says where its source came from), its stats and cull as run_form_factor_stage's.
FormFactorStageResult given_form_factor_stage(FormFactorMatrix matrix, CacheOutcome source, const scene::PatchMesh& mesh,
                                              const FormFactorScene& ff_scene, const FormFactorStageOptions& options);

// row_sum {min, mean, max}, max_reciprocity_error, zero_fraction: the matrix's quality as both the
// bake's report and `radbake formfactors` state it.
nlohmann::json matrix_stats_json(const MatrixStats& stats);

struct FormFactorReport {
  std::string method;      // the method's name
  std::string parameters;  // its key text
  std::uint64_t key = 0;   // written as 16 hex digits
  CacheOutcome cache = CacheOutcome::off;
  std::uint64_t rays = 0, pairs = 0;
  MatrixStats stats;
};
void to_json(nlohmann::json& j, const FormFactorReport& r);
// From a report.json's "form_factors" (a reused solve's); throws nlohmann::json::exception for a missing key.
void from_json(const nlohmann::json& j, FormFactorReport& r);
FormFactorReport form_factor_report(const FormFactorStageResult& result, const FormFactorMethod& method);

struct CulledSurfaceReport {
  int surface = 0;
  std::string name;
  int patches = 0;
  double area = 0;  // scene units²
};

struct CullReport {
  std::size_t patches = 0;
  double area = 0;  // scene units²
  std::vector<CulledSurfaceReport> by_surface;
  double column_flux = 0;  // CullResult::culled_column_flux
};
// The one cull report, report.json's "scene"."culled" and `radbake formfactors`'s "culled": the
// counts, the reason, and by_surface, each surface by name ("surface") and by its index in the
// scene ("index", as patches.csv's surface column names it).
void to_json(nlohmann::json& j, const CullReport& r);
void from_json(const nlohmann::json& j, CullReport& r);  // throws nlohmann::json::exception
CullReport cull_report(const CullResult& cull, const scene::Scene& scene);

}  // namespace radbake::bake
