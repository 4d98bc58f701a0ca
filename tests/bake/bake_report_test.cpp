// report.json read back (BakeReport::from_json, what the bench reads its points' bakes with): every
// section by the keys its to_json writes (a report read and written again is the same JSON), and a
// key that is missing or wrong named in the error.
#include "bake/bake_report.h"

#include <string>

#include <gtest/gtest.h>

namespace radbake::bake {
namespace {

// A report.json with every field set, none to its default, and the optional parts present.
const char* const kFullReport = R"({
  "scene": {
    "file": "room.obj", "units": {"metres_per_unit": 0.001, "source": "option"},
    "surfaces": 9, "occluder_surfaces": 1, "occluder_faces": 12, "patch_size": 70.5, "contact_grading": 0.25, "patches": 534, "channels": 3,
    "warnings": ["room.obj:4: a warning"], "reflectance_ceiling": 0.98,
    "surfaces_dropped": [{"surface": "glass", "reason": "neither reflects nor emits: blocks light only, not solved"}],
    "patches_solved": 526,
    "textures": [{"material": "rug", "texture": "rug.png", "width": 64, "height": 32, "patches": 16,
                  "factor": [1.0, 0.9, 0.8], "texel_mean": [0.5, 0.25, 0.125], "mean_reflectance": [0.5, 0.225, 0.1],
                  "patches_at_ceiling": 1}],
    "culled": {"patches": 8, "area": 0.25, "reason": "see no other patch: nothing can light them and nothing sees them",
               "by_surface": [{"surface": "floor", "index": 2, "patches": 8, "area": 0.25}], "column_flux": 0.0625}
  },
  "surfaces": [{"index": 2, "name": "floor", "material": "grey", "area": 4.5, "elements": 64, "culled": 8, "dropped": false},
               {"index": 3, "name": "glass", "material": "clear", "area": 0.5, "elements": 0, "culled": 0, "dropped": true}],
  "quality": "normal",
  "form_factors": {
    "method": "high", "parameters": "high samples=4", "key": "0123456789abcdef", "cache": "miss", "rays": 1000, "pairs": 200,
    "row_sum": {"min": 0.5, "mean": 0.75, "max": 1.0}, "max_reciprocity_error": 1e-09, "zero_fraction": 0.3,
    "quantisation": {"bits": 16, "max_column_energy_error": 1e-05, "zeroed_form_factors": 17, "zero_fraction": 0.01,
                     "energy_error_fraction": 0.002, "energy_error_abs_fraction": 0.003, "zeroed_energy_fraction": 0.004,
                     "zeroed_emitters": 1, "zeroed_emission_fraction": 0.005, "max_row_sum": 0.99, "max_reflectance_error": 0.006},
    "normalisation": {"rows": 3, "max_row_sum_before": 1.002, "max_row_sum_after": 1.0, "max_excess": 0.002,
                      "removed_energy_fraction": 1e-05, "max_reciprocity_change": 0.002, "warning": "form factors: 3 rows"}
  },
  "target": {"spec": "qemu:m3", "name": "qemu-m3", "firmware": "0.1.0", "build": "89abcdef", "arena_bytes": 40960,
             "max_payload": 512, "mode": "resident", "form_factors_resent": false},
  "solve": {"shots": 412, "stop": "converged", "tolerance": 0.0001, "unshot_fraction": 9e-05, "lost_energy_fraction": 1e-07,
            "saturations": 2,
            "instructions": {"total": 98765432, "per_shot_median": 2345.5, "shots_counted": 412, "ticks_per_instruction": 12.8,
                             "method": "QEMU -icount shift=8, SysTick"}},
  "link": {"bytes_sent": 5000, "bytes_sent_by_request": {"column": 4000, "hello": 16}, "bytes_received": 900,
           "frames_sent": 40, "frames_received": 41, "retransmits": 1, "timeouts": 1, "window": 8, "most_in_flight": 2,
           "requests": 39, "round_trips": 21.5,
           "seconds": 0.25, "projected": {"usb_bulk_seconds": 0.043, "hid_seconds": 0.17}},
  "display": {
    "files": ["lightmap.png", "view.png"],
    "tone_map": {"exposure": 1.5, "curve": "clamp", "text": "exposure 1.5, clamp"},
    "camera": {"source": "option", "value": "278,273,-800,278,273,0,0,1,0,39"},
    "view": {"width": 768, "height": 640},
    "lightmap": {"uv": "atlas", "uv_source": "generated: charts of surfaces of one material whose normals stay within 30° of the chart's mean",
                 "pages": [{"png": "lightmap-0.png", "exr": "lightmap-0.exr", "width": 512, "height": 256, "charts": 7},
                           {"png": "lightmap-1.png", "exr": "lightmap-1.exr", "width": 128, "height": 64, "charts": 2}],
                 "charts": 9, "texels_per_unit": 0.05, "texels_per_unit_asked": 0.05,
                 "texels_per_unit_source": "--texels-per-unit", "max_size": 512, "covered_texels": 100000, "texels": 139264,
                 "atlas_use": 0.718, "patches_without_texel": 3,
                 "shading": "smooth (vertex radiosity interpolated in each patch), edges dilated",
                 "uv_in_glb": "TEXCOORD_1 in scene.glb; origin top left, v down"}
  },
  "stages": [{"stage": "load", "ran": true, "seconds": 0.01},
             {"stage": "form_factors", "ran": false, "seconds": 0.0, "note": "from the form-factor cache"}],
  "stages_ran": ["load"], "stages_reused": ["form_factors"]
})";

