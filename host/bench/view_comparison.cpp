#include "bench/view_comparison.h"

#include <stdexcept>

#include "image/image.h"
#include "render/choose_camera.h"
#include "render/view_triangles.h"

namespace radbake::bench {

render::ViewCamera ViewComparison::default_camera() const {
  const std::vector<render::ViewTriangle> triangles = render::view_triangles(reference_.scene, reference_.mesh);
  return render::choose_camera(reference_.scene, reference_.mesh, triangles, std::nullopt, 1.0).camera;
}

const RenderedView& ViewComparison::reference_view(const render::ViewCamera& camera, int width, int height) {
  const std::string key = render::to_string(camera) + " " + std::to_string(width) + "x" + std::to_string(height);
  auto found = views_.find(key);
  if (found == views_.end())
    found = views_.emplace(key, render_field_view(reference_.scene, reference_.mesh, reference_.radiosity, camera, width, height))
                .first;
  return found->second;
}

ViewDifference ViewComparison::compare(const image::LinearImage& view, const render::ViewCamera& camera,
                                       const std::filesystem::path& dir) {
  const RenderedView& ref = reference_view(camera, view.width, view.height);
  const ViewDifference d = view_difference(view, ref.image, ref.compared);
  std::filesystem::create_directories(dir);
  image::write_png_srgb(dir / kPictureName, difference_picture(view, ref.image, ref.compared), {1.0, image::ToneCurve::clamp});
  return d;
}

ViewDifference ViewComparison::compare_baked(const std::filesystem::path& dir, const bake::DisplayReport& display) {
  const image::LinearImage view = image::read_exr(dir / "view.exr");
  return compare(view, render::parse_camera(display.camera), dir);
}

}  // namespace radbake::bench
