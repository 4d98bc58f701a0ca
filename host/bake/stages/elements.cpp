// The receiving elements of a two-level solve (bake/element_stage.h), when asked: every patch cut
// into k × k. They are geometry: k goes into the geometry key, and the folder's kept radiosity is
// then per element.
#include "bake/element_stage.h"
#include "bake/scene_stage.h"
#include "bake/stage.h"
#include "bake/stage_log.h"
#include "io/fnv1a.h"

namespace radbake::bake {
namespace {

StageOutcome elements(BakeContext& ctx) {
  const int k = ctx.options.elements;
  if (k == 1) return {.ran = false, .note = std::string(kStageOffNote) + "the patches are the elements"};
  const ElementedScene& e = ctx.artefacts.put(run_element_stage(ctx.artefacts.get<MeshedScene>().mesh, k));
  GeometryKey& key = ctx.artefacts.get_mutable<GeometryKey>();
  Fnv1a h;
  h.value(key.value);
  h.text("elements");
  h.value(k);
  key.value = h.h;
  key.patches = e.elements.mesh.patches.size();
  return {.note = std::to_string(key.patches) + " elements"};
}

const StageRegistration kRegistered{{.name = "elements", .phase = Phase::prepare, .order = 300, .run = elements}};

}  // namespace
}  // namespace radbake::bake
