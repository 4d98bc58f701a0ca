#include "bake/form_factor_stage.h"

#include <chrono>
#include <utility>

#include "bake/json_keys.h"
#include "bake/hex_text.h"
#include "formfactor/cache.h"

namespace radbake::bake {

const char* to_string(CacheOutcome outcome) {
  switch (outcome) {
    case CacheOutcome::off: return "off";
    case CacheOutcome::hit: return "hit";
    case CacheOutcome::miss: return "miss";
  }
  return "?";
}

std::uint64_t form_factor_stage_key(const FormFactorScene& scene, const FormFactorMethod& method) {
  // The key names the method and every parameter that changes the numbers (not threads).
  return form_factor_key(scene, form_factor_method_key(method));
}

namespace {

FormFactorStageResult keyed(const FormFactorScene& ff_scene, const FormFactorStageOptions& o) {
  FormFactorStageResult r;
  r.method_key = form_factor_method_key(o.method);
  r.key = form_factor_key(ff_scene, r.method_key);
  return r;
}

// What every matrix gets, however it was made: its stats, the stage's seconds, the cull.
void finish(FormFactorStageResult& r, const scene::PatchMesh& mesh, const FormFactorScene& ff_scene,
            const FormFactorStageOptions& o, std::chrono::steady_clock::time_point start) {
  r.stats = matrix_stats(ff_scene, r.matrix);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (o.cull) {
    std::vector<int> patch_surface;
    for (const scene::Patch& p : mesh.patches) patch_surface.push_back(p.surface);
    r.cull = cull_unseen_patches(ff_scene, r.matrix, patch_surface);
  }
}

}  // namespace

FormFactorStageResult given_form_factor_stage(FormFactorMatrix matrix, CacheOutcome source, const scene::PatchMesh& mesh,
                                              const FormFactorScene& ff_scene, const FormFactorStageOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  FormFactorStageResult r = keyed(ff_scene, o);
  r.cache = source;
  r.matrix = std::move(matrix);
  finish(r, mesh, ff_scene, o, start);
  return r;
}

FormFactorStageResult run_form_factor_stage(const scene::PatchMesh& mesh, const FormFactorScene& ff_scene,
                                            const FormFactorStageOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  FormFactorStageResult r = keyed(ff_scene, o);
  const FormFactorCache cache(o.cache_dir.empty() ? FormFactorCache::default_directory() : o.cache_dir);
  std::optional<FormFactorMatrix> cached = o.use_cache ? cache.load(r.key) : std::nullopt;
  r.cache = !o.use_cache ? CacheOutcome::off : cached ? CacheOutcome::hit : CacheOutcome::miss;
  if (cached) {
    r.matrix = std::move(*cached);
  } else {
    r.matrix = compute_form_factors(ff_scene, o.method, o.progress, &r.run);
    // A cache that cannot be written costs the next bake time, not this one its result.
    if (o.use_cache) {
      try {
        cache.store(r.key, r.matrix);
      } catch (const std::exception& e) {
        r.not_cached = e.what();
      }
    }
  }
  finish(r, mesh, ff_scene, o, start);
  return r;
}

nlohmann::json matrix_stats_json(const MatrixStats& st) {
  return {{"row_sum", {{"min", st.min_row_sum}, {"mean", st.mean_row_sum}, {"max", st.max_row_sum}}},
          {"max_reciprocity_error", st.max_reciprocity_error},
          {"zero_fraction", st.zero_fraction}};
}

FormFactorReport form_factor_report(const FormFactorStageResult& r, const FormFactorMethod& method) {
  return {method.name, r.method_key, r.key, r.cache, r.run.rays, r.run.pairs, r.stats};
}

void to_json(nlohmann::json& j, const FormFactorReport& r) {
  j = {{"method", r.method}, {"parameters", r.parameters}, {"key", hex16(r.key)}, {"cache", to_string(r.cache)}, {"rays", r.rays},
       {"pairs", r.pairs}};
  j.update(matrix_stats_json(r.stats));
}

void from_json(const nlohmann::json& j, FormFactorReport& r) {
  read_keys(j, "method", r.method, "parameters", r.parameters, "rays", r.rays, "pairs", r.pairs, "max_reciprocity_error",
            r.stats.max_reciprocity_error, "zero_fraction", r.stats.zero_fraction);
  r.key = std::stoull(j.at("key").get<std::string>(), nullptr, 16);
  const std::string cache = j.at("cache").get<std::string>();
  r.cache = cache == "hit" ? CacheOutcome::hit : cache == "miss" ? CacheOutcome::miss : CacheOutcome::off;
  read_keys(j.at("row_sum"), "min", r.stats.min_row_sum, "mean", r.stats.mean_row_sum, "max", r.stats.max_row_sum);
}

CullReport cull_report(const CullResult& cull, const scene::Scene& scene) {
  CullReport r{cull.culled.size(), cull.culled_area, {}, cull.culled_column_flux};
  for (const CulledSurface& c : cull.culled_by_surface)
    r.by_surface.push_back({c.surface, scene.surfaces.at(static_cast<std::size_t>(c.surface)).name, c.patches, c.area});
  return r;
}

void to_json(nlohmann::json& j, const CullReport& r) {
  nlohmann::json surfaces = nlohmann::json::array();
  for (const CulledSurfaceReport& s : r.by_surface)
    surfaces.push_back({{"surface", s.name}, {"index", s.surface}, {"patches", s.patches}, {"area", s.area}});
  j = {{"patches", r.patches},
       {"area", r.area},
       {"reason", "see no other patch: nothing can light them and nothing sees them"},
       {"by_surface", surfaces},
       {"column_flux", r.column_flux}};
}

void from_json(const nlohmann::json& j, CullReport& r) {
  read_keys(j, "patches", r.patches, "area", r.area, "column_flux", r.column_flux);
  r.by_surface.clear();
  for (const nlohmann::json& s : j.at("by_surface")) {
    CulledSurfaceReport& c = r.by_surface.emplace_back();
    read_keys(s, "surface", c.name, "index", c.surface, "patches", c.patches, "area", c.area);
  }
}

}  // namespace radbake::bake
