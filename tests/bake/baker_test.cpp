// The bake end to end on the emulator: what lands in the folder, the stage rule in its three cases,
// the in-process material change on a resident target, and failures that must leave an earlier
// bake as it was.
#include "bake/baker.h"

#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "bake/bake_state.h"
#include "bake/solve_problem.h"
#include "fixed/fixed_solve.h"
#include "formfactor/cull.h"
#include "formfactor/from_mesh.h"
#include "formfactor/method.h"
#include "problem/row_normalise.h"
#include "scene/load_scene.h"
#include "target/qemu_target.h"
#include "bake_folder.h"
#include "support/missing_tool.h"
#include "test_support.h"

namespace radbake::bake {
namespace {

using scene::testing::fresh_temp_dir;
using scene::testing::project_scene;
using testing::radiosity_of;
using testing::small_bake;

std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The Cornell box in `dir` with its red wall reflecting `red`: called again on the same folder, the
// materials change and the geometry does not.
std::filesystem::path cornell_with_red(const std::filesystem::path& dir, const std::string& red) {
  std::filesystem::create_directories(dir);
  if (!std::filesystem::exists(dir / "cornell-box.obj"))
    std::filesystem::copy_file(project_scene("cornell-box.obj"), dir / "cornell-box.obj");
  std::string mtl = read_text(project_scene("cornell-box.mtl"));
  const std::string old_red = "Kd 0.63 0.065 0.05";
  const std::size_t at = mtl.find(old_red);
  EXPECT_NE(at, std::string::npos);
  mtl.replace(at, old_red.size(), "Kd " + red);
  scene::testing::write_file(dir, "cornell-box.mtl", mtl);
  return dir / "cornell-box.obj";
}

double total_red(const std::filesystem::path& out) {
  double sum = 0;
  for (const glm::dvec3& b : radiosity_of(out)) sum += b.x;
  return sum;
}

TEST(Bake, WritesTheTablesAndMatchesTheInProcessFirmwareBitForBit) {
  const auto dir = fresh_temp_dir();
  const BakeOptions o = small_bake(dir / "out", dir / "cache");
  const BakeResult r = Baker().bake(o);
  EXPECT_EQ(r.report.stages.ran(),
            (std::vector<std::string>{"load", "mesh", "capacity", "form_factors", "quantise", "solve", "display"}));
  // The solve's link, measured and projected over a board's USB from its own bytes and requests.
  const LinkReport& link = r.report.link;
  EXPECT_GT(link.requests, 2u);  // at least the scene, a solve and the result
  EXPECT_LE(link.requests, link.frames_sent);
  EXPECT_GT(link.seconds, 0.0);
  EXPECT_DOUBLE_EQ(link.projected.hid_seconds, project_link(link.bytes_sent + link.bytes_received, link.requests).hid_seconds);

  // The same inputs solved by the firmware core in this process: the emulator runs the same code.
  const scene::LoadResult loaded = scene::load_scene(o.scene);
  const scene::PatchMesh mesh = scene::mesh_scene(loaded.scene, {*o.patch_size});
  FormFactorMethod m = preset(Quality::normal).form_factors;
  m.samples = *o.ff_samples;
  const FormFactorScene ff_scene = form_factor_scene(mesh);
  const FormFactorMatrix f = compute_form_factors(ff_scene, m);
  const std::vector<int> all = cull_unseen_patches(ff_scene, f).kept;
  RadiosityProblem problem = solve_problem(loaded.scene, mesh, f, all);
  normalise_rows(problem);  // as the quantise stage does: rows above 1 scaled to 1
  FixedSolveOptions fo;
  fo.tolerance = preset(Quality::normal).tolerance;
  fo.lookahead = true;
  const FixedSolveResult expected = solve_fixed(quantise(problem, {16, kRadiosityBoundBitsMax}), fo);
  const std::vector<glm::dvec3> want = patch_radiosity(loaded.scene, mesh, all, 3, expected.radiosity);

  const std::vector<glm::dvec3> got = radiosity_of(o.out);
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t k = 0; k < want.size(); ++k) EXPECT_EQ(got[k], want[k]) << "patch " << k;
  EXPECT_EQ(r.report.solve.shots, expected.report.shots);

