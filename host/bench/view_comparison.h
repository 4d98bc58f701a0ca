// Each point's view against the reference's view from the same camera (view_difference.h): the
// reference rendered once per camera the points use, a difference picture written beside each
// point's bake.
#pragma once

#include <filesystem>
#include <map>
#include <string>

#include "bake/display_stage.h"
#include "bench/double_solve.h"
#include "bench/reference_view.h"
#include "bench/view_difference.h"
#include "render/view_camera.h"

namespace radbake::bench {

class ViewComparison {
 public:
  explicit ViewComparison(const DoubleSolve& reference) : reference_(reference) {}

  // The camera a bake of this scene takes without --camera (the scene's, else the default view,
  // which depends on the scene's bounds only, so it is the same on every mesh).
  render::ViewCamera default_camera() const;

  // A baked point: its dir/view.exr against the reference from the camera its report's display
  // section names (the size is the view's own). Throws what reading the image or the camera throws.
  ViewDifference compare_baked(const std::filesystem::path& dir, const bake::DisplayReport& display);

  // A view rendered in the bench (the double solve's) from `camera`.
  ViewDifference compare(const image::LinearImage& view, const render::ViewCamera& camera, const std::filesystem::path& dir);

  // Writes the picture of the difference as dir/view-difference.png.
  static constexpr const char* kPictureName = "view-difference.png";

 private:
  const RenderedView& reference_view(const render::ViewCamera& camera, int width, int height);

  const DoubleSolve& reference_;
  std::map<std::string, RenderedView> views_;  // by camera text and size
};

}  // namespace radbake::bench
