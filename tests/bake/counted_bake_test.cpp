// `radbake bake --count-instructions` on the Cortex-M images under QEMU: the instructions the report
// says the solve ran, against what a shot costs by the firmware benchmarks' figures
// (docs/firmware-benchmarks.md: per receiver-channel update on the ideal path, plus a fixed cost
// per shot); a counted solve that is the uncounted one to the bit; and targets that cannot count
// refusing by name before anything runs. Skipped, saying why, without QEMU or an image.
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>

#include <gtest/gtest.h>

#include "bake/bake_state.h"
#include "bake/baker.h"
#include "target/qemu_target.h"
#include "bake_folder.h"
#include "support/missing_tool.h"
#include "test_support.h"

namespace radbake::bake {
namespace {

using scene::testing::fresh_temp_dir;
using scene::testing::project_scene;
using testing::radiosity_of;

// Why this machine cannot run the board's image, or empty.
std::string missing(const char* board) {
  const QemuBoard* b = find_qemu_board(board);
  if (::access(qemu_image_path(*b).c_str(), R_OK) != 0)
    return "no image at " + qemu_image_path(*b) + " (cmake --preset " + b->folder + " && cmake --build --preset " + b->folder +
           ")";
  if (std::system("qemu-system-arm --version >/dev/null 2>&1") != 0) return "qemu-system-arm is not installed";
  return "";
}

#define SKIP_WITHOUT(board) RADBAKE_SKIP_FOR_MISSING_TOOL(missing(board))

// A shot's cost on each image, from docs/firmware-benchmarks.md: the instructions of one
// receiver-channel update on the ideal path (the factor non-zero, every channel's update at least
// one LSB: 211 and 658 per receiver of three channels by the hand count; the M0's measured
// difference is 0.3 % above its hand count) and what a shot costs besides its receivers.
struct ShotCost {
  double per_receiver_channel;
  double fixed;
};
const std::map<std::string, ShotCost> kShotCost{{"m3", {70.33, 258}}, {"microbit", {219.93, 575}}};

// An icosahedron split once (80 triangles) on the unit sphere, faces wound inward, every face
// emitting and reflecting: a convex room, so every patch sees every other and only a patch's own
// factor is zero; patches as large as the faces keep one patch to a face.
std::filesystem::path write_sphere_room(const std::filesystem::path& dir) {
  const double t = (1 + std::sqrt(5.0)) / 2;
  std::vector<glm::dvec3> v{{-1, t, 0},  {1, t, 0},  {-1, -t, 0}, {1, -t, 0}, {0, -1, t},  {0, 1, t},
                            {0, -1, -t}, {0, 1, -t}, {t, 0, -1},  {t, 0, 1},  {-t, 0, -1}, {-t, 0, 1}};
  const int faces[20][3] = {{0, 11, 5},  {0, 5, 1},  {0, 1, 7},  {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                            {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
                            {3, 8, 9},   {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  std::map<std::pair<int, int>, int> midpoints;
  const auto mid = [&](int a, int b) {
    const auto key = std::minmax(a, b);
    const auto [at, added] = midpoints.try_emplace(key, static_cast<int>(v.size()));
    if (added) v.push_back((v[a] + v[b]) / 2.0);
    return at->second;
  };
  std::ostringstream obj;
  obj << "mtllib sphere.mtl\no sphere\nusemtl glow\n";
  std::vector<std::array<int, 3>> split;
  for (const auto& f : faces) {
    const int ab = mid(f[0], f[1]), bc = mid(f[1], f[2]), ca = mid(f[2], f[0]);
    split.insert(split.end(), {{f[0], ab, ca}, {f[1], bc, ab}, {f[2], ca, bc}, {ab, bc, ca}});
  }
  obj.precision(17);
  for (const glm::dvec3& p : v) {
    const glm::dvec3 u = p / std::sqrt(p.x * p.x + p.y * p.y + p.z * p.z);
    obj << "v " << u.x << ' ' << u.y << ' ' << u.z << '\n';
  }
  for (const auto& f : split) obj << "f " << f[0] + 1 << ' ' << f[2] + 1 << ' ' << f[1] + 1 << '\n';  // reversed: inward
  scene::testing::write_file(dir, "sphere.mtl", "newmtl glow\nKd 0.8 0.7 0.6\nKe 1 1 1\n");
  return scene::testing::write_file(dir, "sphere.obj", obj.str());
}

// The report's "instructions", checked for what every counted bake must say, or null.
nlohmann::json checked_instructions(const BakeResult& r, const std::string& board) {
  // The JSON as report.json holds it: its keys and number types are what the bench reads.
  const nlohmann::json report = r.report.to_json();
  const nlohmann::json& solve = report["solve"];
  if (!solve.contains("instructions")) {
    ADD_FAILURE() << "a counted bake's report has no solve.instructions: " << solve.dump();
    return nullptr;
  }
  const nlohmann::json& n = solve["instructions"];
  std::vector<std::string> keys;
  for (const auto& [key, value] : n.items()) keys.push_back(key);
  EXPECT_EQ(keys, (std::vector<std::string>{"method", "per_shot_median", "shots_counted", "ticks_per_instruction", "total"}));
  EXPECT_TRUE(n["total"].is_number_unsigned() && n["shots_counted"].is_number_unsigned()) << n.dump();
  EXPECT_EQ(n["shots_counted"].get<std::uint32_t>(), solve["shots"].get<std::uint32_t>());
  // What the bench reads: DIR/report.json says the same, and reads back (BakeReport::from_json) to it.
  std::ifstream file(r.out / "report.json");
  const nlohmann::json written = nlohmann::json::parse(file);
  EXPECT_EQ(written["solve"]["instructions"], n);
  const std::optional<InstructionsReport> read = BakeReport::from_json(written).solve.instructions;
  EXPECT_TRUE(read.has_value() && nlohmann::json(*read) == n);
  EXPECT_EQ(n["method"], "QEMU -icount shift=8, SysTick");
  // SysTick at the board's core clock: 12.8 ticks an instruction on the M3, 4.096 on the M0.
  const double ratio = ticks_per_instruction(*find_qemu_board(board), 8);
  EXPECT_NEAR(n["ticks_per_instruction"].get<double>(), ratio, 1e-4 * ratio);
  return n;
}

// A sphere room of N patches, three channels: each shot updates N − 1 receivers on the ideal path
// and the shooter itself with a zero factor, so its cost lies between the fixed cost plus N − 1
// ideal receivers and the fixed cost plus N — derived from N and the channels, not measured here.
void expect_sphere_shots_cost_the_inner_loop(const char* board) {
  const auto dir = fresh_temp_dir();
  // The counts go to a file in the temp directory: one of the test's own, to see it removed.
  const std::filesystem::path tmp = dir / "tmp";
  std::filesystem::create_directories(tmp);
  const char* was = std::getenv("TMPDIR");
  const std::string restore = was ? was : "";
  ::setenv("TMPDIR", tmp.c_str(), 1);
  BakeOptions o;
  o.scene = write_sphere_room(dir);
  o.units = "m";
  o.out = dir / "out";
  o.cache_dir = dir / "cache";
  o.patch_size = 1;  // above every face's edge (0.618): one patch a face
  o.max_shots = 100;
  o.target = std::string("qemu:") + board;
  o.count_instructions = true;
  const BakeResult r = Baker().bake(o);
  if (was) ::setenv("TMPDIR", restore.c_str(), 1);
  else ::unsetenv("TMPDIR");
  EXPECT_TRUE(std::filesystem::is_empty(tmp)) << "the counts file was left in " << tmp;

  const double n = static_cast<double>(r.report.scene.patches_solved);
  const double channels = r.report.scene.channels;
  ASSERT_EQ(n, 80);
  ASSERT_EQ(channels, 3);
  // The premise: only the diagonal is zero, one factor in N.
  EXPECT_DOUBLE_EQ(r.report.quantisation.zero_fraction, 1 / n);
  EXPECT_EQ(r.report.solve.saturations, 0u);
  EXPECT_EQ(r.report.solve.shots, 100u);
  const nlohmann::json counted = checked_instructions(r, board);
  ASSERT_FALSE(counted.is_null());
  const ShotCost cost = kShotCost.at(board);
  const double low = cost.fixed + cost.per_receiver_channel * (n - 1) * channels;
  const double high = cost.fixed + cost.per_receiver_channel * n * channels;
  const double median = counted["per_shot_median"].get<double>();
  EXPECT_GE(median, low) << board;
  EXPECT_LE(median, high) << board;
  const double mean = counted["total"].get<double>() / counted["shots_counted"].get<double>();
  EXPECT_GE(mean, low) << board;
  EXPECT_LE(mean, high) << board;
}

TEST(CountedBake, ASphereRoomsShotsOnTheCortexM3CostTheInnerLoopOnEveryOtherPatch) {
  SKIP_WITHOUT("m3");
  expect_sphere_shots_cost_the_inner_loop("m3");
}

TEST(CountedBake, ASphereRoomsShotsOnTheCortexM0CostTheInnerLoopOnEveryOtherPatch) {
  SKIP_WITHOUT("microbit");
  expect_sphere_shots_cost_the_inner_loop("microbit");
}

// The Cornell box, counted after an uncounted bake into the same folder: counting is part of what
// the solve is (the stage rule solves again), the radiosity is the uncounted one to the bit, and a
// shot costs between every receiver on the cheapest path and every one on the ideal path.
TEST(CountedBake, TheCornellBoxCountedSolvesAsUncountedWithinTheInnerLoopsBounds) {
  SKIP_WITHOUT("m3");
  const auto dir = fresh_temp_dir();
  BakeOptions o;
  o.scene = project_scene("cornell-box.obj");
  o.out = dir / "out";
  o.cache_dir = dir / "cache";
  o.patch_size = 200;  // 82 patches: resident in the M3's arena
  o.ff_samples = 4;
  o.target = "qemu:m3";
  Baker baker;
  const BakeResult uncounted = baker.bake(o);
  EXPECT_FALSE(uncounted.report.solve.instructions.has_value());
  const std::vector<glm::dvec3> uncounted_radiosity = radiosity_of(o.out);

  o.count_instructions = true;
  const BakeResult counted = baker.bake(o);
  const std::vector<std::string> ran = counted.report.stages.ran();
  EXPECT_NE(std::find(ran.begin(), ran.end(), "solve"), ran.end()) << "a counted bake reused an uncounted solve";
  EXPECT_EQ(radiosity_of(o.out), uncounted_radiosity);
  EXPECT_EQ(counted.report.solve.shots, uncounted.report.solve.shots);
  const nlohmann::json n = checked_instructions(counted, "m3");
  ASSERT_FALSE(n.is_null());

  // The cheapest path a receiver takes is a zero factor's on the scheduled shooter: its set-up, the
  // carry sum times area and the power, no best choice: 68 instructions, hand-counted as
  // docs/firmware-benchmarks.md counts the ideal path, on the same build of solver_shoot (0x510
  // bytes): 1b1a–1b22, 1d9a–1dc6, 1dce–1e22, 1e32–1e44, 1e5e–1e6a. The dearest is the ideal path.
  const double receivers = static_cast<double>(counted.report.scene.patches_solved);
  // 95 (82 unsplit): the floor is split along the blocks' footprints, only as far as each side
  // runs (scene/contact_lines.h; 117 with whole-line cuts).
  ASSERT_EQ(receivers, 95);
  const ShotCost cost = kShotCost.at("m3");
  const double median = n["per_shot_median"].get<double>();
  EXPECT_GE(median, cost.fixed + 68 * receivers);
  EXPECT_LE(median, cost.fixed + cost.per_receiver_channel * 3 * receivers);
  EXPECT_GT(n["total"].get<double>(), n["shots_counted"].get<double>() * (cost.fixed + 68 * receivers));
  EXPECT_LT(n["total"].get<double>(),
            n["shots_counted"].get<double>() * (cost.fixed + cost.per_receiver_channel * 3 * receivers));

  // A kept Baker started another QEMU for the counted bake; an uncounted bake after it solves
  // again, and says nothing of instructions.
  o.count_instructions = false;
  const BakeResult again = baker.bake(o);
  EXPECT_FALSE(again.report.solve.instructions.has_value());
  EXPECT_EQ(radiosity_of(o.out), uncounted_radiosity);
}

// The emulator and devices cannot count: refused with the flag's and the target's names, before
// the scene is read or the folder made.
TEST(CountedBake, TargetsThatCannotCountAreRefusedByName) {
  const auto dir = fresh_temp_dir();
  for (const std::string target : {"emulator", "tcp:127.0.0.1:9", "serial:/dev/null"}) {
    BakeOptions o;
    o.scene = dir / "no-such-scene.obj";  // never read: the refusal comes first
    o.out = dir / "out";
    o.target = target;
    o.count_instructions = true;
    try {
      Baker().bake(o);
      ADD_FAILURE() << target << ": counting was not refused";
    } catch (const std::invalid_argument& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("--count-instructions needs a qemu: target (qemu:m3 or qemu:microbit)"), std::string::npos) << what;
      EXPECT_NE(what.find("--target '" + target + "'"), std::string::npos) << what;
      EXPECT_NE(what.find("cannot count instructions"), std::string::npos) << what;
    }
    EXPECT_FALSE(std::filesystem::exists(o.out)) << target;
  }
}

}  // namespace
}  // namespace radbake::bake