  // patches.csv: the header the issue names, one row per patch, the light's emission on its rows.
  std::ifstream csv(o.out / "patches.csv");
  std::string header, line;
  std::getline(csv, header);
  EXPECT_EQ(header,
            "id,surface,area,cx,cy,cz,nx,ny,nz,emission_r,emission_g,emission_b,reflectance_r,reflectance_g,reflectance_b,"
            "radiosity_r,radiosity_g,radiosity_b,surface_name");
  std::size_t rows = 0, lit_rows = 0;
  while (std::getline(csv, line)) {
    ++rows;
    if (line.find(",17,12,4,") != std::string::npos) ++lit_rows;
  }
  EXPECT_EQ(rows, mesh.patches.size());
  EXPECT_GT(lit_rows, 0u);

  // report.json is the report, and reads back (as the bench reads it) to the same report.
  std::ifstream report_file(o.out / "report.json");
  ASSERT_TRUE(report_file.good());
  const nlohmann::json written = nlohmann::json::parse(report_file);
  EXPECT_EQ(written, r.report.to_json());
  EXPECT_EQ(BakeReport::from_json(written).to_json(), written);
}

TEST(Bake, AViewChangeRunsOnlyTheDisplay) {
  const auto dir = fresh_temp_dir();
  BakeOptions o = small_bake(dir / "out", dir / "cache");
  const BakeResult solved = Baker().bake(o);
  const std::vector<glm::dvec3> first = radiosity_of(o.out);
  o.camera = "278,273,-800,278,273,0,0,1,0,39";
  const BakeResult r = Baker().bake(o);
  EXPECT_EQ(r.report.stages.ran(), (std::vector<std::string>{"load", "mesh", "display"}));
  EXPECT_EQ(r.report.stages.reused(), (std::vector<std::string>{"capacity", "form_factors", "quantise", "solve"}));
  EXPECT_EQ(radiosity_of(o.out), first);
  EXPECT_EQ(r.report.solve.shots, solved.report.solve.shots);  // carried over from the bake that solved
  EXPECT_EQ(r.report.to_json()["solve"], solved.report.to_json()["solve"]);
}

// A state whose report lacks a section of the solve (an older radbake's) cannot give a typed
// report of that solve: the solve runs again, from the cached form factors.
TEST(Bake, AnEarlierReportWithoutASolveSectionSolvesAgain) {
  const auto dir = fresh_temp_dir();
  const BakeOptions o = small_bake(dir / "out", dir / "cache");
  const BakeResult first = Baker().bake(o);
  nlohmann::json state = nlohmann::json::parse(read_text(bake_state_path(o.out)));
  state["report"].erase("link");
  scene::testing::write_file(o.out / ".radbake", "state.json", state.dump());
  const BakeResult again = Baker().bake(o);
  EXPECT_EQ(again.report.stages.ran(), (std::vector<std::string>{"load", "mesh", "capacity", "quantise", "solve", "display"}));
  EXPECT_EQ(again.report.form_factors.cache, CacheOutcome::hit);
  EXPECT_EQ(again.report.solve.shots, first.report.solve.shots);
}

TEST(Bake, AMaterialChangeSolvesAgainWithTheCachedFormFactors) {
  const auto dir = fresh_temp_dir();
  BakeOptions o = small_bake(dir / "out", dir / "cache");
  o.scene = cornell_with_red(dir / "scene", "0.63 0.065 0.05");
  const BakeResult first = Baker().bake(o);
  const double red_before = total_red(o.out);
  cornell_with_red(dir / "scene", "0.2 0.065 0.05");
  const BakeResult second = Baker().bake(o);
  EXPECT_EQ(second.report.stages.ran(), (std::vector<std::string>{"load", "mesh", "capacity", "quantise", "solve", "display"}));
  EXPECT_EQ(second.report.form_factors.cache, CacheOutcome::hit);
  EXPECT_EQ(second.report.form_factors.key, first.report.form_factors.key);
  EXPECT_LT(total_red(o.out), red_before);  // a darker red wall reflects less red
}

TEST(Bake, AGeometryChangeRunsEverything) {
  const auto dir = fresh_temp_dir();
  BakeOptions o = small_bake(dir / "out", dir / "cache");
  Baker().bake(o);
  o.patch_size = 180;
  const BakeResult r = Baker().bake(o);
  EXPECT_EQ(r.report.stages.ran(),
            (std::vector<std::string>{"load", "mesh", "capacity", "form_factors", "quantise", "solve", "display"}));
  EXPECT_EQ(r.report.form_factors.cache, CacheOutcome::miss);
}

TEST(Bake, AKeptBakerChangesMaterialsOnAResidentTargetWithoutResendingFormFactors) {
  const auto dir = fresh_temp_dir();
  BakeOptions o = small_bake(dir / "out", dir / "cache");
  o.scene = cornell_with_red(dir / "scene", "0.63 0.065 0.05");
  o.mode = TargetMode::resident;
  Baker baker;
  const BakeResult first = baker.bake(o);
  ASSERT_EQ(first.report.target.mode, "resident");
  cornell_with_red(dir / "scene", "0.2 0.065 0.05");
  const BakeResult second = baker.bake(o);
  EXPECT_FALSE(second.report.target.form_factors_resent);
  // The second upload sent no column, only new patches (materials).
  EXPECT_GT(first.report.link.bytes_sent_by_request.count("column"), 0u);
  EXPECT_EQ(second.report.link.bytes_sent_by_request.count("column"), 0u);
  EXPECT_GT(second.report.link.bytes_sent_by_request.count("patches"), 0u);
  // Keyed by the requests' names as report.json has always spelled them.
  const std::set<std::string> request_keys{"hello", "begin_scene", "patches", "column", "solve", "status", "read_result"};
  for (const auto& [key, bytes] : first.report.link.bytes_sent_by_request) EXPECT_TRUE(request_keys.contains(key)) << key;
  EXPECT_TRUE(first.report.link.bytes_sent_by_request.contains("begin_scene"));
  // And the answer is the one a fresh target, sent everything, gives.
  o.out = dir / "fresh";
  Baker().bake(o);
  EXPECT_EQ(radiosity_of(dir / "out"), radiosity_of(dir / "fresh"));
}

TEST(Bake, AFailedBakeLeavesTheEarlierResultAsItWas) {
  const auto dir = fresh_temp_dir();
  BakeOptions o = small_bake(dir / "out", dir / "cache");
  Baker().bake(o);
  const std::string report = read_text(o.out / "report.json"), table = read_text(o.out / "patches.csv");
  o.patch_size = 180;            // new geometry: everything would run...
  o.target = "tcp:127.0.0.1:1";  // ...but the target is not there
  EXPECT_THROW(Baker().bake(o), std::exception);
  EXPECT_EQ(read_text(o.out / "report.json"), report);
  EXPECT_EQ(read_text(o.out / "patches.csv"), table);
  for (const auto& e : std::filesystem::directory_iterator(dir))  // no staging folder left behind
    EXPECT_EQ(e.path().filename().string().find(".out.staging-"), std::string::npos) << e.path();
}

// `--out renders/room1` with no renders/ yet: made, as `mkdir -p` would.
TEST(Bake, MakesTheMissingFoldersAboveItsOutput) {
  const auto dir = fresh_temp_dir();
  const BakeOptions o = small_bake(dir / "renders" / "scenes" / "room1", dir / "cache");
  Baker().bake(o);
  EXPECT_TRUE(std::filesystem::is_regular_file(o.out / "report.json"));
  EXPECT_TRUE(std::filesystem::is_regular_file(o.out / "view.png"));
}

// A bake that fails after it made its output's parents takes them away again: nothing is left.
TEST(Bake, AFailedBakeRemovesTheFoldersItMade) {
  const auto dir = fresh_temp_dir();
  BakeOptions o = small_bake(dir / "renders" / "scenes" / "room1", dir / "cache");
  o.target = "tcp:127.0.0.1:1";  // the folders are made before the target is reached, which fails
  EXPECT_THROW(Baker().bake(o), std::exception);
  EXPECT_FALSE(std::filesystem::exists(dir / "renders"));
}

TEST(Bake, BadInputIsRefusedWithItsName) {
  const auto dir = fresh_temp_dir();
  BakeOptions o = small_bake(dir / "out", dir / "cache");
  o.scene = dir / "missing.obj";
  try {
    Baker().bake(o);
    ADD_FAILURE() << "a missing scene was baked";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("missing.obj"), std::string::npos) << e.what();
  }
  o = small_bake(dir / "file" / "out", dir / "cache");  // the parent is a file, not a folder
  scene::testing::write_file(dir, "file", "x");
  try {
    Baker().bake(o);
    ADD_FAILURE() << "an output under a file was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot make folder " + (dir / "file").string()), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("a file is in its place"), std::string::npos) << e.what();
  }
  o = small_bake(dir / "out", dir / "cache");
  o.target = "bluetooth:7";
  EXPECT_THROW(Baker().bake(o), std::invalid_argument);
  EXPECT_THROW(parse_quality("ultra"), std::invalid_argument);
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));  // nothing was created by the failures
}

