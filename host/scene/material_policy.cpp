#include "scene/material_policy.h"
#include "scene/number_text.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include <glm/glm.hpp>

namespace radbake::scene {

namespace {

bool finite(const glm::dvec3& c) { return std::isfinite(c.x) && std::isfinite(c.y) && std::isfinite(c.z); }

}  // namespace

void apply_material_policy(std::vector<RawMaterial>& materials, const std::vector<bool>& used, double max_reflectance,
                           Diagnostics& out) {
  for (std::size_t m = 0; m < materials.size(); ++m) {
    RawMaterial& raw = materials[m];
    Material& mat = raw.material;
    const std::string name = "material '" + mat.name + "'";
    const std::string unused = used[m] ? "" : " (no face uses it)";
    if (!finite(mat.reflectance))
      throw SceneError(raw.file, raw.line, name + ": reflectance " + rgb_text(mat.reflectance) + " is not a number");
    if (!finite(mat.emission))
      throw SceneError(raw.file, raw.line, name + ": emission " + rgb_text(mat.emission) + " is not a number");

    // A textured material's factor multiplies its texels (exporters write Kd 1 1 1 beside a map_Kd):
    // the ceiling applies to each patch's product instead (scene/mesher.h), not to the factor.
    const double ceiling = mat.texture >= 0 ? std::numeric_limits<double>::infinity() : max_reflectance;
    const glm::dvec3 clamped = glm::clamp(mat.reflectance, glm::dvec3(0.0), glm::dvec3(ceiling));
    if (glm::any(glm::greaterThan(mat.reflectance, glm::dvec3(ceiling)))) {
      // ρ ≥ 1 reflects at least what arrives: a closed scene's system is singular, iteration diverges;
      // the ceiling below 1 bounds the shots to the tolerance (load_scene.h, kReflectanceCeiling).
      char limit[32];
      std::snprintf(limit, sizeof limit, "%.6g", max_reflectance);
      out.push_back({raw.file, raw.line, Action::fixed,
                     name + ": reflectance " + rgb_text(mat.reflectance) + " is above the reflectance ceiling " + limit +
                         ", which bounds the shots a solve needs (at 1 it would never converge); clamped to " +
                         rgb_text(clamped) + unused});
    }
    if (glm::any(glm::lessThan(mat.reflectance, glm::dvec3(0.0)))) {
      out.push_back({raw.file, raw.line, Action::fixed,
                     name + ": negative reflectance " + rgb_text(mat.reflectance) + " clamped to " + rgb_text(clamped) + unused});
    }
    mat.reflectance = clamped;
    if (glm::any(glm::lessThan(mat.emission, glm::dvec3(0.0)))) {
      const glm::dvec3 e = glm::max(mat.emission, glm::dvec3(0.0));
      out.push_back({raw.file, raw.line, Action::fixed,
                     name + ": negative emission " + rgb_text(mat.emission) + " clamped to " + rgb_text(e) + unused});
      mat.emission = e;
    }
  }
}

}  // namespace radbake::scene
