#include "scene/load_scene.h"

#include <algorithm>
#include <cctype>
#include <system_error>

#include "scene/build_scene.h"
#include "scene/gltf_loader.h"
#include "scene/obj_loader.h"
#include "scene/side_files.h"

namespace radbake::scene {

namespace {

// `file` names the scene in messages; its extension picks the format.
LoadResult load(const std::filesystem::path& file, const std::string& bytes, const SideFiles& side, const LoadOptions& options) {
  std::string extension = file.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  LoadResult result;
  RawScene raw;
  if (extension == ".obj") {
    raw = load_obj(file.string(), bytes, side, result.warnings);
  } else if (extension == ".gltf" || extension == ".glb") {
    raw = load_gltf(file.string(), bytes, side, result.warnings);
  } else {
    throw SceneError(file.string(), 0, "unknown scene format '" + extension + "' (OBJ, glTF and GLB are read)");
  }
  result.scene = build_scene(std::move(raw), options, result.warnings);
  return result;
}

}  // namespace

LoadResult load_scene(const std::filesystem::path& path, const LoadOptions& options) {
  const std::string file = path.string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw SceneError(file, 0, "no such file");
  const std::optional<std::string> bytes = read_whole_file(path);
  if (!bytes) throw SceneError(file, 0, "cannot be read");
  return load(path, *bytes, SideFiles(path.parent_path()), options);
}

LoadResult load_scene(const InMemoryScene& file, const LoadOptions& options) {
  return load(file.name, file.bytes, SideFiles(file.beside), options);
}

}  // namespace radbake::scene
