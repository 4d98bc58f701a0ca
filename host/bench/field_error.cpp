#include "bench/field_error.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

namespace radbake::bench {

namespace {

struct SurfaceSum {
  double area = 0;
  glm::dvec3 weighted{0};
  glm::dvec3 mean() const { return weighted / area; }
};

std::map<int, SurfaceSum> sums_by_surface(const PatchField& field) {
  std::map<int, SurfaceSum> means;
  for (const PatchSample& p : field) {
    SurfaceSum& m = means[p.surface];
    m.area += p.area;
    m.weighted += p.area * p.radiosity;
  }
  return means;
}

// Accumulates relative errors per channel: their (weighted) mean square and their maximum.
// Each channel's error is relative to max(reference, floor[channel]).
struct RelativeErrors {
  double weight = 0, weighted_square = 0, max = 0;
  void add(const glm::dvec3& value, const glm::dvec3& reference, const glm::dvec3& floor, double w) {
    for (int c = 0; c < 3; ++c) {
      const double e = std::abs(value[c] - reference[c]) / std::max(reference[c], floor[c]);
      weight += w;
      weighted_square += w * e * e;
      max = std::max(max, e);
    }
  }
  double rms() const { return weight > 0 ? std::sqrt(weighted_square / weight) : 0; }
};

}  // namespace

FieldError field_error(const PatchField& field, const PatchField& reference) {
  if (reference.empty()) throw std::invalid_argument("field error: the reference field has no patches");
  double largest = 0;
  for (const PatchSample& p : reference) largest = std::max({largest, p.radiosity.x, p.radiosity.y, p.radiosity.z});
  const double floor = std::max(largest * kNegligibleFraction, std::numeric_limits<double>::min());

  std::map<int, std::vector<const PatchSample*>> by_surface;
  for (const PatchSample& p : field) by_surface[p.surface].push_back(&p);

  const std::map<int, SurfaceSum> means = sums_by_surface(field);
  const std::map<int, SurfaceSum> reference_means = sums_by_surface(reference);
  const glm::dvec3 negligible(floor);
  RelativeErrors surfaces;
  for (const auto& [surface, ref] : reference_means) {
    const auto it = means.find(surface);
    if (it == means.end())
      throw std::invalid_argument("field error: surface " + std::to_string(surface) +
                                  " of the reference has no patch in the field");
    surfaces.add(it->second.mean(), ref.mean(), negligible, 1);
  }

  RelativeErrors patches;
  for (const PatchSample& r : reference) {
    const PatchSample* nearest = nullptr;
    double best = std::numeric_limits<double>::infinity();
    for (const PatchSample* p : by_surface[r.surface]) {
      const glm::dvec3 d = p->centroid - r.centroid;
      const double d2 = glm::dot(d, d);
      if (d2 < best) best = d2, nearest = p;
    }
    const glm::dvec3 dark = glm::max(kDarkFraction * reference_means.at(r.surface).mean(), negligible);
    patches.add(nearest->radiosity, r.radiosity, dark, r.area);  // a surface with a reference patch has field patches (above)
  }
  return {surfaces.rms(), surfaces.max, patches.rms(), patches.max};
}

}  // namespace radbake::bench
