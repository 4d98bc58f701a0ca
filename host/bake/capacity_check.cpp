#include "bake/capacity_check.h"

#include <cmath>
#include <sstream>

namespace radbake::bake {

double patch_size_for(double area, std::size_t patches) {
  if (patches == 0 || area <= 0) return 0;
  const double size = std::sqrt(area / static_cast<double>(patches));
  const double unit = std::pow(10.0, std::floor(std::log10(size)) - 2);  // the third significant digit
  return std::ceil(size / unit) * unit;
}

void check_capacity(const protocol::HelloReply& target, const scene::PatchMesh& mesh, TargetMode mode) {
  try {
    choose_mode(target, mesh.patches.size(), static_cast<std::uint8_t>(mesh.channel_count()), mode);
  } catch (const CapacityError& e) {
    double area = 0;
    for (const scene::Patch& p : mesh.patches) area += p.area;
    std::ostringstream what;
    what << e.what() << " (the mesh's count, before the cull)";
    if (e.largest_fit != 0)
      what << ": use --patch-size " << patch_size_for(area, e.largest_fit) << " or more (about " << e.largest_fit
           << " patches over the scene's " << area << " units²; this bake's is " << mesh.patch_size << ")";
    if (e.needed_bytes != 0)
      what << (e.largest_fit != 0 ? ", or" : ": use") << " a board with " << e.needed_bytes << " bytes of arena";
    throw CapacityError(what.str(), e.needed_bytes, e.arena_bytes, e.largest_fit);
  }
}

}  // namespace radbake::bake