// Floor patches wholly under the blocks see nothing: they leave the solve, the report names where
// they were, and their radiosity is their emission (0), not a solved value.
TEST(Bake, PatchesUnderTheBlocksAreCulledAndDark) {
  const auto dir = fresh_temp_dir();
  BakeOptions o = small_bake(dir / "out", dir / "cache");
  o.patch_size = 55;
  const BakeResult r = Baker().bake(o);
  ASSERT_TRUE(r.report.scene.culled.has_value());
  const CullReport& culled = *r.report.scene.culled;
  ASSERT_GT(culled.patches, 0u);
  EXPECT_EQ(r.report.scene.patches_solved + culled.patches, r.report.scene.patches);
  bool floor = false;
  for (const CulledSurfaceReport& s : culled.by_surface) floor = floor || s.name.find("floor") != std::string::npos;
  EXPECT_TRUE(floor) << nlohmann::json(culled).dump();
  std::size_t dark = 0;
  for (const glm::dvec3& b : radiosity_of(o.out)) dark += b == glm::dvec3(0.0);
  EXPECT_GE(dark, culled.patches);
}

// The real Cortex-M3 image under QEMU bakes what the emulator board with the same memory bakes, to
// the bit (scripts/test builds the images first; elsewhere the test says why it cannot run).
TEST(Bake, OnTheQemuCortexM3ImageMatchesTheEmulatorBitForBit) {
  if (!std::filesystem::exists(qemu_image_path(*find_qemu_board("m3"))))
    RADBAKE_SKIP_FOR_MISSING_TOOL("no Cortex-M3 image at " + qemu_image_path(*find_qemu_board("m3")) +
                                  " (cmake --preset qemu-m3 && cmake --build build/qemu-m3)");
  const auto dir = fresh_temp_dir();
  BakeOptions o = small_bake(dir / "qemu", dir / "cache");
  o.patch_size = 180;  // 92 patches: resident in the M3's 56 KiB arena
  o.target = "qemu:m3";
  const BakeResult on_qemu = Baker().bake(o);
  EXPECT_EQ(on_qemu.report.target.mode, "resident");
  o.out = dir / "emulator";
  o.target = "emulator";
  o.emulator_args = {"--profile", "64k"};
  Baker().bake(o);
  EXPECT_EQ(radiosity_of(dir / "qemu"), radiosity_of(dir / "emulator"));
}

