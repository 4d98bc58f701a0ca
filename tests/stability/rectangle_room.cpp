#include "stability/rectangle_room.h"

#include <array>
#include <cmath>
#include <stdexcept>
#include <unordered_map>

#include "io/fnv1a.h"

namespace radbake::stability {
namespace {

using formfactor::exact::howell::Interval;

std::vector<Interval> pieces(Interval whole, const std::vector<double>& cuts) {
  std::vector<Interval> out;
  double lo = whole.lo;
  for (double cut : cuts) {
    if (!(cut > lo && cut < whole.hi)) throw std::invalid_argument("cut_rectangle: cuts must ascend inside the interval");
    out.push_back({lo, cut});
    lo = cut;
  }
  out.push_back({lo, whole.hi});
  return out;
}

std::vector<double> equal_cuts(Interval whole, int cells) {
  std::vector<double> cuts;
  for (int k = 1; k < cells; ++k) cuts.push_back(whole.lo + whole.length() * k / cells);
  return cuts;
}

// The pair's geometry up to a common translation: both orientations, all four side lengths and
// the offset from a's lowest corner to b's. Equal keys are equal configurations, so equal factors.
using PairKey = std::array<double, 9>;

std::array<double, 3> lowest_corner(const AxisRectangle& r) {
  std::array<double, 3> p{};
  p[static_cast<std::size_t>(r.normal_axis)] = r.offset;
  p[static_cast<std::size_t>((r.normal_axis + 1) % 3)] = r.u.lo;
  p[static_cast<std::size_t>((r.normal_axis + 2) % 3)] = r.v.lo;
  return p;
}

PairKey pair_key(const AxisRectangle& a, const AxisRectangle& b) {
  const auto pa = lowest_corner(a), pb = lowest_corner(b);
  return {static_cast<double>(a.normal_axis * 2 + (a.facing > 0)),
          static_cast<double>(b.normal_axis * 2 + (b.facing > 0)),
          a.u.length(),
          a.v.length(),
          b.u.length(),
          b.v.length(),
          pb[0] - pa[0],
          pb[1] - pa[1],
          pb[2] - pa[2]};
}

struct PairKeyHash {
  std::size_t operator()(const PairKey& k) const {
    Fnv1a h;
    h.value(k);
    return static_cast<std::size_t>(h.h);
  }
};

}  // namespace

void cut_rectangle(const AxisRectangle& r, const std::vector<double>& u_cuts, const std::vector<double>& v_cuts,
                   std::vector<AxisRectangle>& out) {
  for (const Interval& u : pieces(r.u, u_cuts))
    for (const Interval& v : pieces(r.v, v_cuts)) out.push_back({r.normal_axis, r.offset, r.facing, u, v});
}

void cut_into_grid(const AxisRectangle& r, int nu, int nv, std::vector<AxisRectangle>& out) {
  cut_rectangle(r, equal_cuts(r.u, nu), equal_cuts(r.v, nv), out);
}

std::vector<AxisRectangle> cube_faces(double side) {
  std::vector<AxisRectangle> faces;
  for (int axis = 0; axis < 3; ++axis)
    for (bool high : {false, true}) faces.push_back({axis, high ? side : 0.0, high ? -1 : 1, {0, side}, {0, side}});
  return faces;
}

std::vector<AxisRectangle> cube_cells(int cells) {
  std::vector<AxisRectangle> patches;
  for (const AxisRectangle& face : cube_faces(cells)) cut_into_grid(face, cells, cells, patches);
  return patches;
}

RadiosityProblem rectangle_problem(const std::vector<AxisRectangle>& patches, double reflectance, std::vector<double> emission) {
  const int n = static_cast<int>(patches.size());
  RadiosityProblem p;
  p.patch_count = n;
  p.channel_count = 1;
  p.form_factors.assign(static_cast<std::size_t>(n) * n, 0.0);
  for (const AxisRectangle& r : patches) p.area.push_back(r.area());
  std::unordered_map<PairKey, double, PairKeyHash> known;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      const PairKey key = pair_key(patches[i], patches[j]);
      auto found = known.find(key);
      if (found == known.end())
        found = known.emplace(key, formfactor::exact::axis_rectangles_area_form_factor(patches[i], patches[j])).first;
      const double g = found->second;  // A_i F_ij = A_j F_ji
      p.form_factors[static_cast<std::size_t>(i) * n + j] = g / p.area[i];
      p.form_factors[static_cast<std::size_t>(j) * n + i] = g / p.area[j];
    }
  p.reflectance.assign(static_cast<std::size_t>(n), reflectance);
  p.emission = std::move(emission);
  p.validate();
  return p;
}

double closure_error(const RadiosityProblem& p) {
  double worst = 0;
  for (int i = 0; i < p.patch_count; ++i) {
    double row = 0;
    for (int j = 0; j < p.patch_count; ++j) row += p.F(i, j);
    worst = std::max(worst, std::abs(row - 1.0));
  }
  return worst;
}

}  // namespace radbake::stability
