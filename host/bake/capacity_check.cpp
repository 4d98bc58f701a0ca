#include "bake/capacity_check.h"

#include <cmath>
#include <sstream>

namespace radbake::bake {
namespace {

double round_up_3_digits(double x) {
  const double unit = std::pow(10.0, std::floor(std::log10(x)) - 2);  // the third significant digit
  return std::ceil(x / unit - 1e-9) * unit;                           // an exact 3-digit value stays
}

constexpr int kMaxSteps = 200;  // 1.05^200: a patch size 17,000 times the area's estimate

}  // namespace

double patch_size_for(double area, std::size_t patches) {
  if (patches == 0 || area <= 0) return 0;
  return round_up_3_digits(std::sqrt(area / static_cast<double>(patches)));
}

std::optional<FittingSize> fitting_patch_size(const scene::Scene& scene, double area, std::size_t patches) {
  double size = patch_size_for(area, patches);
  if (size == 0) return std::nullopt;
  // The mesher gives each surface whole rows of patches, so more than the area's estimate: mesh
  // and see (each mesh has fewer patches than the one refused, so costs less).
  for (int step = 0; step < kMaxSteps; ++step, size = round_up_3_digits(size * 1.05)) {
    const std::size_t n = scene::mesh_scene(scene, {size}).patches.size();
    if (n <= patches) return FittingSize{size, n};
  }
  return std::nullopt;
}

void check_capacity(const protocol::HelloReply& target, const scene::Scene& scene, const scene::PatchMesh& mesh,
                    TargetMode mode) {
  try {
    choose_mode(target, mesh.patches.size(), static_cast<std::uint8_t>(mesh.channel_count()), mode);
  } catch (const CapacityError& e) {
    double area = 0;
    for (const scene::Patch& p : mesh.patches) area += p.area;
    std::ostringstream what;
    what << e.what() << " (the mesh's count, before the cull)";
    const std::optional<FittingSize> fit = fitting_patch_size(scene, area, e.largest_fit);
    if (fit)
      what << ": use --patch-size " << fit->patch_size << " (" << fit->patches << " patches; this bake's " << mesh.patch_size
           << " gives " << mesh.patches.size() << ")";
    if (e.needed_bytes != 0) what << (fit ? ", or" : ": use") << " a board with " << e.needed_bytes << " bytes of arena";
    throw CapacityError(what.str(), e.needed_bytes, e.arena_bytes, e.largest_fit);
  }
}

}  // namespace radbake::bake
