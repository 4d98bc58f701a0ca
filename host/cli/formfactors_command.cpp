// `radbake formfactors SCENE --method M --out FILE.csv`: the form factors of a meshed scene for
// inspection, the same numbers that feed a solve. FILE.csv has `i,j,F` rows (non-zero entries);
// FILE.patches.csv beside it has the patch table. Both are written atomically. A short report
// (row sums, reciprocity, zeros, time, and the patches culled because they see nothing: see
// formfactor/cull.h) goes to stdout, as JSON with --json. The CSV keeps every patch; the patch
// table says which are culled.
#include <cstdio>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <string>

#include "bake/form_factor_stage.h"
#include "bake/scene_stage.h"
#include "commands.h"
#include "formfactor/cull.h"
#include "formfactor/method.h"
#include "io/atomic_file.h"
#include "io/missing_folders.h"
#include "progress.h"

namespace radbake::cli {
namespace {

struct FormFactorsOptions {
  std::string scene;
  FormFactorMethod method{"exact-unoccluded"};
  std::string out;
  double patch_size = 0;
  std::string units;
  std::string cache_dir;
  bool no_cache = false;
  bool json = false;
  bool quiet = false;
};

void write_outputs(const FormFactorsOptions& o, const scene::PatchMesh& mesh, const FormFactorMatrix& f, const CullResult& cull) {
  const std::filesystem::path out = o.out;
  if (out.has_parent_path()) make_missing_folders(out.parent_path(), out);
  write_file_atomically(out, [&](std::ostream& s) {
    s << "i,j,F\n" << std::setprecision(17);
    for (int i = 0; i < f.patch_count; ++i)
      for (int j = 0; j < f.patch_count; ++j)
        if (f(i, j) != 0.0) s << i << ',' << j << ',' << f(i, j) << '\n';
  });
  std::filesystem::path table = out;
  table.replace_extension(".patches.csv");
  write_file_atomically(table, [&](std::ostream& s) {
    s << "id,surface,area,cx,cy,cz,nx,ny,nz,culled\n" << std::setprecision(17);
    for (std::size_t k = 0; k < mesh.patches.size(); ++k) {
      const scene::Patch& p = mesh.patches[k];
      s << k << ',' << p.surface << ',' << p.area << ',' << p.centroid.x << ',' << p.centroid.y << ',' << p.centroid.z << ','
        << p.normal.x << ',' << p.normal.y << ',' << p.normal.z << ',' << (cull.reduced_index[k] < 0 ? 1 : 0) << '\n';
    }
  });
}

int run_formfactors(const FormFactorsOptions& o) {
  // The bake's own load and mesh stages, so the matrix is the one a bake of the scene would solve.
  const bake::LoadedScene loaded = bake::run_load_stage(o.scene, o.units);
  if (!o.json && !o.quiet)
    for (const std::string& w : loaded.warnings) std::fprintf(stderr, "%s\n", w.c_str());
  const bake::MeshedScene meshed = bake::run_mesh_stage(o.scene, loaded.scene, o.patch_size);
  const scene::PatchMesh& mesh = meshed.mesh;
  const FormFactorScene& s = meshed.form_factor_scene;

  Progress progress("form factors", o.quiet || o.json);
  const bake::FormFactorStageResult ff = bake::run_form_factor_stage(
      mesh, s, {.method = o.method, .use_cache = !o.no_cache, .cache_dir = o.cache_dir, .progress = [&](double done) {
                  progress.update(done);
                }});
  progress.done();
  if (!ff.not_cached.empty()) std::fprintf(stderr, "radbake formfactors: warning: not cached: %s\n", ff.not_cached.c_str());
  const FormFactorMatrix& f = ff.matrix;
  const CullResult& cull = *ff.cull;
  write_outputs(o, mesh, f, cull);
  const MatrixStats& st = ff.stats;
  const bake::CullReport culled = bake::cull_report(cull, loaded.scene);
  std::string culled_text;
  for (const bake::CulledSurfaceReport& c : culled.by_surface)
    culled_text += (culled_text.empty() ? " (" : ", ") + c.name + " " + std::to_string(c.patches);
  if (!culled_text.empty()) culled_text += ")";
  nlohmann::json report = bake::matrix_stats_json(st);
  report.update({{"scene", o.scene},
                 {"method", o.method.name},
                 {"patches", f.patch_count},
                 {"occluder_faces", s.occluders.size()},
                 {"seconds", ff.seconds},
                 {"cache", bake::to_string(ff.cache)},
                 {"culled", culled},
                 {"out", o.out}});
  if (o.json) std::printf("%s\n", report.dump(2).c_str());
  else
    std::printf(
        "%d patches, %s (cache %s): %.3f s; row sums %.6f..%.6f (mean %.6f), reciprocity error %.2g, %.1f%% zero; "
        "culled %zu patches, area %.6g%s; wrote %s\n",
        f.patch_count, o.method.name.c_str(), bake::to_string(ff.cache), ff.seconds, st.min_row_sum, st.max_row_sum,
        st.mean_row_sum, st.max_reciprocity_error, 100 * st.zero_fraction, cull.culled.size(), cull.culled_area,
        culled_text.c_str(), o.out.c_str());
  return 0;
}

}  // namespace

void add_formfactors_command(CLI::App& app) {
  auto o = std::make_shared<FormFactorsOptions>();
  CLI::App* cmd = app.add_subcommand("formfactors", "Compute a scene's form factors and write them as CSV");
  cmd->add_option("SCENE", o->scene, "Scene file (OBJ+MTL, glTF, glb)")->required();
  cmd->add_option("--method", o->method.name, form_factor_method_help())->check(CLI::IsMember(form_factor_method_names()));
  cmd->add_option("--resolution", o->method.resolution, "hemicube: pixels across the top face (even)")
      ->check(CLI::Range(2, 4096));
  cmd->add_option("--samples", o->method.samples,
                  "raycast, high: sample points per patch of a pair, a perfect square (4, 16, 64, ...); high casts them "
                  "only for pairs a blocker may stand between")
      ->check(CLI::Range(1, 4096));
  cmd->add_option("--visibility", o->method.visibility,
                  "high: rays (Embree rays, --samples per patch; the default) or clip (exact shadow clipping at "
                  "adaptive Gauss-Legendre points of the smaller patch, --samples per cell)")
      ->check(CLI::IsMember(high_visibility_names()));
  cmd->add_option("--seed", o->method.seed, "raycast, high with rays: seed of the jittered samples");
  cmd->add_option("--order", o->method.quadrature_order,
                  "high: Gauss-Legendre points per piece of the exact contour integral (default 8)")
      ->check(CLI::Range(1, 64));
  cmd->add_option("--out", o->out, "CSV of i,j,F rows; the patch table goes beside it")->required();
  cmd->add_option("--patch-size", o->patch_size, "Target patch size in scene units (default: extent / 16)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--units", o->units, "Scene units: mm, cm, m, or metres per unit");
  cmd->add_option("--threads", o->method.threads, "Worker threads (default: every core)")->check(CLI::NonNegativeNumber);
  cmd->add_option("--cache", o->cache_dir, "Form-factor cache folder (default: $RADBAKE_CACHE, $XDG_CACHE_HOME/radbake)");
  cmd->add_flag("--no-cache", o->no_cache, "Compute afresh and do not store");
  cmd->add_flag("--json", o->json, "Print the report as JSON");
  cmd->add_flag("--quiet", o->quiet, "No progress or warnings on stderr");
  cmd->callback([o] { run_formfactors(*o); });
}

}  // namespace radbake::cli
