#include "scene/build_scene.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>

#include <glm/glm.hpp>

#include "scene/coplanar_pairs.h"
#include "scene/material_policy.h"
#include "scene/overlap.h"
#include "scene/planar_faces.h"
#include "scene/polygon.h"
#include "scene/surface_grouping.h"
#include "scene/units.h"
#include "scene/weld.h"
#include "scene/number_text.h"

namespace radbake::scene {

namespace {

// Faces without a material get one grey default (appended once).
void give_default_material(RawScene& raw, double reflectance, Diagnostics& out) {
  const auto missing = std::count_if(raw.faces.begin(), raw.faces.end(), [](const RawFace& f) { return f.material < 0; });
  if (missing == 0) return;
  RawMaterial fallback;
  fallback.material.name = "default";
  fallback.material.reflectance = glm::dvec3(reflectance);
  fallback.file = raw.source;
  raw.materials.push_back(fallback);
  const int index = static_cast<int>(raw.materials.size()) - 1;
  for (RawFace& f : raw.faces) {
    if (f.material < 0) f.material = index;
  }
  out.push_back({raw.source, 0, Action::fixed,
                 std::to_string(missing) + (missing == 1 ? " face has" : " faces have") +
                     " no material: given 'default', grey reflectance " + number_text(reflectance)});
}

double face_extent(const RawScene& raw) {
  glm::dvec3 lo(std::numeric_limits<double>::infinity()), hi(-std::numeric_limits<double>::infinity());
  for (const RawFace& f : raw.faces) {
    for (int v : f.vertices) {
      lo = glm::min(lo, raw.positions[static_cast<std::size_t>(v)]);
      hi = glm::max(hi, raw.positions[static_cast<std::size_t>(v)]);
    }
  }
  const glm::dvec3 size = hi - lo;
  return std::max({size.x, size.y, size.z});
}

// Keeps the positions the surfaces use, in first-use order.
std::vector<glm::dvec3> compact(std::vector<Surface>& surfaces, const std::vector<glm::dvec3>& positions) {
  std::vector<int> remap(positions.size(), -1);
  std::vector<glm::dvec3> kept;
  for (Surface& s : surfaces) {
    for (Face& f : s.faces) {
      for (int& v : f.vertices) {
        int& r = remap[static_cast<std::size_t>(v)];
        if (r < 0) {
          r = static_cast<int>(kept.size());
          kept.push_back(positions[static_cast<std::size_t>(v)]);
        }
        v = r;
      }
    }
  }
  return kept;
}

void report_occluders(const Scene& scene, const std::vector<RawMaterial>& raw_materials, Diagnostics& out) {
  std::map<int, int> surfaces_of;  // material → surface count
  for (const Surface& s : scene.surfaces) {
    if (scene.materials[static_cast<std::size_t>(s.material)].occluder_only()) ++surfaces_of[s.material];
  }
  for (const auto& [m, count] : surfaces_of) {
    const RawMaterial& raw = raw_materials[static_cast<std::size_t>(m)];
    std::string message = "material '" + raw.material.name + "' neither reflects (reflectance 0) nor emits";
    if (!raw.remark.empty()) message += " (" + raw.remark + ")";
    message += ": its " + std::to_string(count) + (count == 1 ? " surface only occludes" : " surfaces only occlude") +
               " light and " + (count == 1 ? "is" : "are") + " not solved";
    out.push_back({raw.file, raw.line, Action::dropped, message});
  }
}

// Texture coordinates this far out are no texture's (a coordinate of 10^6 repeats a texture a million times).
constexpr double kLargestTextureCoordinate = 1e6;

bool usable_uv(const std::vector<glm::dvec2>& uv) {
  return std::all_of(uv.begin(), uv.end(), [](const glm::dvec2& q) {
    return std::abs(q.x) <= kLargestTextureCoordinate && std::abs(q.y) <= kLargestTextureCoordinate;  // false for NaN
  });
}

// The file's polygon as triangles with their texture coordinates, in its own mean plane.
void add_texture_triangles(const RawScene& raw, const RawFace& face, std::vector<TextureTriangle>& out) {
  std::vector<glm::dvec3> points;
  for (int v : face.vertices) points.push_back(raw.positions[static_cast<std::size_t>(v)]);
  const glm::dvec3 n = newell_normal(points);
  std::vector<std::array<int, 3>> triangles;
  if (points.size() > 3 && glm::length(n) > 0.0)
    triangles = triangulate(PlaneFrame::from(points[0], n / glm::length(n)).project(points));
  if (triangles.empty()) {  // a triangle, or a polygon ear clipping cannot cut: a fan
    for (int k = 1; k + 1 < static_cast<int>(points.size()); ++k) triangles.push_back({0, k, k + 1});
  }
  for (const auto& t : triangles) {
    TextureTriangle tt;
    for (int k = 0; k < 3; ++k) {
      const auto corner = static_cast<std::size_t>(t[static_cast<std::size_t>(k)]);
      tt.position[static_cast<std::size_t>(k)] = points[corner];
      tt.uv[static_cast<std::size_t>(k)] = face.texture_uv[corner];
    }
    out.push_back(tt);
  }
}

// Each textured surface keeps its faces' triangles with their texture coordinates, for the mesher.
// Faces of a textured material without coordinates read the factor alone, which is noted.
void keep_texture_triangles(std::vector<Surface>& surfaces, const RawScene& raw, const std::vector<Material>& materials,
                            Diagnostics& out) {
  std::map<int, int> without;  // material → faces without usable texture coordinates
  for (Surface& s : surfaces) {
    if (materials[static_cast<std::size_t>(s.material)].texture < 0) continue;
    int last = -1;  // the triangles of a split polygon share their origin: once each
    for (const Face& f : s.faces) {
      if (f.origin < 0 || f.origin == last) continue;
      last = f.origin;
      const RawFace& face = raw.faces[static_cast<std::size_t>(f.origin)];
      if (face.texture_uv.size() != face.vertices.size() || !usable_uv(face.texture_uv)) {
        ++without[s.material];
        continue;
      }
      add_texture_triangles(raw, face, s.texture_triangles);
    }
  }
  for (const auto& [m, count] : without) {
    const RawMaterial& material = raw.materials[static_cast<std::size_t>(m)];
    out.push_back({material.file, material.line, Action::noted,
                   "material '" + material.material.name + "': " + std::to_string(count) +
                       (count == 1 ? " face has" : " faces have") +
                       " no usable texture coordinates (none, or beyond 10^6): the factor alone is their reflectance"});
  }
}

}  // namespace

Scene build_scene(RawScene raw, const LoadOptions& options, Diagnostics& out) {
  if (raw.faces.empty()) {
    throw SceneError(raw.source, 0,
                     "the scene has no faces (" + std::to_string(raw.positions.size()) + " vertices): nothing to solve");
  }
  give_default_material(raw, options.default_reflectance, out);
  std::vector<bool> used(raw.materials.size(), false);
  for (const RawFace& f : raw.faces) used[static_cast<std::size_t>(f.material)] = true;
  apply_material_policy(raw.materials, used, options.max_reflectance, out);
  std::vector<Material> materials;
  for (const RawMaterial& m : raw.materials) materials.push_back(m.material);

  const double extent = face_extent(raw);
  if (!(extent > 0.0)) throw SceneError(raw.source, 0, "all faces are at one point: the scene has no size");
  const double tolerance = options.tolerance * extent;

  const Weld weld = weld_positions(raw.positions, tolerance);
  std::vector<PlanarFace> faces = make_planar_faces(raw, weld.index, weld.positions, tolerance, out);
  const auto pairs = coplanar_pairs(faces, weld.positions, tolerance);
  drop_overlapping_faces(faces, weld.positions, pairs, materials, raw.source, out);

  Scene scene;
  scene.source = raw.source;
  scene.surfaces = group_surfaces(faces, weld.positions, pairs, tolerance, materials, raw.source, out);
  if (scene.surfaces.empty()) throw SceneError(raw.source, 0, "no face with an area is left: nothing to solve");
  scene.positions = compact(scene.surfaces, weld.positions);
  keep_texture_triangles(scene.surfaces, raw, materials, out);
  scene.materials = std::move(materials);
  scene.textures = std::move(raw.textures);
  scene.inputs = std::move(raw.inputs);
  scene.max_reflectance = options.max_reflectance;
  scene.camera = raw.camera;
  scene.lightmap_uvs = std::move(raw.lightmap_uvs);
  scene.lightmap_uv_attribute = raw.lightmap_uv_attribute;

  report_occluders(scene, raw.materials, out);
  if (std::all_of(scene.surfaces.begin(), scene.surfaces.end(),
                  [&](const Surface& s) { return scene.materials[static_cast<std::size_t>(s.material)].occluder_only(); })) {
    throw SceneError(raw.source, 0, "every surface neither reflects nor emits: nothing to solve");
  }
  const bool emits = std::any_of(scene.surfaces.begin(), scene.surfaces.end(), [&](const Surface& s) {
    return glm::any(glm::greaterThan(scene.materials[static_cast<std::size_t>(s.material)].emission, glm::dvec3(0.0)));
  });
  if (!emits) out.push_back({raw.source, 0, Action::warned, "no surface emits light: every radiosity will be 0"});

  if (options.metres_per_unit) {
    scene.metres_per_unit = *options.metres_per_unit;
    scene.units_source = UnitsSource::option;
  } else if (raw.format_metres_per_unit) {
    scene.metres_per_unit = *raw.format_metres_per_unit;
    scene.units_source = UnitsSource::format;
  } else {
    scene.metres_per_unit = guess_metres_per_unit(scene.extent());
    scene.units_source = UnitsSource::guessed;
    out.push_back({raw.source, 0, Action::noted,
                   "the file has no units; its extent " + number_text(scene.extent()) + " reads as " +
                       units_name(scene.metres_per_unit) + " (" + number_text(scene.extent() * scene.metres_per_unit) +
                       " m; 100 units or more are taken as millimetres); --units says otherwise"});
  }
  return scene;
}

}  // namespace radbake::scene
