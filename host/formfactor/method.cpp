#include "formfactor/method.h"

#include <algorithm>
#include <chrono>
#include <stdexcept>

#include "formfactor/exact_matrix.h"
#include "formfactor/hemicube/hemicube.h"
#include "formfactor/high/high.h"
#include "formfactor/raycast/raycast.h"

namespace radbake {

const std::vector<std::string>& form_factor_method_names() {
  static const std::vector<std::string> names{"raycast", "hemicube", "high", "exact-unoccluded"};
  return names;
}

const std::vector<std::string>& high_visibility_names() {
  static const std::vector<std::string> names{"clip", "rays"};
  return names;
}

std::string form_factor_method_help() {
  return "raycast (Embree visibility between stratified samples, exact point-to-polygon kernel, pairs once), "
         "hemicube (CPU rasterised, per patch centroid), high (exact contour integral times a visibility only where a "
         "blocker may intervene, by exact shadow clipping or by rays: exact in empty rooms), or exact-unoccluded (contour "
         "integral, no visibility: "
         "empty convex rooms only)";
}

std::string form_factor_method_key(const FormFactorMethod& m) {
  if (m.name == "hemicube") return "hemicube resolution=" + std::to_string(m.resolution);
  if (m.name == "raycast") return "raycast samples=" + std::to_string(m.samples) + " seed=" + std::to_string(m.seed);
  // high with rays keeps the key it had before clipping existed (same numbers, same cache entry);
  // clip has no seed (no random numbers).
  if (m.name == "high" && m.visibility == "rays")
    return "high samples=" + std::to_string(m.samples) + " seed=" + std::to_string(m.seed) +
           " order=" + std::to_string(m.quadrature_order);
  if (m.name == "high")
    return "high visibility=" + m.visibility + " samples=" + std::to_string(m.samples) +
           " order=" + std::to_string(m.quadrature_order);
  return m.name;
}

FormFactorMatrix compute_form_factors(const FormFactorScene& s, const FormFactorMethod& m,
                                      const std::function<void(double)>& progress, FormFactorRunStats* stats) {
  const auto start = std::chrono::steady_clock::now();
  FormFactorRunStats run;
  FormFactorMatrix f;
  if (m.name == "exact-unoccluded") {
    if (!s.occluders.empty())
      throw std::invalid_argument("form-factor method exact-unoccluded computes factors without visibility and this scene has " +
                                  std::to_string(s.occluders.size()) + " occluder faces: it would ignore them");
    ExactMatrixOptions e;
    e.threads = m.threads;
    e.progress = progress;
    f = exact_unoccluded_form_factors(s, e);
  } else if (m.name == "hemicube") {
    formfactor::HemicubeOptions h;
    h.resolution = m.resolution;
    h.threads = m.threads;
    h.progress = progress;
    f = formfactor::hemicube_form_factors(s, h);
  } else if (m.name == "raycast") {
    formfactor::RaycastOptions r;
    r.samples_per_pair = m.samples;
    r.seed = m.seed;
    r.threads = m.threads;
    r.progress = progress;
    formfactor::RaycastStats rs;
    f = formfactor::raycast_form_factors(s, r, &rs);
    run.rays = rs.rays;
    run.pairs = rs.pairs;
    run.pairs_traced = rs.pairs_traced;
  } else if (m.name == "high") {
    formfactor::HighOptions h;
    if (m.visibility == "clip") h.visibility = formfactor::HighVisibility::clip;
    else if (m.visibility == "rays") h.visibility = formfactor::HighVisibility::rays;
    else throw std::invalid_argument("unknown high visibility '" + m.visibility + "' (clip or rays)");
    h.quadrature.order = m.quadrature_order;
    h.samples_per_pair = m.samples;
    h.seed = m.seed;
    h.threads = m.threads;
    h.progress = progress;
    formfactor::HighStats hs;
    f = formfactor::high_form_factors(s, h, &hs);
    run.rays = hs.rays;
    run.pairs = hs.pairs;
    run.pairs_traced = hs.pairs_traced;
    run.clip_points = hs.clip_points;
  } else {
    throw std::invalid_argument("unknown form-factor method '" + m.name + "'");
  }
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (stats) *stats = run;
  return f;
}

}  // namespace radbake
