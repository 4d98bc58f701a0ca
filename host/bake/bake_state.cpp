#include "bake/bake_state.h"

#include <fstream>

#include "bake/hex_text.h"
#include "io/atomic_file.h"

namespace radbake::bake {
namespace {

constexpr int kStateVersion = 1;

}  // namespace

std::filesystem::path bake_state_path(const std::filesystem::path& dir) { return dir / ".radbake" / "state.json"; }

std::optional<BakeState> read_bake_state(const std::filesystem::path& dir) {
  std::ifstream in(bake_state_path(dir));
  if (!in) return std::nullopt;
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded() || j.value("version", 0) != kStateVersion) return std::nullopt;
  try {
    BakeState s;
    s.geometry_key = std::stoull(j.at("geometry_key").get<std::string>(), nullptr, 16);
    s.solve_key = std::stoull(j.at("solve_key").get<std::string>(), nullptr, 16);
    for (const auto& b : j.at("radiosity"))
      s.radiosity.emplace_back(b.at(0).get<double>(), b.at(1).get<double>(), b.at(2).get<double>());
    s.report = j.at("report");
    return s;
  } catch (const std::exception&) {
    return std::nullopt;  // a state we cannot read is no state
  }
}

void write_bake_state(const std::filesystem::path& dir, const BakeState& s) {
  std::filesystem::create_directories(dir / ".radbake");
  nlohmann::json j{{"version", kStateVersion},
                   {"geometry_key", hex16(s.geometry_key)},
                   {"solve_key", hex16(s.solve_key)},
                   {"report", s.report}};
  nlohmann::json& b = j["radiosity"] = nlohmann::json::array();
  for (const glm::dvec3& v : s.radiosity) b.push_back({v.x, v.y, v.z});
  write_file_atomically(bake_state_path(dir), [&](std::ostream& out) { out << j.dump() << '\n'; });
}

}  // namespace radbake::bake
