#include "bake/resolved_settings.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace radbake::bake {

ResolvedSettings resolve_settings(const BakeOptions& o, const scene::Scene& scene) {
  const BakeSettings p = preset(o.quality);
  ResolvedSettings s;
  s.patch_size = o.patch_size.value_or(scene.mesh_scale() / p.patches_per_scale);
  s.contact_grading = o.contact_grading.value_or(scene::kContactGrading);
  s.form_factors = p.form_factors;
  if (o.ff_method) s.form_factors.name = *o.ff_method;
  if (o.ff_samples) s.form_factors.samples = *o.ff_samples;
  if (o.ff_resolution) s.form_factors.resolution = *o.ff_resolution;
  s.form_factors.threads = o.threads;
  s.form_factor_bits = o.ff_bits.value_or(p.form_factor_bits);
  s.tolerance = o.tolerance.value_or(p.tolerance);
  s.max_shots = o.max_shots.value_or(p.max_shots);
  s.lightmap_texels_per_patch = p.lightmap_texels_per_patch;
  if (!(s.patch_size > 0) || !std::isfinite(s.patch_size))
    throw std::invalid_argument("patch size " + std::to_string(s.patch_size) + " is not a positive length");
  if (!(s.contact_grading >= 0 && s.contact_grading <= 1))
    throw std::invalid_argument("contact grading " + std::to_string(s.contact_grading) + " is not in [0, 1] patch sizes");
  if (!(s.tolerance > 0 && s.tolerance < 1))
    throw std::invalid_argument("tolerance " + std::to_string(s.tolerance) + " is not in (0, 1)");
  if (s.form_factor_bits < 1 || s.form_factor_bits > 16)
    throw std::invalid_argument("form-factor bits " + std::to_string(s.form_factor_bits) + " are not in 1..16");
  s.lightmap = resolve_lightmap_settings(o, scene, s.patch_size, s.lightmap_texels_per_patch);
  return s;
}

}  // namespace radbake::bake
