// The two-level solve's stages (scene/elements.h): the patches the mesh stage made stay the
// shooters of the solve; each is cut into per_side² receiving elements, whose radiosities a final
// gather makes from the solved patches' (B_e = E_e + ρ_e Σ_s F_es B_s). The elements are what the
// display shows. Off (per_side 1) unless asked (`--elements K`).
//
// Stage rule: the elements are geometry (the prepare phase makes them, the geometry key holds
// per_side); their rows to the patches are cached on disk like the patch matrix, so a material
// change re-solves and re-gathers without recomputing a factor; a view change re-displays the
// radiosity the folder kept, element by element.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>

#include "bake/link_report.h"
#include "fixed/element_gather.h"
#include "formfactor/element_rows.h"
#include "formfactor/method.h"
#include "formfactor/patch_geometry.h"
#include "scene/elements.h"
#include "scene/scene.h"

namespace radbake::bake {

struct ElementedScene {
  scene::ElementMesh elements;
  FormFactorScene polygons;  // the elements as the form factors see them (no occluders)
};

ElementedScene run_element_stage(const scene::PatchMesh& patches, int per_side);

// The cache key of the rows: the patch matrix's key (geometry and method), per_side, and a version.
std::uint64_t element_rows_key(std::uint64_t patch_key, int per_side);

struct ElementRowsResult {
  formfactor::ElementRows rows;  // every element × every mesh patch
  formfactor::ElementRowStats stats;
  bool cache_hit = false;
  std::string not_cached;  // why computed rows could not be stored; empty when stored (or not asked)
};

// From the cache (`cache_dir`, empty: the form factors' default) when `use_cache`, else computed
// with the high kernel at `method`'s samples, seed and quadrature, and stored.
ElementRowsResult element_rows(const FormFactorScene& patches, const ElementedScene& elements, const FormFactorMethod& method,
                               std::uint64_t key, bool use_cache, const std::filesystem::path& cache_dir,
                               const std::function<void(double)>& progress);

// The rows over the solved patches only (columns kept[i], in that order).
std::vector<double> solved_columns(const formfactor::ElementRows& rows, const std::vector<int>& kept);

// Adds the gather's traffic to the solve's report.json "link": the solve's bytes are then the
// whole two-level solve's, and the projection is made again from the sums.
void add_link(LinkReport& total, const LinkReport& more);

struct GatherLinkReport {  // what the gather sent when a target did it
  std::uint64_t bytes_sent = 0, bytes_received = 0, requests = 0;
};

struct ElementsReport {
  int per_side = 1;
  std::size_t elements = 0, patches = 0;
  double rows_seconds = 0;  // 0 on a cache hit
  std::string rows_cache;   // "hit", "miss" or "off"
  std::uint64_t pairs = 0, pairs_traced = 0, rays = 0;
  double max_row_sum = 0, zero_fraction = 0;
  std::uint32_t rows_scaled = 0, saturations = 0;
  std::string gathered_on;  // "target" or "host"
  double gather_seconds = 0;
  GatherLinkReport link;
  std::size_t row_bytes = 0;  // the rows as GATHER sends them (dense u16 mantissas and the per-row header)
};
void to_json(nlohmann::json& j, const ElementsReport& r);
void from_json(const nlohmann::json& j, ElementsReport& r);

}  // namespace radbake::bake
