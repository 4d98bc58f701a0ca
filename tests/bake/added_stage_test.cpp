// A stage added the way a new one is (host/bake/README.md): this file alone defines and registers
// a solve stage with its own report section and key, and a display stage after the built-in one.
// The bake runs them in their places, report.json carries the section, reads it back, and the
// stage rule treats them as the built-in stages are treated. Its own test binary: every bake in
// it runs these stages.
#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "bake/baker.h"
#include "bake/bake_state.h"
#include "bake/form_factor_stage.h"
#include "bake/scene_stage.h"
#include "bake/stage.h"
#include "bake_folder.h"
#include "test_support.h"

namespace radbake::bake {
namespace {

// The added stage's input that no other stage knows: a key change must re-solve.
double g_scale = 1;

struct SolvedArea {
  std::size_t patches = 0;
  double area = 0;  // of the solved patches, times g_scale
};
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(SolvedArea, patches, area)

StageOutcome solved_area(BakeContext& ctx) {
  const scene::PatchMesh& mesh = ctx.artefacts.get<MeshedScene>().mesh;
  SolvedArea part;
  for (const int i : ctx.artefacts.get<FormFactorStageResult>().cull->kept) {
    ++part.patches;
    part.area += mesh.patches.at(static_cast<std::size_t>(i)).area * g_scale;
  }
  ctx.report.sections.set("solved_area", part);
  return {.note = "added by a test"};
}
void solved_area_key(const BakeContext&, Fnv1a& h) { h.value(g_scale); }

StageOutcome area_note(BakeContext& ctx) {
  std::ofstream(ctx.out / "solved_area.txt") << ctx.report.sections.get<SolvedArea>("solved_area").area << '\n';
  return {};
}

const StageRegistration kSolvedArea{{.name = "solved_area",
                                     .phase = Phase::solve,
                                     .order = 350,  // after quantise, before the solve
                                     .run = solved_area,
                                     .key = solved_area_key,
                                     .section = "solved_area"}};
const StageRegistration kAreaNote{{.name = "area_note", .phase = Phase::display, .order = 200, .run = area_note}};

BakeOptions small_bake(const std::filesystem::path& dir) { return testing::small_bake(dir / "out", dir / "cache"); }

double solved_patch_area(const BakeResult& r, const BakeOptions& o) {
  const LoadedScene loaded = run_load_stage(o.scene, "");
  const MeshedScene meshed = run_mesh_stage(o.scene, loaded.scene, *o.patch_size);
  double area = 0;
  for (std::size_t i = 0; i < meshed.mesh.patches.size(); ++i) area += meshed.mesh.patches[i].area;
  const CullReport& culled = r.report.scene.culled.value();
  return area - culled.area;
}

nlohmann::json report_json(const BakeOptions& o) { return nlohmann::json::parse(std::ifstream(o.out / "report.json")); }

const std::vector<std::string> kAllStages{"load",        "mesh",  "capacity", "form_factors", "quantise",
                                          "solved_area", "solve", "display",  "area_note"};

TEST(AddedStage, RunsInItsPlaceAndItsSectionIsWrittenAndReadBack) {
  g_scale = 1;
  const auto dir = scene::testing::fresh_temp_dir();
  const BakeOptions o = small_bake(dir);
  const BakeResult r = Baker().bake(o);
  EXPECT_EQ(r.report.stages.ran(), kAllStages);
  const nlohmann::json written = report_json(o);
  EXPECT_EQ(written.at("solved_area").at("patches"), r.report.scene.patches_solved);
  EXPECT_NEAR(written.at("solved_area").at("area").get<double>(), solved_patch_area(r, o), 1e-9 * solved_patch_area(r, o));
  const SolvedArea read = BakeReport::from_json(written).sections.get<SolvedArea>("solved_area");
  EXPECT_EQ(read.patches, r.report.scene.patches_solved);
  EXPECT_EQ(BakeReport::from_json(written).to_json(), written);
  std::ifstream note(o.out / "solved_area.txt");
  double noted = 0;
  ASSERT_TRUE(note >> noted);
  EXPECT_NEAR(noted, read.area, 1e-4 * read.area);  // written at the stream's default 6 digits
}

TEST(AddedStage, IsReusedWithTheSolveAndRunsAgainWhenItsKeyChanges) {
  g_scale = 1;
  const auto dir = scene::testing::fresh_temp_dir();
  BakeOptions o = small_bake(dir);
  Baker().bake(o);
  const nlohmann::json first = report_json(o).at("solved_area");

  o.camera = "278,273,-800,278,273,0,0,1,0,39";  // a view change: the section comes with the solve
  const BakeResult view = Baker().bake(o);
  EXPECT_EQ(view.report.stages.reused(),
            (std::vector<std::string>{"capacity", "form_factors", "quantise", "solved_area", "solve"}));
  EXPECT_EQ(report_json(o).at("solved_area"), first);

  g_scale = 2;  // the stage's own input: the solve phase runs, the form factors from the cache
  const BakeResult rescaled = Baker().bake(o);
  g_scale = 1;
  EXPECT_EQ(rescaled.report.stages.ran(),
            (std::vector<std::string>{"load", "mesh", "capacity", "quantise", "solved_area", "solve", "display", "area_note"}));
  EXPECT_DOUBLE_EQ(report_json(o).at("solved_area").at("area").get<double>(), 2 * first.at("area").get<double>());
}

// A folder whose last report lacks the section (a bake before the stage existed): the solve runs again.
TEST(AddedStage, AnEarlierReportWithoutItsSectionSolvesAgain) {
  g_scale = 1;
  const auto dir = scene::testing::fresh_temp_dir();
  const BakeOptions o = small_bake(dir);
  Baker().bake(o);
  const std::filesystem::path state_file = bake_state_path(o.out);
  nlohmann::json state = nlohmann::json::parse(std::ifstream(state_file));
  state["report"].erase("solved_area");
  std::ofstream(state_file) << state.dump();
  const BakeResult again = Baker().bake(o);
  EXPECT_EQ(again.report.stages.ran(),
            (std::vector<std::string>{"load", "mesh", "capacity", "quantise", "solved_area", "solve", "display", "area_note"}));
  EXPECT_EQ(report_json(o).at("solved_area").at("patches"), again.report.scene.patches_solved);
}

}  // namespace
}  // namespace radbake::bake
