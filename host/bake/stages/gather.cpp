// The final gather of a two-level solve (bake/element_stage.h): every element's radiosity from its
// row to the solved patches and their radiosities, which then replace the patches' for display.
#include <chrono>
#include <cmath>

#include "bake/element_stage.h"
#include "bake/form_factor_stage.h"
#include "bake/quantise_stage.h"
#include "bake/resolved_settings.h"
#include "bake/scene_stage.h"
#include "bake/solve_problem.h"
#include "bake/solve_stage.h"
#include "target/remote_gather.h"
#include "bake/stage.h"
#include "bake/stage_log.h"

namespace radbake::bake {
namespace {

StageOutcome gather(BakeContext& ctx) {
  if (!ctx.artefacts.has<ElementedScene>())
    return {.ran = false, .note = std::string(kStageOffNote) + "the patches are the elements"};
  const auto start = std::chrono::steady_clock::now();
  const BakeOptions& o = ctx.options;
  const scene::Scene& scene = ctx.artefacts.get<LoadedScene>().scene;
  const MeshedScene& meshed = ctx.artefacts.get<MeshedScene>();
  const ElementedScene& elements = ctx.artefacts.get<ElementedScene>();
  const FormFactorStageResult& ff = ctx.artefacts.get<FormFactorStageResult>();  // its cull
  const QuantiseStageResult& q = ctx.artefacts.get<QuantiseStageResult>();
  const std::vector<int>& kept = ff.cull->kept;

  const ElementRowsResult& rows = ctx.artefacts.get<ElementRowsResult>();  // the element_rows stage's

  // The elements' materials, and the solved patches' radiosities back in the solve's LSB (the
  // solve stage's result is LSB / scale exactly; the scale is a scalar the solve's move left).
  const int channels = q.channel_count;
  const double scale = q.quantised.radiosity_scale;
  const std::vector<scene::Patch>& ep = elements.elements.mesh.patches;
  std::vector<double> rho, emission;
  for (const scene::Patch& e : ep) {
    const glm::dvec3 r = patch_reflectance(scene, e), em = patch_emission(scene, e);
    for (int c = 0; c < channels; ++c) {
      rho.push_back(r[c]);
      emission.push_back(em[c]);
    }
  }
  const std::vector<double> columns = solved_columns(rows.rows, kept);
  const QuantisedRows qr = quantise_rows({.element_count = static_cast<std::uint32_t>(ep.size()),
                                          .patch_count = static_cast<std::uint16_t>(kept.size()),
                                          .channel_count = channels,
                                          .rows = columns,
                                          .reflectance = rho,
                                          .emission = emission,
                                          .radiosity_scale = scale,
                                          .bits = ctx.artefacts.get<ResolvedSettings>().form_factor_bits});
  const std::vector<glm::dvec3>& patch_rgb = ctx.artefacts.get<PatchRadiosity>().rgb;
  std::vector<std::uint32_t> patch_lsb;
  for (int p : kept)
    for (int c = 0; c < channels; ++c)
      patch_lsb.push_back(static_cast<std::uint32_t>(std::nearbyint(patch_rgb[static_cast<std::size_t>(p)][c] * scale)));

  // On the target that solved, when it is still connected (a counting target has ended); else the
  // same integer code in this process.
  const bool on_target = ctx.resident && ctx.resident->connection;
  GatherResult g;
  LinkReport link;
  if (on_target) {
    TargetLink& l = ctx.resident->connection->link();
    const LinkStats before = l.stats();
    g = gather_on_target(l, qr);
    link = link_report(before, l.stats());
    add_link(ctx.report.link, link);
  } else {
    g = gather_fixed(qr, patch_lsb);
  }
  std::vector<glm::dvec3> element_rgb(ep.size());
  for (std::size_t e = 0; e < ep.size(); ++e)
    for (int c = 0; c < 3; ++c)
      element_rgb[e][c] =
          g.radiosity_lsb[e * static_cast<std::size_t>(channels) + static_cast<std::size_t>(channels == 1 ? 0 : c)] / scale;
  ctx.artefacts.put(PatchRadiosity{std::move(element_rgb)});

  ElementsReport r;
  r.per_side = elements.elements.per_side;
  r.elements = ep.size();
  r.patches = meshed.mesh.patches.size();
  r.rows_seconds = rows.stats.seconds;
  r.rows_cache = !o.use_cache ? "off" : rows.cache_hit ? "hit" : "miss";
  r.pairs = rows.stats.pairs;
  r.pairs_traced = rows.stats.pairs_traced;
  r.rays = rows.stats.rays;
  r.max_row_sum = qr.max_row_sum;
  r.zero_fraction = qr.zero_fraction;
  r.rows_scaled = qr.rows_scaled;
  r.saturations = g.saturations;
  r.gathered_on = on_target ? "target" : "host";
  r.link = {link.bytes_sent, link.bytes_received, link.requests};
  r.row_bytes = gather_row_bytes(qr);
  r.gather_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ctx.report.sections.set("elements", r);
  return {};
}

void key(const BakeContext& ctx, Fnv1a& h) { h.value(ctx.options.elements); }

// A folder baked without elements has no section; with them, the same solve key means it has one.
std::optional<std::string> reuse(BakeReport& report, const nlohmann::json& previous) {
  if (!previous.contains("elements")) return std::string(kStageOffNote) + "the patches are the elements";
  report.sections.by_key["elements"] = previous.at("elements");
  return "reused with the solve";
}

const StageRegistration kRegistered{
    {.name = "gather", .phase = Phase::solve, .order = 500, .run = gather, .key = key, .reuse = reuse, .section = "elements"}};

}  // namespace
}  // namespace radbake::bake
