#include "bake/patch_table.h"

#include <iomanip>
#include <string>

#include "bake/solve_problem.h"

namespace radbake::bake {
namespace {

// Always quoted, quotes doubled (RFC 4180): a name is the file's text and may hold commas.
std::string quoted_csv(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + '"';
}

}  // namespace

void write_patch_table(std::ostream& out, const scene::Scene& scene, const scene::PatchMesh& mesh,
                       const std::vector<glm::dvec3>& radiosity) {
  out << "id,surface,area,cx,cy,cz,nx,ny,nz,emission_r,emission_g,emission_b,reflectance_r,reflectance_g,reflectance_b,"
         "radiosity_r,radiosity_g,radiosity_b,surface_name\n"
      << std::setprecision(9);
  const auto triple = [&](const glm::dvec3& v) { out << ',' << v.x << ',' << v.y << ',' << v.z; };
  for (std::size_t k = 0; k < mesh.patches.size(); ++k) {
    const scene::Patch& p = mesh.patches[k];
    out << k << ',' << p.surface << ',' << p.area;
    triple(p.centroid);
    triple(p.normal);
    triple(patch_emission(scene, p));
    triple(patch_reflectance(scene, p));
    triple(radiosity.at(k));
    out << ',' << quoted_csv(scene.surfaces.at(static_cast<std::size_t>(p.surface)).name) << '\n';
  }
}

}  // namespace radbake::bake