// The Cortex-M0 image (16 KiB: streaming, one column over the UART per shot) bakes what the
// emulator's 16 KiB profile bakes, to the bit.
TEST(Bake, OnTheQemuCortexM0ImageStreamsAndMatchesTheEmulatorBitForBit) {
  if (!std::filesystem::exists(qemu_image_path(*find_qemu_board("microbit"))))
    RADBAKE_SKIP_FOR_MISSING_TOOL("no Cortex-M0 image at " + qemu_image_path(*find_qemu_board("microbit")) +
                                  " (cmake --preset qemu-microbit && cmake --build build/qemu-microbit)");
  const auto dir = fresh_temp_dir();
  BakeOptions o = small_bake(dir / "qemu", dir / "cache");
  o.patch_size = 180;  // 92 patches: too many for 12 KiB resident; every shot streams a column over the UART
  o.tolerance = 1e-2;  // a few hundred shots, each a round trip at UART speed
  o.target = "qemu:microbit";
  const BakeResult on_qemu = Baker().bake(o);
  EXPECT_EQ(on_qemu.report.target.mode, "streaming");
  o.out = dir / "emulator";
  o.target = "emulator";
  o.emulator_args = {"--profile", "16k"};
  const BakeResult on_emulator = Baker().bake(o);
  EXPECT_EQ(on_emulator.report.target.mode, "streaming");
  EXPECT_EQ(radiosity_of(dir / "qemu"), radiosity_of(dir / "emulator"));
}

}  // namespace
}  // namespace radbake::bake
