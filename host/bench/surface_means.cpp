#include "bench/surface_means.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "io/atomic_file.h"

namespace radbake::bench {

std::vector<std::string> surface_names(const scene::Scene& scene) {
  std::vector<std::string> names;
  for (const scene::Surface& s : scene.surfaces) names.push_back(s.name);
  return names;
}

SurfaceMeans surface_means(const PatchField& field, const std::vector<std::string>& names) {
  std::map<int, SurfaceMean> by_index;
  for (const PatchSample& p : field) {
    if (p.surface < 0 || p.surface >= static_cast<int>(names.size()))
      throw std::invalid_argument("surface means: patch on surface " + std::to_string(p.surface) + " of " +
                                  std::to_string(names.size()));
    SurfaceMean& m = by_index[p.surface];
    m.area += p.area;
    ++m.elements;
    m.radiosity += p.area * p.radiosity;
  }
  SurfaceMeans out;
  for (auto& [index, m] : by_index) {
    m.radiosity /= m.area;
    if (!out.emplace(names[static_cast<std::size_t>(index)], m).second)
      throw std::invalid_argument("surface means: two surfaces are named '" + names[static_cast<std::size_t>(index)] + "'");
  }
  return out;
}

double relative_error(const glm::dvec3& mean, const glm::dvec3& reference) {
  double worst = 0;
  for (int c = 0; c < 3; ++c) {
    const double d = std::abs(mean[c] - reference[c]);
    if (reference[c] != 0) worst = std::max(worst, d / std::abs(reference[c]));
    else if (d != 0) worst = std::numeric_limits<double>::infinity();
  }
  return worst;
}

namespace {
nlohmann::json rgb(const glm::dvec3& v) { return {v.x, v.y, v.z}; }
glm::dvec3 rgb(const nlohmann::json& j) { return {j.at(0).get<double>(), j.at(1).get<double>(), j.at(2).get<double>()}; }
}  // namespace

void write_room_reference(const std::filesystem::path& file, const RoomReference& r) {
  nlohmann::json j;
  j["scene"] = r.scene;
  j["command"] = r.command;
  j["method"] = r.method;
  j["levels"] = r.levels;
  j["patches"] = r.patches;
  // One row per surface: its area and, per level, its elements and mean; then the change from the
  // coarser level to the finest (how converged the reference is there).
  nlohmann::json surfaces = nlohmann::json::array();
  for (const auto& [name, fine] : r.finest()) {
    nlohmann::json s;
    s["name"] = name;
    s["area"] = fine.area;
    nlohmann::json elements = nlohmann::json::array(), means = nlohmann::json::array();
    for (const SurfaceMeans& level : r.means) {
      const auto it = level.find(name);
      if (it == level.end()) throw std::invalid_argument("room reference: surface '" + name + "' missing from a level");
      elements.push_back(it->second.elements);
      means.push_back(rgb(it->second.radiosity));
    }
    s["elements"] = elements;
    s["radiosity"] = means;
    s["change"] = relative_error(r.means.front().at(name).radiosity, fine.radiosity);
    surfaces.push_back(s);
  }
  j["surfaces"] = surfaces;
  write_file_atomically(file, [&](std::ostream& out) { out << j.dump(1) << '\n'; });
}

RoomReference read_room_reference(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file.string() + ": cannot be read");
  try {
    const nlohmann::json j = nlohmann::json::parse(in);
    RoomReference r;
    r.scene = j.at("scene").get<std::string>();
    r.command = j.at("command").get<std::string>();
    r.method = j.at("method").get<std::string>();
    r.levels = j.at("levels").get<std::vector<int>>();
    r.patches = j.at("patches").get<std::vector<int>>();
    r.means.resize(r.levels.size());
    for (const nlohmann::json& s : j.at("surfaces")) {
      const auto name = s.at("name").get<std::string>();
      for (std::size_t k = 0; k < r.levels.size(); ++k)
        r.means[k][name] = {s.at("area").get<double>(), s.at("elements").at(k).get<int>(), rgb(s.at("radiosity").at(k))};
    }
    if (r.levels.empty()) throw std::runtime_error("no levels");
    return r;
  } catch (const std::exception& e) {
    throw std::runtime_error(file.string() + ": not a room reference: " + e.what());
  }
}

namespace {
const SurfaceMean& point_surface(const SurfaceMeans& means, const std::string& name) {
  const auto it = means.find(name);
  if (it == means.end()) throw std::invalid_argument("surface '" + name + "' of the reference has no patch in the point");
  return it->second;
}
}  // namespace

void write_reference_surfaces_csv(std::ostream& out, const std::string& point, const SurfaceMeans& means,
                                  const RoomReference& reference, bool header) {
  if (header) out << "point,surface,area,elements,error\n";
  for (const auto& [name, ref] : reference.finest()) {
    const SurfaceMean& m = point_surface(means, name);
    char figures[96];
    std::snprintf(figures, sizeof figures, "%.6g,%d,%.6g", ref.area, m.elements, relative_error(m.radiosity, ref.radiosity));
    out << point << ',' << name << ',' << figures << '\n';
  }
}

std::pair<std::string, double> worst_surface(const SurfaceMeans& means, const RoomReference& reference) {
  std::pair<std::string, double> worst{"", -1.0};
  for (const auto& [name, ref] : reference.finest()) {
    const double e = relative_error(point_surface(means, name).radiosity, ref.radiosity);
    if (e > worst.second) worst = {name, e};
  }
  return worst;
}

}  // namespace radbake::bench
