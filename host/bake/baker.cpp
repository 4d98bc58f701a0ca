#include "bake/baker.h"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>

#include "bake/bake_state.h"
#include "bake/display_stage.h"
#include "bake/patch_table.h"
#include "bake/solve_problem.h"
#include "bake/target_connection.h"
#include "fixed/quantise.h"
#include "formfactor/cache.h"
#include "formfactor/cull.h"
#include "formfactor/from_mesh.h"
#include "formfactor/matrix_stats.h"
#include "io/atomic_file.h"
#include "io/fnv1a.h"
#include "io/staged_directory.h"
#include "scene/load_scene.h"
#include "scene/units.h"

namespace radbake::bake {
namespace {

using Clock = std::chrono::steady_clock;
using nlohmann::json;

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

std::string hex(std::uint64_t v) {
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(v));
  return text;
}

// The preset with the user's overrides, checked.
struct Settings {
  double patch_size = 0;
  FormFactorMethod form_factors;
  int form_factor_bits = 16;
  double tolerance = 0;
  std::uint32_t max_shots = 0;
  double lightmap_texels_per_patch = 4;
};

Settings settle(const BakeOptions& o, const scene::Scene& scene) {
  const BakeSettings p = preset(o.quality);
  Settings s;
  s.patch_size = o.patch_size.value_or(scene.extent() / p.patches_per_extent);
  s.form_factors = p.form_factors;
  if (o.ff_method) s.form_factors.name = *o.ff_method;
  if (o.ff_samples) s.form_factors.samples = *o.ff_samples;
  if (o.ff_resolution) s.form_factors.resolution = *o.ff_resolution;
  s.form_factors.threads = o.threads;
  s.form_factor_bits = o.ff_bits.value_or(p.form_factor_bits);
  s.tolerance = o.tolerance.value_or(p.tolerance);
  s.max_shots = o.max_shots.value_or(p.max_shots);
  s.lightmap_texels_per_patch = p.lightmap_texels_per_patch;
  if (!(s.patch_size > 0) || !std::isfinite(s.patch_size))
    throw std::invalid_argument("patch size " + std::to_string(s.patch_size) + " is not a positive length");
  if (!(s.tolerance > 0 && s.tolerance < 1))
    throw std::invalid_argument("tolerance " + std::to_string(s.tolerance) + " is not in (0, 1)");
  if (s.form_factor_bits < 1 || s.form_factor_bits > 16)
    throw std::invalid_argument("form-factor bits " + std::to_string(s.form_factor_bits) + " are not in 1..16");
  return s;
}

// A counted and an uncounted bake solve alike, but their reports differ: not the same solve to reuse.
std::string target_identity(const BakeOptions& o) {
  std::string id = o.target;
  for (const std::string& a : o.emulator_args) id += ' ' + a;
  return id + " mode=" + std::to_string(static_cast<int>(o.mode)) + (o.count_instructions ? " counted" : "");
}

// report["solve"]["instructions"]: what the target ran inside the session's solve polling.
json instructions_report(const ShotInstructions& counted, int icount_shift) {
  // Unsigned, as a count is (and as report.json's reader reads it back): a shot is never below the empty window.
  return {{"total", static_cast<std::uint64_t>(counted.total())},
          {"per_shot_median", counted.median()},
          {"shots_counted", counted.per_shot.size()},
          {"ticks_per_instruction", counted.ticks_per_instruction},
          {"method", "QEMU -icount shift=" + std::to_string(icount_shift) + ", SysTick"}};
}

// Everything the solve's numbers depend on besides the form factors.
std::uint64_t solve_key(std::uint64_t geometry_key, const scene::Scene& scene, const scene::PatchMesh& mesh,
                        const Settings& s, const BakeOptions& o) {
  Fnv1a h;
  h.value(geometry_key);
  for (const scene::Patch& p : mesh.patches) {
    h.value(patch_reflectance(scene, p));
    h.value(patch_emission(scene, p));
  }
  h.value(s.form_factor_bits);
  h.value(s.tolerance);
  h.value(s.max_shots);
  h.text(target_identity(o));
  return h.h;
}

const char* units_source_name(scene::UnitsSource s) {
  switch (s) {
    case scene::UnitsSource::format: return "format";
    case scene::UnitsSource::option: return "option";
    case scene::UnitsSource::guessed: return "guessed";
  }
  return "?";
}

// report.json's keys for the bytes sent per request: the protocol's names in lower case ("begin_scene").
std::string request_key(protocol::MessageType t) {
  std::string key = protocol::message_type_name(t);
  std::transform(key.begin(), key.end(), key.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return key;
}

// The stages in the order they ran (or would have), each with whether it ran, its time and why not.
struct StageLog {
  json entries = json::array();
  void add(const char* name, bool ran, double seconds, const char* note = nullptr) {
    json j{{"stage", name}, {"ran", ran}, {"seconds", seconds}};
    if (note) j["note"] = note;
    entries.push_back(std::move(j));
  }
};

// The quantised scene, or the quantiser's refusal with what the user can change: row sums above 1
// come from form factors that overestimate (ray casting with few samples between patches that
// share an edge), not from the scene.
QuantisedScene quantise_for_target(const RadiosityProblem& problem, const Settings& s, const MatrixStats& st) {
  try {
    return quantise(problem, {s.form_factor_bits, kRadiosityBoundBitsMax});
  } catch (const std::domain_error& e) {
    std::string hint;
    if (st.max_row_sum > 1.0)
      hint = "; the form factors' row sums reach " + std::to_string(st.max_row_sum) + " with " + form_factor_method_key(s.form_factors) +
             ": try a more accurate method (--quality high, --ff-method high, or more --ff-samples)";
    throw std::domain_error(e.what() + hint);
  }
}

}  // namespace

// The target between bakes, and the scene it holds (for a material-only re-bake).
struct Baker::Resident {
  std::string identity;
  std::unique_ptr<TargetConnection> connection;
  std::uint64_t geometry_key = 0;
  QuantisedScene quantised;
  std::unique_ptr<RemoteScene> scene;
};

Baker::Baker() = default;
Baker::~Baker() = default;

BakeResult Baker::bake(const BakeOptions& o) {
  const auto progress = [&](const std::string& stage_name, double f) {
    if (o.progress) o.progress(stage_name, f);
  };
  BakeResult result;
  json& report = result.report;
  StageLog stages;
  const TargetChoice target_choice{o.target, o.emulator_args, o.count_instructions};
  check_target_choice(target_choice);  // a target that cannot do what is asked fails before the expensive stages

  // Load and mesh: always, they are how a re-bake learns what changed.
  auto start = Clock::now();
  scene::LoadOptions load;
  if (!o.units.empty()) load.metres_per_unit = scene::parse_units(o.units);
  const scene::LoadResult loaded = scene::load_scene(o.scene, load);
  for (const scene::Diagnostic& d : loaded.warnings) result.warnings.push_back(scene::to_string(d));
  const scene::Scene& scene = loaded.scene;
  const Settings settings = settle(o, scene);
  stages.add("load", true, seconds_since(start));

  start = Clock::now();
  const scene::PatchMesh mesh = scene::mesh_scene(scene, {settings.patch_size});
  if (mesh.patches.empty()) throw std::invalid_argument(o.scene.string() + ": no surface reflects or emits: nothing to solve");
  const FormFactorScene ff_scene = form_factor_scene(mesh);
  const std::string method_key = form_factor_method_key(settings.form_factors);
  const std::uint64_t geometry_key = form_factor_key(ff_scene, method_key);
  const std::uint64_t this_solve_key = solve_key(geometry_key, scene, mesh, settings, o);
  stages.add("mesh", true, seconds_since(start));

  // The output folder first: an unwritable one fails before the expensive stages.
  StagedDirectory out(o.out);
  result.out = out.target();
  const std::optional<BakeState> previous = read_bake_state(out.target());
  const bool same_geometry = previous && previous->geometry_key == geometry_key &&
                             previous->radiosity.size() == mesh.patches.size();
  const bool same_solve = same_geometry && previous->solve_key == this_solve_key;

  std::size_t occluder_faces = mesh.occluder_faces.size();
  report["scene"] = {{"file", o.scene.string()},
                     {"units", {{"metres_per_unit", scene.metres_per_unit}, {"source", units_source_name(scene.units_source)}}},
                     {"surfaces", scene.surfaces.size()},
                     {"occluder_surfaces", mesh.occluder_surfaces.size()},
                     {"occluder_faces", occluder_faces},
                     {"patch_size", settings.patch_size},
                     {"patches", mesh.patches.size()},
                     {"channels", mesh.channel_count()},
                     {"warnings", result.warnings}};
  json dropped = json::array();
  for (int s : mesh.occluder_surfaces)
    dropped.push_back({{"surface", scene.surfaces.at(static_cast<std::size_t>(s)).name},
                       {"reason", "neither reflects nor emits: blocks light only, not solved"}});
  report["scene"]["surfaces_dropped"] = dropped;
  report["quality"] = to_string(o.quality);

  std::vector<glm::dvec3> radiosity;
  if (same_solve) {
    radiosity = previous->radiosity;
    for (const char* section : {"form_factors", "target", "solve", "link"})
      if (previous->report.contains(section)) report[section] = previous->report[section];
    report["scene"]["patches_solved"] = previous->report["scene"].value("patches_solved", mesh.patches.size());
    stages.add("form_factors", false, 0, "reused: same geometry and method as the last bake in this folder");
    stages.add("quantise", false, 0, "reused with the solve");
    stages.add("solve", false, 0, "reused: same materials, bits, tolerance and target as the last bake");
  } else {
    // Form factors: the cache, or computed (and stored).
    start = Clock::now();
    const FormFactorCache cache(o.cache_dir.empty() ? FormFactorCache::default_directory() : o.cache_dir);
    std::optional<FormFactorMatrix> cached = o.use_cache ? cache.load(geometry_key) : std::nullopt;
    const bool hit = cached.has_value();
    FormFactorRunStats ff_stats;
    const FormFactorMatrix f = hit ? std::move(*cached)
                                   : compute_form_factors(ff_scene, settings.form_factors,
                                                          [&](double done) { progress("form factors", done); }, &ff_stats);
    if (!hit && o.use_cache) {
      try {
        cache.store(geometry_key, f);
      } catch (const std::exception& e) {
        result.warnings.push_back(std::string("form factors not cached: ") + e.what());
      }
    }
    const MatrixStats st = matrix_stats(ff_scene, f);
    stages.add("form_factors", !hit, seconds_since(start), hit ? "from the form-factor cache" : nullptr);
    report["form_factors"] = {{"method", settings.form_factors.name},
                              {"parameters", method_key},
                              {"key", hex(geometry_key)},
                              {"cache", !o.use_cache ? "off" : hit ? "hit" : "miss"},
                              {"rays", ff_stats.rays},
                              {"pairs", ff_stats.pairs},
                              {"row_sum", {{"min", st.min_row_sum}, {"mean", st.mean_row_sum}, {"max", st.max_row_sum}}},
                              {"max_reciprocity_error", st.max_reciprocity_error},
                              {"zero_fraction", st.zero_fraction}};

    // Patches that see nothing (and so are seen by nothing) leave the solve: B = E for them.
    std::vector<int> patch_surface;
    for (const scene::Patch& p : mesh.patches) patch_surface.push_back(p.surface);
    const CullResult culled = cull_unseen_patches(ff_scene, f, patch_surface);
    const std::vector<int>& solved = culled.kept;
    json by_surface = json::array();
    for (const CulledSurface& c : culled.culled_by_surface)
      by_surface.push_back({{"surface", scene.surfaces.at(static_cast<std::size_t>(c.surface)).name},
                            {"patches", c.patches},
                            {"area", c.area}});
    report["scene"]["patches_solved"] = solved.size();
    report["scene"]["culled"] = {{"patches", culled.culled.size()},
                                 {"area", culled.culled_area},
                                 {"reason", "see no other patch: nothing can light them and nothing sees them"},
                                 {"by_surface", by_surface},
                                 {"column_flux", culled.culled_column_flux}};
    if (solved.empty()) throw std::invalid_argument(o.scene.string() + ": no patch sees another: nothing to solve");

    start = Clock::now();
    const RadiosityProblem problem = solve_problem(scene, mesh, f, solved);
    QuantisedScene q = quantise_for_target(problem, settings, st);
    report["form_factors"]["quantisation"] = {{"bits", settings.form_factor_bits},
                                              {"max_column_energy_error", q.max_column_energy_error},
                                              {"zeroed_form_factors", q.zeroed_form_factors},
                                              {"zero_fraction", q.zero_fraction},
                                              {"energy_error_fraction", q.energy_error_fraction},
                                              {"energy_error_abs_fraction", q.energy_error_abs_fraction},
                                              {"zeroed_energy_fraction", q.zeroed_energy_fraction},
                                              {"zeroed_emitters", q.zeroed_emitters},
                                              {"zeroed_emission_fraction", q.zeroed_emission_fraction},
                                              {"max_row_sum", q.max_row_sum},
                                              {"max_reflectance_error", q.max_reflectance_error}};
    stages.add("quantise", true, seconds_since(start));

    start = Clock::now();
    const std::string identity = target_identity(o);
    if (!resident_ || resident_->identity != identity) {
      resident_ = std::make_unique<Resident>();
      resident_->identity = identity;
      resident_->connection = std::make_unique<TargetConnection>(target_choice);
    }
    Resident& r = *resident_;
    TargetLink& link = r.connection->link();
    const LinkStats before = link.stats();
    // A material change on a resident target keeps its form factors: PATCHES only.
    const bool keep_matrix = r.scene && r.geometry_key == geometry_key && r.scene->mode() == protocol::SolveMode::resident &&
                             q.mantissa == r.quantised.mantissa && q.shift == r.quantised.shift;
    r.quantised = std::move(q);
    if (keep_matrix) r.scene->update_materials(r.quantised);
    else r.scene = std::make_unique<RemoteScene>(link, r.quantised, o.mode);
    r.geometry_key = geometry_key;
    RemoteSolveOptions solve_options;
    solve_options.tolerance = settings.tolerance;
    solve_options.max_shots = settings.max_shots;
    solve_options.progress = [&](const protocol::StatusReply& s) {
      const double emitted = static_cast<double>(s.emitted_power), unshot = static_cast<double>(s.unshot_power);
      if (emitted > 0 && unshot > 0)  // log progress from 1 down to the tolerance
        progress("solve", std::clamp(std::log(emitted / unshot) / std::log(1 / settings.tolerance), 0.0, 1.0));
    };
    const FixedSolveResult solution = r.scene->solve(solve_options);
    progress("solve", 1.0);
    const LinkStats& after = link.stats();
    const protocol::HelloReply& hello = r.connection->hello();
    report["target"] = {{"spec", o.target},
                        {"name", hello.target_name},
                        {"firmware", std::to_string(hello.firmware_major) + "." + std::to_string(hello.firmware_minor) + "." +
                                         std::to_string(hello.firmware_patch)},
                        {"build", hex(hello.build_id).substr(8)},
                        {"arena_bytes", hello.arena_bytes},
                        {"max_payload", hello.max_payload},
                        {"mode", r.scene->mode() == protocol::SolveMode::resident ? "resident" : "streaming"},
                        {"form_factors_resent", !keep_matrix}};
    report["solve"] = {{"shots", solution.report.shots},
                       {"stop", fw::stop_reason_name(solution.report.stop)},
                       {"tolerance", settings.tolerance},
                       {"unshot_fraction", solution.unshot_fraction},
                       {"lost_energy_fraction", solution.residue_fraction},
                       {"saturations", solution.report.saturations}};
    json by_request = json::object();
    for (const auto& [type, bytes] : after.bytes_by_request) {
      const auto was = before.bytes_by_request.find(type);
      const std::uint64_t sent = bytes - (was == before.bytes_by_request.end() ? 0 : was->second);
      if (sent > 0) by_request[request_key(type)] = sent;
    }
    report["link"] = {{"bytes_sent", after.bytes_sent - before.bytes_sent},
                      {"bytes_sent_by_request", by_request},
                      {"bytes_received", after.bytes_received - before.bytes_received},
                      {"frames_sent", after.frames_sent - before.frames_sent},
                      {"frames_received", after.frames_received - before.frames_received},
                      {"retransmits", after.retransmits - before.retransmits},
                      {"timeouts", after.timeouts - before.timeouts}};
    if (r.connection->counting()) {
      // Its QEMU ends to complete the counts, so the next bake starts another (also when the count fails).
      const std::unique_ptr<Resident> ended = std::move(resident_);
      ended->scene.reset();
      report["solve"]["instructions"] =
          instructions_report(ended->connection->end_and_count(solution.report.shots), ended->connection->icount_shift());
    }
    stages.add("solve", true, seconds_since(start), keep_matrix ? "materials only: form factors kept on the target" : nullptr);
    radiosity = patch_radiosity(scene, mesh, solved, problem.channel_count, solution.radiosity);
  }

  // Display, and the tables.
  start = Clock::now();
  DisplayOptions display;
  display.camera = o.camera;
  display.lightmap_texels_per_patch = settings.lightmap_texels_per_patch;
  report["display"] = write_display(out.path(), scene, mesh, radiosity, display);
  write_file_atomically(out.path() / "patches.csv", [&](std::ostream& s) { write_patch_table(s, scene, mesh, radiosity); });
  stages.add("display", true, seconds_since(start));

  json ran = json::array(), reused = json::array();
  for (const json& s : stages.entries) (s["ran"].get<bool>() ? ran : reused).push_back(s["stage"]);
  report["stages"] = stages.entries;
  report["stages_ran"] = ran;
  report["stages_reused"] = reused;
  write_file_atomically(out.path() / "report.json", [&](std::ostream& s) { s << report.dump(2) << '\n'; });
  write_bake_state(out.path(), {geometry_key, this_solve_key, radiosity, report});
  out.commit();
  return result;
}

}  // namespace radbake::bake
