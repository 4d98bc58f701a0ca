#include "bake/output_inputs.h"

#include <stdexcept>
#include <system_error>

namespace radbake::bake {
namespace {

// `path` with its folders resolved (symbolic links followed, `..` taken out) but not its last
// component: the directory entry that removing a folder above it would delete.
std::filesystem::path entry(const std::filesystem::path& path) {
  std::error_code ec;
  const std::filesystem::path absolute = std::filesystem::absolute(path, ec);
  const std::filesystem::path folder = std::filesystem::weakly_canonical(absolute.parent_path(), ec);
  return ec ? absolute.lexically_normal() : folder / absolute.filename();
}

bool under(const std::filesystem::path& path, const std::filesystem::path& folder) {
  auto p = path.begin();
  for (auto f = folder.begin(); f != folder.end(); ++f, ++p) {
    if (f->empty()) continue;  // a trailing separator
    if (p == path.end() || *p != *f) return false;
  }
  return true;
}

}  // namespace

void check_output_keeps_inputs(const std::filesystem::path& out, const scene::Scene& scene) {
  std::error_code ec;
  const std::filesystem::path folder = std::filesystem::weakly_canonical(std::filesystem::absolute(out, ec), ec);
  if (ec) return;  // StagedDirectory says what is wrong with it
  for (const scene::InputFile& input : scene.inputs) {
    if (!std::filesystem::exists(input.path, ec)) continue;
    // The entry itself, and the file it is a link to: removing either loses the input.
    const std::filesystem::path canonical = std::filesystem::weakly_canonical(input.path, ec);
    if (under(entry(input.path), folder) || (!ec && under(canonical, folder))) {
      throw std::invalid_argument("--out " + out.string() + " would replace the folder " + folder.string() +
                                  " as a whole, deleting " + input.path + " (" + input.role +
                                  "), an input of this bake: choose an output folder that holds no input (a new folder "
                                  "inside the scene's folder is fine)");
    }
  }
}

}  // namespace radbake::bake
