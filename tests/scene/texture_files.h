// Textured scene files written by the tests, built to look like an exporter's: a PNG half red and
// half blue (left and right halves), and a 4 × 4 floor (x and z in [0, 4], facing +y) mapped onto
// it, as an OBJ with its MTL and as a glTF with a .bin buffer. The texture is read in the scene's
// convention: u along x, u = (x + u_offset) / u_span.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

namespace radbake::scene::testing {

using Rgb8 = std::array<std::uint8_t, 3>;
inline constexpr Rgb8 kRed{200, 30, 20};
inline constexpr Rgb8 kBlue{20, 40, 210};

// The sRGB transfer function, written out here so the tests check the decoder against the standard.
double srgb_decoded(std::uint8_t value);
glm::dvec3 linear(const Rgb8& c);

// A width × height PNG whose left half is `left`, right half `right` (stb_image_write), its folder
// made if missing.
void write_halves_png(const std::filesystem::path& file, int width, int height, const Rgb8& left, const Rgb8& right);

struct FloorMapping {
  double u_offset = 0.0;  // u = (x + u_offset) / u_span
  double u_span = 4.0;
  glm::dvec3 factor{0.9, 0.8, 0.7};   // Kd, or the base colour factor
  std::string texture = "floor.png";  // as the material names it
  bool embed = false;                 // glTF: the image's bytes (dir/texture) in the .bin, by a buffer view
};

// dir/floor.obj and dir/floor.mtl (material 'rug', map_Kd `texture`); `extra` is appended to the OBJ
// (more objects, with their own materials appended to the MTL through `extra_mtl`).
std::filesystem::path write_floor_obj(const std::filesystem::path& dir, const FloorMapping& mapping,
                                      const std::string& extra = "", const std::string& extra_mtl = "");
// dir/floor.gltf and dir/floor.bin: TEXCOORD_0 all at u = 0 (red) and TEXCOORD_1 the mapping, the base
// colour texture reading set 1 (material 'rug', image URI `texture`).
std::filesystem::path write_floor_gltf(const std::filesystem::path& dir, const FloorMapping& mapping);

}  // namespace radbake::scene::testing
