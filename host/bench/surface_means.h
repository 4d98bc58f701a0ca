// Per-surface mean radiosity by surface name, and the rooms' reference files (scenes/*.reference.json)
// that hold them. A surface is named in the scene file (OBJ object, glTF node: scene::Surface::name),
// so a bake and a reference solved on another mesh of the same geometry (scenes/make_rooms.py) are
// compared surface by surface whatever their patch counts, by name rather than by index (a
// reference file's faces are cut into many more quads, which the loader may order differently).
#pragma once

#include <filesystem>
#include <map>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include <glm/vec3.hpp>

#include "bench/patch_field.h"
#include "scene/scene.h"

namespace radbake::bench {

struct SurfaceMean {
  double area = 0;          // scene units²
  int elements = 0;         // patches
  glm::dvec3 radiosity{0};  // area-weighted mean per channel
};

using SurfaceMeans = std::map<std::string, SurfaceMean>;  // by surface name

// The names of the scene's surfaces in index order (the index patches.csv's `surface` gives).
std::vector<std::string> surface_names(const scene::Scene& scene);

// Throws std::invalid_argument when a patch names a surface index outside `names`, or two surfaces
// with patches share a name (their means could not be told apart).
SurfaceMeans surface_means(const PatchField& field, const std::vector<std::string>& names);

// |mean − reference| / reference, the largest over the channels; a channel whose reference is 0
// counts only if the mean is not 0 too (then it is infinite).
double relative_error(const glm::dvec3& mean, const glm::dvec3& reference);

// A room's reference: the same surfaces solved at two mesh levels, K and 2K (the finer is the
// reference; the change from K to 2K says how converged it is).
struct RoomReference {
  std::string scene;                // the file the bake loads, as the reference was made for it
  std::string command;              // what regenerates the file
  std::string method;               // form factors, samples, solver, tolerance, in words
  std::vector<int> levels;          // K and 2K
  std::vector<int> patches;         // the reference meshes' patch counts, per level
  std::vector<SurfaceMeans> means;  // per level
  const SurfaceMeans& finest() const { return means.back(); }
};

void write_room_reference(const std::filesystem::path& file, const RoomReference& reference);
// Throws std::runtime_error naming the file for a missing file or a wrong shape.
RoomReference read_room_reference(const std::filesystem::path& file);

// One sweep point's surfaces against a room reference, as `radbake bench` writes them
// (reference-surfaces.csv): point,surface,area,elements,error, error as relative_error gives it.
// Throws std::invalid_argument when the point lacks a surface the reference has.
void write_reference_surfaces_csv(std::ostream& out, const std::string& point, const SurfaceMeans& means,
                                  const RoomReference& reference, bool header);

// The surface where the point is farthest from the reference, and that error.
std::pair<std::string, double> worst_surface(const SurfaceMeans& means, const RoomReference& reference);

}  // namespace radbake::bench
