#include "formfactor/hemicube/hemicube_faces.h"

#include <cmath>

#include <glm/geometric.hpp>

namespace radbake::formfactor::hemicube {

glm::dvec3 to_face(Face face, const glm::dvec3& l) {
  switch (face) {
    case Face::top: return {l.x, l.y, l.z};
    case Face::plus_u: return {l.y, l.z, l.x};
    case Face::minus_u: return {l.y, l.z, -l.x};
    case Face::plus_v: return {l.x, l.z, l.y};
    case Face::minus_v: return {l.x, l.z, -l.y};
  }
  return l;
}

glm::dvec3 from_face(Face face, const glm::dvec3& f) {
  switch (face) {
    case Face::top: return {f.x, f.y, f.z};
    case Face::plus_u: return {f.z, f.x, f.y};
    case Face::minus_u: return {-f.z, f.x, f.y};
    case Face::plus_v: return {f.x, f.z, f.y};
    case Face::minus_v: return {f.x, -f.z, f.y};
  }
  return f;
}

glm::dvec3 Frame::to_local(const glm::dvec3& p) const { return direction_to_local(p - origin); }

glm::dvec3 Frame::direction_to_local(const glm::dvec3& d) const { return {glm::dot(d, u), glm::dot(d, v), glm::dot(d, n)}; }

Frame make_frame(const glm::dvec3& origin, const glm::dvec3& unit_normal) {
  Frame f;
  f.origin = origin;
  f.n = unit_normal;
  // Cross with the axis least aligned with n (the first of equals): well conditioned, and for
  // axis-aligned patches the pixel grid lines up with the scene's axes, as in the classic method.
  const glm::dvec3 m = glm::abs(unit_normal);
  const glm::dvec3 axis = (m.x <= m.y && m.x <= m.z) ? glm::dvec3(1, 0, 0)
                          : (m.y <= m.z)             ? glm::dvec3(0, 1, 0)
                                                     : glm::dvec3(0, 0, 1);
  f.u = glm::normalize(glm::cross(unit_normal, axis));
  f.v = glm::cross(unit_normal, f.u);
  return f;
}

}  // namespace radbake::formfactor::hemicube