nlohmann::json full_report() { return nlohmann::json::parse(kFullReport); }

TEST(BakeReport, ReadsBackEverySectionItWrites) {
  const nlohmann::json written = full_report();
  const BakeReport read = BakeReport::from_json(written);
  EXPECT_EQ(read.to_json(), written) << read.to_json().dump(2);
  // Spot checks on the typed side, the fields the bench takes.
  EXPECT_EQ(read.scene.patches, 534u);
  ASSERT_TRUE(read.scene.culled.has_value());
  EXPECT_EQ(read.scene.culled->by_surface.at(0).surface, 2);
  ASSERT_EQ(read.scene.textures.size(), 1u);
  EXPECT_EQ(read.scene.textures[0].mean_reflectance[1], 0.225);
  EXPECT_EQ(read.solve.shots, 412u);
  EXPECT_EQ(read.solve.stop, "converged");
  EXPECT_EQ(read.link.window, 8u);
  EXPECT_EQ(read.link.most_in_flight, 2u);
  EXPECT_EQ(read.link.bytes_sent, 5000u);
  EXPECT_EQ(read.display.camera, "278,273,-800,278,273,0,0,1,0,39");
  EXPECT_EQ(read.display.lightmap["pages"][1]["png"], "lightmap-1.png");
  ASSERT_EQ(read.stages.entries.size(), 2u);
  EXPECT_EQ(read.stages.entries[1].note, "from the form-factor cache");
  EXPECT_EQ(read.stages.reused(), std::vector<std::string>{"form_factors"});
}

TEST(BakeReport, TheOptionalPartsStayAbsent) {
  nlohmann::json r = full_report();
  r["scene"].erase("culled");
  r["scene"].erase("textures");
  r["solve"].erase("instructions");
  const BakeReport read = BakeReport::from_json(r);
  EXPECT_EQ(read.to_json(), r);
  EXPECT_FALSE(read.scene.culled.has_value());
  EXPECT_TRUE(read.scene.textures.empty());
  EXPECT_FALSE(read.solve.instructions.has_value());
}

TEST(BakeReport, TheTargetsInstructionsAreReadBack) {
  const BakeReport read = BakeReport::from_json(full_report());
  ASSERT_TRUE(read.solve.instructions.has_value());
  const InstructionsReport& t = *read.solve.instructions;
  EXPECT_EQ(t.total, 98765432u);
  EXPECT_EQ(t.per_shot_median, 2345.5);
  EXPECT_EQ(t.shots_counted, 412u);
  EXPECT_EQ(t.ticks_per_instruction, 12.8);
  EXPECT_EQ(t.method, "QEMU -icount shift=8, SysTick");
}

// The error's text, or empty when reading succeeded.
std::string read_error(const nlohmann::json& report) {
  try {
    BakeReport::from_json(report);
  } catch (const nlohmann::json::exception& e) {
    return e.what();
  }
  return {};
}

TEST(BakeReport, AMissingKeyIsAnErrorNamingIt) {
  nlohmann::json r = full_report();
  r["solve"]["instructions"].erase("total");
  EXPECT_NE(read_error(r).find("'total'"), std::string::npos) << read_error(r);
  r = full_report();
  r.erase("display");
  EXPECT_NE(read_error(r).find("'display'"), std::string::npos) << read_error(r);
  r = full_report();
  r["surfaces"][0].erase("elements");
  EXPECT_NE(read_error(r).find("'elements'"), std::string::npos) << read_error(r);
  r = full_report();
  r["display"]["camera"].erase("value");
  EXPECT_NE(read_error(r).find("'value'"), std::string::npos) << read_error(r);
}

// A report from another version, not a point without counts: a count that is negative or not a
// number, or a method that is not text, is refused.
TEST(BakeReport, AWrongTypeIsAnError) {
  nlohmann::json r = full_report();
  r["solve"]["instructions"]["total"] = -5;
  EXPECT_NE(read_error(r).find("solve.instructions.total is -5, not a count"), std::string::npos) << read_error(r);
  r = full_report();
  r["solve"]["instructions"]["shots_counted"] = 2.5;
  EXPECT_NE(read_error(r).find("solve.instructions.shots_counted"), std::string::npos) << read_error(r);
  r = full_report();
  r["solve"]["instructions"]["method"] = 3;
  EXPECT_FALSE(read_error(r).empty());
  r = full_report();
  r["scene"]["patches"] = "many";
  EXPECT_FALSE(read_error(r).empty());
}

}  // namespace
}  // namespace radbake::bake
