// `radbake bake SCENE --out DIR`: the whole job — patches, form factors, a solve on the target,
// lightmaps, a rendered view and a glTF — into one folder, re-running only the stages whose inputs
// changed since the last bake there (bake/baker.h). Progress on a terminal; a short summary on
// stdout, or the report itself with --json.
#include <cstdio>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>

#include "bake/baker.h"
#include "formfactor/method.h"
#include "commands.h"
#include "progress.h"

namespace radbake::cli {
namespace {

struct BakeCommandOptions {
  bake::BakeOptions bake;
  std::string quality = "normal";
  std::string mode = "auto";
  std::string profile;
  int window = protocol::kMaxWindow;  // read as a number (CLI11 reads a uint8_t as a character)
  std::string cache_dir;
  bool no_cache = false;
  bool json = false;
  bool quiet = false;
};

TargetMode parse_mode(const std::string& m) {
  if (m == "resident") return TargetMode::resident;
  if (m == "streaming") return TargetMode::streaming;
  return TargetMode::automatic;
}

std::string joined(const std::vector<std::string>& names) {
  std::string text;
  for (const std::string& n : names) text += (text.empty() ? "" : ", ") + n;
  return text;
}

void print_summary(const bake::BakeResult& r) {
  const bake::BakeReport& j = r.report;
  std::printf("baked %s: %zu patches (%zu solved), %d channel%s\n", j.scene.file.c_str(), j.scene.patches, j.scene.patches_solved,
              j.scene.channels, j.scene.channels == 1 ? "" : "s");
  std::printf("solve on '%s' (%s): %u shots, %s, unshot %.3g of emitted, saturations %u\n", j.target.name.c_str(),
              j.target.mode.c_str(), j.solve.shots, j.solve.stop.c_str(), j.solve.unshot_fraction, j.solve.saturations);
  if (const auto& n = j.solve.instructions)
    std::printf("instructions in the solve: %llu over %zu shots, median %.0f a shot (%s)\n",
                static_cast<unsigned long long>(n->total), n->shots_counted, n->per_shot_median, n->method.c_str());
  const std::string reused = joined(j.stages.reused());
  std::printf("stages run: %s%s%s\n", joined(j.stages.ran()).c_str(), reused.empty() ? "" : "; reused: ", reused.c_str());
  std::printf("wrote %s/ (report.json, patches.csv", r.out.string().c_str());
  for (const std::string& f : j.display.files) std::printf(", %s", f.c_str());
  std::printf(")\n");
}

int run_bake(BakeCommandOptions& o) {
  o.bake.quality = bake::parse_quality(o.quality);
  o.bake.mode = parse_mode(o.mode);
  if (!o.profile.empty()) o.bake.emulator_args = {"--profile", o.profile};
  o.bake.window = static_cast<std::uint8_t>(o.window);  // 1..32, checked by the option
  o.bake.cache_dir = o.cache_dir;
  o.bake.use_cache = !o.no_cache;
  std::map<std::string, std::unique_ptr<Progress>> bars;
  const bool quiet = o.quiet || o.json;
  o.bake.progress = [&](const std::string& stage, double f) {
    auto& bar = bars[stage];
    if (!bar) bar = std::make_unique<Progress>(stage, quiet);
    bar->update(f);
    if (f >= 1.0) bar->done();
  };
  bake::Baker baker;
  const bake::BakeResult r = baker.bake(o.bake);
  if (!quiet)
    for (const std::string& w : r.warnings) std::fprintf(stderr, "%s\n", w.c_str());
  if (o.json) std::printf("%s\n", r.report.to_json().dump(2).c_str());
  else print_summary(r);
  return 0;
}

}  // namespace

void add_bake_command(CLI::App& app) {
  auto o = std::make_shared<BakeCommandOptions>();
  CLI::App* cmd = app.add_subcommand("bake", "Bake a scene's radiosity into lightmaps, a view and a glTF, solving on a target");
  cmd->add_option("SCENE", o->bake.scene, "Scene file (OBJ+MTL, glTF, glb)")->required();
  cmd->add_option("--out", o->bake.out, "Output folder (replaced as a whole when the bake succeeds)")->required();
  cmd->add_option("--target", o->bake.target,
                  "emulator (default), qemu:m3 or qemu:microbit (a Cortex-M image under QEMU), serial:DEVICE, tcp:HOST:PORT, "
                  "usb[:VID:PID[:SERIAL]] or hid[:VID:PID[:SERIAL]]");
  cmd->add_flag("--count-instructions", o->bake.count_instructions,
                "Count the instructions the target runs in the solve (QEMU -icount) into report.json; needs a qemu: target");
  cmd->add_option("--window", o->window,
                  "The most form-factor requests in flight while streaming, 1 (stop-and-wait) to 32 (default); the board may "
                  "allow fewer, and the result does not depend on it")
      ->check(CLI::Range(1, 32));
  cmd->add_option("--emulator-profile", o->profile, "The emulator's memory: 16k, 64k or 264k (default)")
      ->check(CLI::IsMember({"16k", "64k", "264k"}));
  cmd->add_option("--mode", o->mode, "auto (default), resident or streaming")
      ->check(CLI::IsMember({"auto", "resident", "streaming"}));
  cmd->add_option("--quality", o->quality, "Preset: draft, normal (default) or high")
      ->check(CLI::IsMember({"draft", "normal", "high"}));
  cmd->add_option("--patch-size", o->bake.patch_size,
                  "Target patch size in scene units (default: the preset's share of the scene's mesh scale, the side of the "
                  "cube with its bounding box's surface area)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--contact-grading", o->bake.contact_grading,
                  "Width of the row of patches beside each contact where an object stands on or against a surface, in "
                  "patch sizes (default 0.25; 0: no graded row)")
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--tolerance", o->bake.tolerance, "Stop when this fraction of the emitted power is left unshot")
      ->check(CLI::Range(1e-12, 0.5));
  cmd->add_option("--max-shots", o->bake.max_shots, "Shot limit of the solve");
  cmd->add_option("--ff-method", o->bake.ff_method, form_factor_method_help())->check(CLI::IsMember(form_factor_method_names()));
  cmd->add_option("--ff-samples", o->bake.ff_samples, "raycast: sample points per patch, a perfect square")
      ->check(CLI::Range(1, 4096));
  cmd->add_option("--ff-resolution", o->bake.ff_resolution, "hemicube: pixels across the top face")->check(CLI::Range(2, 4096));
  cmd->add_option("--ff-bits", o->bake.ff_bits, "Form-factor mantissa bits: 8, 12 or 16")->check(CLI::IsMember({8, 12, 16}));
  cmd->add_option(
         "--elements", o->bake.elements,
         "Receiving elements per patch side: patches shoot, K x K elements each receive (a final gather) and are shown; 1: off")
      ->check(CLI::Range(1, 16));
  cmd->add_option("--camera", o->bake.camera, "View: eye,target,up,fov (9 coordinates and degrees), e.g. 0,1,4,0,1,0,0,1,0,40");
  cmd->add_option("--texels-per-unit", o->bake.texels_per_unit,
                  "Lightmap texels per scene unit (default: 256 across the scene's extent, at least 4 across a patch)");
  cmd->add_option("--lightmap-max-size", o->bake.lightmap_max_size,
                  "Largest lightmap page side in texels, 16 to 16384 (default 4096); a larger atlas gets several pages");
  cmd->add_option("--uv", o->bake.uv,
                  "Lightmap layout: atlas (default, generated) or scene (the file's own: glTF TEXCOORD_1, OBJ vt)");
  cmd->add_option("--units", o->bake.units, "Scene units: mm, cm, m, or metres per unit");
  cmd->add_option("--threads", o->bake.threads, "Worker threads (default: every core)")->check(CLI::NonNegativeNumber);
  cmd->add_option("--cache", o->cache_dir, "Form-factor cache folder (default: $RADBAKE_CACHE, $XDG_CACHE_HOME/radbake)");
  cmd->add_flag("--no-cache", o->no_cache, "Compute form factors afresh and do not store them");
  cmd->add_flag("--json", o->json, "Print the report as JSON");
  cmd->add_flag("--quiet", o->quiet, "No progress or warnings on stderr");
  cmd->callback([o] { run_bake(*o); });
}

}  // namespace radbake::cli
