#include "scene/mesher.h"

#include <cmath>
#include <stdexcept>
#include <string>
#include <unordered_map>

#include <glm/glm.hpp>

#include "scene/contact_lines.h"
#include "scene/patch_albedo.h"
#include "scene/polygon.h"
#include "scene/quad_grid.h"
#include "scene/surface_quads.h"
#include "scene/surface_size.h"
#include "scene/triangle_refine.h"

namespace radbake::scene {

namespace {

// A surface's own copy of its vertices: scene index → local index.
struct LocalVertices {
  std::vector<glm::dvec3> positions;
  std::unordered_map<int, int> local;

  int operator()(int scene_vertex, const std::vector<glm::dvec3>& scene_positions) {
    const auto [it, added] = local.emplace(scene_vertex, static_cast<int>(positions.size()));
    if (added) positions.push_back(scene_positions[static_cast<std::size_t>(scene_vertex)]);
    return it->second;
  }
};

// Triangles of every face, in the face's own plane; a convex quad along its shorter diagonal.
TriangleMesh triangulate_surface(const Surface& surface, const std::vector<glm::dvec3>& positions) {
  TriangleMesh mesh;
  LocalVertices local;
  for (const Face& face : surface.faces) {
    std::vector<int> v;
    std::vector<glm::dvec3> points;
    for (int s : face.vertices) {
      v.push_back(local(s, positions));
      points.push_back(positions[static_cast<std::size_t>(s)]);
    }
    const glm::dvec3 n = newell_normal(points);
    const glm::dvec3 normal = n / glm::length(n);
    const auto flat = PlaneFrame::from(points[0], normal).project(points);
    if (v.size() == 4 && is_strictly_convex(flat)) {
      if (glm::length(points[2] - points[0]) <= glm::length(points[3] - points[1])) {
        mesh.triangles.push_back({v[0], v[1], v[2]});
        mesh.triangles.push_back({v[0], v[2], v[3]});
      } else {
        mesh.triangles.push_back({v[0], v[1], v[3]});
        mesh.triangles.push_back({v[1], v[2], v[3]});
      }
      continue;
    }
    const auto triangles = triangulate(flat);
    if (triangles.empty()) throw std::invalid_argument("a face of surface '" + surface.name + "' cannot be triangulated");
    for (const auto& t : triangles) {
      mesh.triangles.push_back(
          {v[static_cast<std::size_t>(t[0])], v[static_cast<std::size_t>(t[1])], v[static_cast<std::size_t>(t[2])]});
    }
  }
  mesh.positions = std::move(local.positions);
  return mesh;
}

// The surface as convex pieces: its quads if it grids as quads, else its faces' triangles.
SurfacePolygons surface_pieces(const Surface& surface, const std::vector<glm::dvec3>& positions) {
  SurfacePolygons pieces;
  if (const auto quads = surface_as_quads(surface, positions)) {
    LocalVertices local;
    for (const auto& q : *quads)
      pieces.polygons.push_back({local(q[0], positions), local(q[1], positions), local(q[2], positions), local(q[3], positions)});
    pieces.positions = std::move(local.positions);
    return pieces;
  }
  TriangleMesh triangles = triangulate_surface(surface, positions);
  for (const auto& t : triangles.triangles) pieces.polygons.push_back({t[0], t[1], t[2]});
  pieces.positions = std::move(triangles.positions);
  return pieces;
}

void add_patch(PatchMesh& mesh, const std::vector<int>& vertices, int surface, int material) {
  Patch patch;
  std::vector<glm::dvec3> points;
  for (std::size_t k = 0; k < vertices.size(); ++k) {
    patch.vertices[k] = vertices[k];
    points.push_back(mesh.positions[static_cast<std::size_t>(vertices[k])]);
  }
  patch.vertex_count = static_cast<int>(vertices.size());
  patch.surface = surface;
  patch.material = material;
  const glm::dvec3 n = newell_normal(points);
  patch.area = 0.5 * glm::length(n);
  patch.normal = n / glm::length(n);  // not glm::normalize: its inverse square root is inexact
  patch.centroid = polygon_centroid(points);
  mesh.patches.push_back(patch);
}

int append_positions(PatchMesh& mesh, const std::vector<glm::dvec3>& positions, int surface) {
  const int base = static_cast<int>(mesh.positions.size());
  mesh.positions.insert(mesh.positions.end(), positions.begin(), positions.end());
  mesh.vertex_surface.insert(mesh.vertex_surface.end(), positions.size(), surface);
  return base;
}

// The patches of a textured surface, from `first` on: reflectance from the texels under each.
void texture_patches(PatchMesh& mesh, std::size_t first, const Scene& scene, const Surface& surface, const Material& material) {
  const Texture& texture = scene.textures.at(static_cast<std::size_t>(material.texture));
  for (std::size_t i = first; i < mesh.patches.size(); ++i) {
    Patch& patch = mesh.patches[i];
    std::vector<glm::dvec3> points;
    for (int k = 0; k < patch.vertex_count; ++k)
      points.push_back(mesh.positions[static_cast<std::size_t>(patch.vertices[static_cast<std::size_t>(k)])]);
    const glm::dvec3 albedo = patch_albedo(texture, surface.texture_triangles, points, patch.normal);
    patch.textured_reflectance = glm::clamp(material.reflectance * albedo, glm::dvec3(0.0), glm::dvec3(scene.max_reflectance));
    const glm::dvec3& r = *patch.textured_reflectance;
    mesh.grey = mesh.grey && r.x == r.y && r.y == r.z;
  }
}

}  // namespace

double default_patch_size(const Scene& scene) { return scene.mesh_scale() / 16.0; }

PatchMesh mesh_scene(const Scene& scene, const MeshOptions& options) {
  PatchMesh mesh;
  mesh.patch_size = options.patch_size > 0.0 && std::isfinite(options.patch_size) ? options.patch_size
                                                                                  : default_patch_size(scene);
  const double contact_tolerance = options.contact_tolerance * scene.extent();
  double solved_area = 0.0;
  for (const Surface& s : scene.surfaces) {
    if (!scene.materials[static_cast<std::size_t>(s.material)].occluder_only()) solved_area += s.area;
  }
  if (solved_area / (mesh.patch_size * mesh.patch_size) > 1e7) {
    throw std::invalid_argument("patch size " + std::to_string(mesh.patch_size) + " would make about " +
                                std::to_string(static_cast<long long>(solved_area / (mesh.patch_size * mesh.patch_size))) +
                                " patches");
  }

  for (std::size_t si = 0; si < scene.surfaces.size(); ++si) {
    const Surface& surface = scene.surfaces[si];
    const int id = static_cast<int>(si);
    const Material& material = scene.materials[static_cast<std::size_t>(surface.material)];
    if (material.occluder_only()) {
      mesh.occluder_surfaces.push_back(id);
      LocalVertices local;
      std::vector<std::vector<int>> faces;
      for (const Face& f : surface.faces) {
        std::vector<int> v;
        for (int s : f.vertices) v.push_back(local(s, scene.positions));
        faces.push_back(std::move(v));
      }
      const int base = append_positions(mesh, local.positions, id);
      for (auto& v : faces) {
        for (int& x : v) x += base;
        mesh.occluder_faces.push_back({id, std::move(v)});
      }
      continue;
    }
    mesh.grey = mesh.grey && material.grey();
    const std::size_t first_patch = mesh.patches.size();

    // Its convex pieces (quads where it pairs into them, else triangles), split along the contacts
    // of the geometry touching it (scene/contact_lines.h), then gridded or refined.
    SurfacePolygons pieces = surface_pieces(surface, scene.positions);
    const double size = surface_patch_size(pieces.positions, mesh.patch_size, options.min_pieces_across);
    // Graded only where the grid cuts the surface at all: a surface one patch across stays coarse
    // (and the reference meshes, meshed with a patch size above every cell, keep their cells).
    const double grading = size < longest_side(pieces.positions) ? options.contact_grading * size : 0.0;
    if (contact_tolerance >= 0.0) pieces = split_at_contacts(scene, id, std::move(pieces), contact_tolerance, grading);
    if (const auto quads = pieces_as_quads(pieces, surface.normal)) {
      const QuadGrid grid = grid_quads(pieces.positions, *quads, size);
      const int base = append_positions(mesh, grid.positions, id);
      for (const auto& q : grid.quads)
        add_patch(mesh, {q[0] + base, q[1] + base, q[2] + base, q[3] + base}, id, surface.material);
    } else {
      const TriangleMesh refined = smoothed_clear_of_contacts(
          refine_triangles(pieces_as_triangles(pieces, surface.normal), kTriangleEdgeFactor * size * kPatchSizeSlack), pieces,
          surface.normal, contact_tolerance);
      const int base = append_positions(mesh, refined.positions, id);
      for (std::vector<int> p :
           merge_slivers(refined, pieces, surface.normal, contact_tolerance, kMinInradius * mesh.patch_size)) {
        for (int& v : p) v += base;
        add_patch(mesh, p, id, surface.material);
      }
    }
    if (material.texture >= 0) texture_patches(mesh, first_patch, scene, surface, material);
  }
  return mesh;
}

}  // namespace radbake::scene
