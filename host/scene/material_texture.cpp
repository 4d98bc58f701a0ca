#include "scene/material_texture.h"

#include <filesystem>
#include <system_error>

namespace radbake::scene {

int load_material_texture(RawScene& raw, const TextureSource& source, Diagnostics& out) {
  // The same image under the same wrap modes is decoded once (a texture shared by materials).
  for (std::size_t t = 0; t < raw.textures.size(); ++t) {
    const Texture& known = raw.textures[t];
    if (source.bytes == nullptr && !source.path.empty() && known.path == source.path && known.wrap_u == source.wrap_u &&
        known.wrap_v == source.wrap_v)
      return static_cast<int>(t);
  }
  std::string why = source.missing;
  std::optional<Texture> texture;
  if (source.bytes != nullptr) {
    texture = decode_texture(source.bytes->data(), source.bytes->size(), &why);
  } else if (!source.path.empty()) {
    raw.inputs.push_back({source.path, "texture of material '" + source.material + "'"});
    std::error_code ec;
    if (!std::filesystem::is_regular_file(source.path, ec)) why = "no such file (" + source.path + ")";
    else texture = read_texture_file(source.path, &why);
    if (!texture && why.find(source.path) == std::string::npos) why += " (" + source.path + ")";
  }
  if (!texture) {
    out.push_back({source.file, source.line, Action::warned,
                   "material '" + source.material + "': texture '" + source.named + "' cannot be read: " + why +
                       "; its reflectance falls back to " + source.fallback});
    return -1;
  }
  texture->path = source.path.empty() ? source.named : source.path;
  texture->wrap_u = source.wrap_u;
  texture->wrap_v = source.wrap_v;
  raw.textures.push_back(std::move(*texture));
  return static_cast<int>(raw.textures.size()) - 1;
}

}  // namespace radbake::scene
