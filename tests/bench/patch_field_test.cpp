#include "bench/patch_field.h"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

namespace radbake::bench {
namespace {

std::filesystem::path write_temp(const std::string& name, const std::string& text) {
  const std::filesystem::path p = std::filesystem::temp_directory_path() / ("radbake-benchsweep-" + name);
  std::ofstream(p) << text;
  return p;
}

const char* const kHeader =
    "id,surface,area,cx,cy,cz,nx,ny,nz,emission_r,emission_g,emission_b,reflectance_r,reflectance_g,reflectance_b,"
    "radiosity_r,radiosity_g,radiosity_b,surface_name\n";

TEST(PatchField, ReadsSurfaceAreaCentroidAndRadiosityFromAPatchTable) {
  // The name, last, may hold commas: the numbers before it are read all the same.
  const auto p = write_temp("ok.csv",
                            std::string(kHeader) + "0,3,2.5,1,2,3,0,0,1,0,0,0,0.5,0.5,0.5,0.25,0.5,0.75,\"wall, north\"\n");
  const PatchField f = read_patch_field(p);
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].surface, 3);
  EXPECT_EQ(f[0].area, 2.5);
  EXPECT_EQ(f[0].centroid, glm::dvec3(1, 2, 3));
  EXPECT_EQ(f[0].radiosity, glm::dvec3(0.25, 0.5, 0.75));
}

TEST(PatchField, NamesTheFileAndLineOfABadRow) {
  const auto p = write_temp("bad.csv",
                            std::string(kHeader) + "0,3,2.5,1,2,3,0,0,1,0,0,0,0.5,0.5,0.5,0.25,0.5,0.75,\"a\"\n0,1,x\n");
  try {
    read_patch_field(p);
    FAIL() << "expected a refusal";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("bad.csv:3: 'x'"), std::string::npos) << e.what();
  }
  EXPECT_THROW(read_patch_field(write_temp("noheader.csv", "1,2,3\n")), std::runtime_error);
  EXPECT_THROW(read_patch_field(write_temp("short.csv", std::string(kHeader) + "0,1,2\n")), std::runtime_error);
}

}  // namespace
}  // namespace radbake::bench
