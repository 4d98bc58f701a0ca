#include "bench/patch_field.h"

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

namespace radbake::bench {

namespace {
// The columns of patches.csv (bake/patch_table.h) the bench reads, by position: the numbers, then
// the surface's name (text, last), which it does not read.
constexpr int kColumns = 18;
constexpr int kSurface = 1, kArea = 2, kCentroid = 3, kRadiosity = 15;
constexpr const char* kHeaderStart = "id,surface,area,cx,cy,cz,";
}  // namespace

PatchField read_patch_field(const std::filesystem::path& patches_csv) {
  std::ifstream in(patches_csv);
  if (!in) throw std::runtime_error(patches_csv.string() + ": cannot be read");
  std::string line;
  if (!std::getline(in, line) || line.rfind(kHeaderStart, 0) != 0)
    throw std::runtime_error(patches_csv.string() + ":1: not a patch table (expected a header starting '" + kHeaderStart + "')");
  PatchField field;
  for (int number = 2; std::getline(in, line); ++number) {
    if (line.empty()) continue;
    std::vector<double> v;
    std::stringstream cells(line);
    for (std::string cell; static_cast<int>(v.size()) < kColumns && std::getline(cells, cell, ',');) {
      try {
        std::size_t used = 0;
        v.push_back(std::stod(cell, &used));
        if (used != cell.size()) throw std::invalid_argument(cell);
      } catch (const std::exception&) {
        throw std::runtime_error(patches_csv.string() + ":" + std::to_string(number) + ": '" + cell + "' is not a number");
      }
    }
    if (static_cast<int>(v.size()) != kColumns)
      throw std::runtime_error(patches_csv.string() + ":" + std::to_string(number) + ": " + std::to_string(v.size()) +
                               " columns, expected " + std::to_string(kColumns));
    field.push_back({static_cast<int>(v[kSurface]),
                     v[kArea],
                     {v[kCentroid], v[kCentroid + 1], v[kCentroid + 2]},
                     {v[kRadiosity], v[kRadiosity + 1], v[kRadiosity + 2]}});
  }
  return field;
}

PatchField patch_field(const scene::PatchMesh& mesh, const std::vector<glm::dvec3>& radiosity) {
  if (radiosity.size() != mesh.patches.size())
    throw std::invalid_argument("patch field: " + std::to_string(radiosity.size()) + " radiosities for " +
                                std::to_string(mesh.patches.size()) + " patches");
  PatchField field;
  field.reserve(radiosity.size());
  for (std::size_t k = 0; k < radiosity.size(); ++k) {
    const scene::Patch& p = mesh.patches[k];
    field.push_back({p.surface, p.area, p.centroid, radiosity[k]});
  }
  return field;
}

}  // namespace radbake::bench
