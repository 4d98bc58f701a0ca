#include "formfactor/high/pair_scene.h"

namespace radbake::formfactor::high {
namespace {

std::vector<raycast::PreparedPatch> prepare(const FormFactorScene& scene) {
  std::vector<raycast::PreparedPatch> out;
  out.reserve(scene.patches.size());
  for (const PatchPolygon& p : scene.patches) out.emplace_back(p);
  return out;
}

}  // namespace

PairScene::PairScene(const FormFactorScene& scene, int threads)
    : scale(scene_diagonal(scene)),
      occlusion(scene, scale, threads),
      blockers(scene, kRelativeBlockerTolerance * scale),
      prepared(prepare(scene)) {}

}  // namespace radbake::formfactor::high
