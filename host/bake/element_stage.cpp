#include "bake/element_stage.h"

#include <cstring>
#include <fstream>

#include "bake/hex_text.h"
#include "formfactor/cache.h"
#include "formfactor/from_mesh.h"
#include "io/atomic_file.h"
#include "io/fnv1a.h"

namespace radbake::bake {
namespace {

constexpr char kMagic[8] = {'R', 'B', 'E', 'L', 'R', 'W', '0', '1'};

std::filesystem::path rows_path(const std::filesystem::path& dir, std::uint64_t key) {
  return dir / ("elements-" + hex16(key) + ".bin");
}

// A file of another key or size, or a short one, is a miss.
std::optional<formfactor::ElementRows> load_rows(const std::filesystem::path& path, std::uint64_t key, int ne, int np) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  char magic[8];
  std::uint64_t stored = 0;
  std::int32_t e = 0, p = 0;
  in.read(magic, sizeof magic);
  in.read(reinterpret_cast<char*>(&stored), sizeof stored);
  in.read(reinterpret_cast<char*>(&e), sizeof e);
  in.read(reinterpret_cast<char*>(&p), sizeof p);
  if (!in || std::memcmp(magic, kMagic, sizeof magic) != 0 || stored != key || e != ne || p != np) return std::nullopt;
  formfactor::ElementRows rows;
  rows.element_count = ne;
  rows.patch_count = np;
  rows.values.resize(static_cast<std::size_t>(ne) * static_cast<std::size_t>(np));
  in.read(reinterpret_cast<char*>(rows.values.data()), static_cast<std::streamsize>(rows.values.size() * sizeof(double)));
  if (!in) return std::nullopt;
  return rows;
}

void store_rows(const std::filesystem::path& path, std::uint64_t key, const formfactor::ElementRows& rows) {
  std::filesystem::create_directories(path.parent_path());
  write_file_atomically(path, [&](std::ostream& out) {
    const std::int32_t e = rows.element_count, p = rows.patch_count;
    out.write(kMagic, sizeof kMagic);
    out.write(reinterpret_cast<const char*>(&key), sizeof key);
    out.write(reinterpret_cast<const char*>(&e), sizeof e);
    out.write(reinterpret_cast<const char*>(&p), sizeof p);
    out.write(reinterpret_cast<const char*>(rows.values.data()),
              static_cast<std::streamsize>(rows.values.size() * sizeof(double)));
  });
}

}  // namespace

ElementedScene run_element_stage(const scene::PatchMesh& patches, int per_side) {
  ElementedScene e{scene::subdivide_patches(patches, per_side), {}};
  e.polygons = form_factor_scene(e.elements.mesh);
  e.polygons.occluders.clear();  // the patch scene holds them
  return e;
}

std::uint64_t element_rows_key(std::uint64_t patch_key, int per_side) {
  Fnv1a h;
  h.text("element rows v1");
  h.value(patch_key);
  h.value(per_side);
  return h.h;
}

ElementRowsResult element_rows(const FormFactorScene& patches, const ElementedScene& elements, const FormFactorMethod& method,
                               std::uint64_t key, bool use_cache, const std::filesystem::path& cache_dir,
                               const std::function<void(double)>& progress) {
  const std::filesystem::path path = rows_path(cache_dir.empty() ? FormFactorCache::default_directory() : cache_dir, key);
  const int ne = static_cast<int>(elements.polygons.patches.size()), np = static_cast<int>(patches.patches.size());
  ElementRowsResult r;
  if (use_cache) {
    if (auto cached = load_rows(path, key, ne, np)) {
      r.rows = std::move(*cached);
      r.cache_hit = true;
      return r;
    }
  }
  formfactor::ElementRowOptions o;
  o.quadrature.order = method.quadrature_order;
  o.samples_per_pair = method.samples;
  o.seed = method.seed;
  o.threads = method.threads;
  o.progress = progress;
  r.rows = formfactor::element_form_factors(patches, elements.polygons.patches, elements.elements.parent, o, &r.stats);
  if (use_cache) {
    try {
      store_rows(path, key, r.rows);
    } catch (const std::exception& e) {
      r.not_cached = e.what();
    }
  }
  return r;
}

std::vector<double> solved_columns(const formfactor::ElementRows& rows, const std::vector<int>& kept) {
  std::vector<double> out(static_cast<std::size_t>(rows.element_count) * kept.size());
  for (int e = 0; e < rows.element_count; ++e)
    for (std::size_t i = 0; i < kept.size(); ++i) out[static_cast<std::size_t>(e) * kept.size() + i] = rows(e, kept[i]);
  return out;
}

void add_link(LinkReport& total, const LinkReport& more) {
  for (const auto& [key, bytes] : more.bytes_sent_by_request) total.bytes_sent_by_request[key] += bytes;
  total.bytes_sent += more.bytes_sent;
  total.bytes_received += more.bytes_received;
  total.frames_sent += more.frames_sent;
  total.frames_received += more.frames_received;
  total.retransmits += more.retransmits;
  total.timeouts += more.timeouts;
  total.requests += more.requests;
  total.seconds += more.seconds;
  total.projected = project_link(total.bytes_sent + total.bytes_received, total.requests);
}

void to_json(nlohmann::json& j, const ElementsReport& r) {
  j = {{"per_side", r.per_side},
       {"elements", r.elements},
       {"patches", r.patches},
       {"rows_seconds", r.rows_seconds},
       {"rows_cache", r.rows_cache},
       {"pairs", r.pairs},
       {"pairs_traced", r.pairs_traced},
       {"rays", r.rays},
       {"max_row_sum", r.max_row_sum},
       {"zero_fraction", r.zero_fraction},
       {"rows_scaled", r.rows_scaled},
       {"saturations", r.saturations},
       {"gathered_on", r.gathered_on},
       {"gather_seconds", r.gather_seconds},
       {"row_bytes", r.row_bytes},
       {"link", {{"bytes_sent", r.link.bytes_sent}, {"bytes_received", r.link.bytes_received}, {"requests", r.link.requests}}}};
}

void from_json(const nlohmann::json& j, ElementsReport& r) {
  j.at("per_side").get_to(r.per_side);
  j.at("elements").get_to(r.elements);
  j.at("patches").get_to(r.patches);
  j.at("rows_seconds").get_to(r.rows_seconds);
  j.at("rows_cache").get_to(r.rows_cache);
  j.at("pairs").get_to(r.pairs);
  j.at("pairs_traced").get_to(r.pairs_traced);
  j.at("rays").get_to(r.rays);
  j.at("max_row_sum").get_to(r.max_row_sum);
  j.at("zero_fraction").get_to(r.zero_fraction);
  j.at("rows_scaled").get_to(r.rows_scaled);
  j.at("saturations").get_to(r.saturations);
  j.at("gathered_on").get_to(r.gathered_on);
  j.at("gather_seconds").get_to(r.gather_seconds);
  j.at("row_bytes").get_to(r.row_bytes);
  const nlohmann::json& l = j.at("link");
  l.at("bytes_sent").get_to(r.link.bytes_sent);
  l.at("bytes_received").get_to(r.link.bytes_received);
  l.at("requests").get_to(r.link.requests);
}

}  // namespace radbake::bake
