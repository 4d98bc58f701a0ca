// From a welded face soup to planar faces: repeated vertices removed, faces without area dropped,
// non-planar polygons split into triangles (reported with their deviation), self-crossing ones
// refused. Internal to radbake_scene.
#pragma once

#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "scene/raw_scene.h"

namespace radbake::scene {

struct PlanarFace {
  std::vector<int> vertices;  // welded indices, counter-clockwise seen from the front
  int material = 0;
  int line = 0;
  std::string object;
  std::string where;
  int origin = 0;          // the raw face it came from: the triangles of one split polygon share it
  bool split = false;      // a triangle of a non-planar polygon
  glm::dvec3 normal{0.0};  // unit
  double area = 0.0;
  bool dropped = false;
};

// `tolerance` in scene units (the relative option times the extent).
std::vector<PlanarFace> make_planar_faces(const RawScene& raw, const std::vector<int>& weld_index,
                                          const std::vector<glm::dvec3>& positions, double tolerance, Diagnostics& out);

}  // namespace radbake::scene
