#include "texture_files.h"

#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <stdexcept>

#include <stb_image_write.h>

#include "test_support.h"

namespace radbake::scene::testing {

double srgb_decoded(std::uint8_t value) {
  const double c = value / 255.0;
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

glm::dvec3 linear(const Rgb8& c) { return {srgb_decoded(c[0]), srgb_decoded(c[1]), srgb_decoded(c[2])}; }

void write_halves_png(const std::filesystem::path& file, int width, int height, const Rgb8& left, const Rgb8& right) {
  std::filesystem::create_directories(file.parent_path());
  std::vector<std::uint8_t> pixels;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const Rgb8& c = 2 * x < width ? left : right;
      pixels.insert(pixels.end(), c.begin(), c.end());
    }
  if (stbi_write_png(file.c_str(), width, height, 3, pixels.data(), width * 3) == 0)
    throw std::runtime_error("cannot write " + file.string());
}

namespace {

// The floor's corners, counter-clockwise seen from +y.
constexpr std::array<std::array<double, 2>, 4> kCorners{{{0, 0}, {0, 4}, {4, 4}, {4, 0}}};  // (x, z)

double u_of(double x, const FloorMapping& m) { return (x + m.u_offset) / m.u_span; }

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", v);
  return text;
}

}  // namespace

std::filesystem::path write_floor_obj(const std::filesystem::path& dir, const FloorMapping& m, const std::string& extra,
                                      const std::string& extra_mtl) {
  std::string obj = "mtllib floor.mtl\no floor\nusemtl rug\n";
  for (const auto& c : kCorners) obj += "v " + number(c[0]) + " 0 " + number(c[1]) + "\n";
  // OBJ's v runs up the image; the texture's rows are alike, so only u matters.
  for (const auto& c : kCorners) obj += "vt " + number(u_of(c[0], m)) + " " + number(c[1] / 4) + "\n";
  obj += "f 1/1 2/2 3/3 4/4\n" + extra;
  write_file(dir, "floor.obj", obj);
  write_file(dir, "floor.mtl",
             "newmtl rug\nKd " + number(m.factor.x) + " " + number(m.factor.y) + " " + number(m.factor.z) + "\nmap_Kd " +
                 m.texture + "\n" + extra_mtl);
  return dir / "floor.obj";
}

std::filesystem::path write_floor_gltf(const std::filesystem::path& dir, const FloorMapping& m) {
  std::vector<float> data;
  for (const auto& c : kCorners) data.insert(data.end(), {static_cast<float>(c[0]), 0.0F, static_cast<float>(c[1])});
  for (std::size_t k = 0; k < kCorners.size(); ++k) data.insert(data.end(), {0.0F, 0.5F});  // TEXCOORD_0: red
  for (const auto& c : kCorners) data.insert(data.end(), {static_cast<float>(u_of(c[0], m)), static_cast<float>(c[1] / 4)});
  const std::uint16_t indices[6] = {0, 1, 2, 0, 2, 3};
  std::string image_bytes;
  if (m.embed) {
    std::ifstream png(dir / m.texture, std::ios::binary);
    image_bytes.assign(std::istreambuf_iterator<char>(png), std::istreambuf_iterator<char>());
  }
  std::ofstream bin(dir / "floor.bin", std::ios::binary);
  bin.write(reinterpret_cast<const char*>(data.data()), static_cast<std::streamsize>(data.size() * sizeof(float)));
  bin.write(reinterpret_cast<const char*>(indices), sizeof indices);
  bin.write(image_bytes.data(), static_cast<std::streamsize>(image_bytes.size()));
  bin.close();
  const std::string image = m.embed ? R"({"bufferView": 2, "mimeType": "image/png"})" : R"({"uri": ")" + m.texture + R"("})";
  const std::string image_view = m.embed ? R"(, {"buffer": 0, "byteOffset": 124, "byteLength": )" +
                                               std::to_string(image_bytes.size()) + "}"
                                         : "";
  // 48 bytes of positions, 32 of each coordinate set, 12 of indices, then the image when embedded.
  const std::string gltf = R"({
  "asset": {"version": "2.0"},
  "scene": 0, "scenes": [{"nodes": [0]}],
  "nodes": [{"name": "floor", "mesh": 0}],
  "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "TEXCOORD_0": 1, "TEXCOORD_1": 2}, "indices": 3, "material": 0}]}],
  "materials": [{"name": "rug", "pbrMetallicRoughness": {"baseColorFactor": [)" +
                           number(m.factor.x) + ", " + number(m.factor.y) + ", " + number(m.factor.z) +
                           R"(, 1], "baseColorTexture": {"index": 0, "texCoord": 1}}}],
  "textures": [{"source": 0, "sampler": 0}],
  "samplers": [{"wrapS": 10497, "wrapT": 10497}],
  "images": [)" + image + R"(],
  "buffers": [{"uri": "floor.bin", "byteLength": )" +
                           std::to_string(124 + image_bytes.size()) + R"(}],
  "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 112}, {"buffer": 0, "byteOffset": 112, "byteLength": 12})" +
                           image_view + R"(],
  "accessors": [
    {"bufferView": 0, "byteOffset": 0, "componentType": 5126, "count": 4, "type": "VEC3", "min": [0, 0, 0], "max": [4, 0, 4]},
    {"bufferView": 0, "byteOffset": 48, "componentType": 5126, "count": 4, "type": "VEC2"},
    {"bufferView": 0, "byteOffset": 80, "componentType": 5126, "count": 4, "type": "VEC2"},
    {"bufferView": 1, "byteOffset": 0, "componentType": 5123, "count": 6, "type": "SCALAR"}
  ]
})";
  write_file(dir, "floor.gltf", gltf);
  return dir / "floor.gltf";
}

}  // namespace radbake::scene::testing
