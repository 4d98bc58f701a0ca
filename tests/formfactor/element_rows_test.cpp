// The two-level solve's form factors (formfactor/element_rows.h): element rows add up to the exact
// patch-to-patch factor (the contour integral is additive), the patch matrix made from them is
// reciprocal, and in a closed box every element's row sums to 1.
#include "formfactor/element_rows.h"

#include <gtest/gtest.h>

#include "formfactor/exact/polygon_to_polygon.h"
#include "formfactor/from_mesh.h"
#include "scene/elements.h"

namespace radbake::formfactor {
namespace {

// A closed unit cube, each face one quad patch facing in.
scene::PatchMesh cube() {
  scene::PatchMesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  // Counter-clockwise seen from inside the cube.
  const std::vector<std::array<int, 4>> faces = {{0, 1, 2, 3}, {4, 7, 6, 5}, {0, 4, 5, 1},
                                                 {3, 2, 6, 7}, {0, 3, 7, 4}, {1, 5, 6, 2}};
  const std::vector<glm::dvec3> normals = {{0, 0, 1}, {0, 0, -1}, {0, 1, 0}, {0, -1, 0}, {1, 0, 0}, {-1, 0, 0}};
  m.vertex_surface.assign(8, 0);
  for (std::size_t f = 0; f < faces.size(); ++f) {
    scene::Patch p;
    p.vertices = faces[f];
    p.vertex_count = 4;
    p.area = 1;
    p.normal = normals[f];
    glm::dvec3 c{0.0};
    for (int v : faces[f]) c += m.positions[static_cast<std::size_t>(v)] / 4.0;
    p.centroid = c;
    m.patches.push_back(p);
  }
  return m;
}

struct TwoLevels {
  scene::PatchMesh patches = cube();
  scene::ElementMesh elements;
  FormFactorScene patch_scene, element_scene;
  ElementRows rows;
  explicit TwoLevels(int k) : elements(scene::subdivide_patches(patches, k)) {
    patch_scene = form_factor_scene(patches);
    element_scene = form_factor_scene(elements.mesh);
    ElementRowOptions o;
    o.samples_per_pair = 4;
    o.threads = 2;
    rows = element_form_factors(patch_scene, element_scene.patches, elements.parent, o);
  }
};

TEST(ElementRows, EveryRowOfAClosedBoxSumsToOne) {
  const TwoLevels t(3);
  for (int e = 0; e < t.rows.element_count; ++e) {
    double sum = 0;
    for (int s = 0; s < t.rows.patch_count; ++s) sum += t.rows(e, s);
    EXPECT_NEAR(sum, 1.0, 1e-9) << "element " << e;
    EXPECT_EQ(t.rows(e, t.elements.parent[static_cast<std::size_t>(e)]), 0.0);  // its own face: coplanar
  }
}

TEST(ElementRows, ElementRowsAddUpToTheExactPatchFactor) {
  const TwoLevels t(2);
  for (int p = 0; p < 6; ++p)
    for (int s = 0; s < 6; ++s) {
      if (p == s) continue;
      double sum = 0;
      for (int e = 0; e < t.rows.element_count; ++e)
        if (t.elements.parent[static_cast<std::size_t>(e)] == p)
          sum += t.element_scene.patches[static_cast<std::size_t>(e)].area * t.rows(e, s);
      const double exact = exact::area_form_factor(t.patch_scene.patches[static_cast<std::size_t>(p)].vertices,
                                                   t.patch_scene.patches[static_cast<std::size_t>(s)].vertices);
      EXPECT_NEAR(sum, exact, 1e-10) << p << " → " << s;
    }
}

TEST(ElementRows, ThePatchMatrixFromTheRowsIsReciprocal) {
  const TwoLevels t(3);
  const FormFactorMatrix f = patch_matrix_from_rows(t.rows, t.element_scene.patches, t.elements.parent, t.patch_scene);
  for (int p = 0; p < 6; ++p) {
    double row = 0;
    for (int s = 0; s < 6; ++s) {
      row += f(p, s);
      // Areas are all 1: A_p F_ps = A_s F_sp.
      EXPECT_NEAR(f(p, s), f(s, p), 1e-10) << p << ", " << s;
    }
    EXPECT_NEAR(row, 1.0, 1e-9);
  }
  // Opposite faces of a unit cube: 0.19982 (Howell's catalogue, C-11).
  EXPECT_NEAR(f(0, 1), 0.199825, 1e-5);
}

TEST(ElementRows, AParentOutOfRangeIsRefused) {
  const TwoLevels t(1);
  std::vector<int> parent = t.elements.parent;
  parent[0] = 6;
  EXPECT_THROW(element_form_factors(t.patch_scene, t.element_scene.patches, parent), std::invalid_argument);
}

}  // namespace
}  // namespace radbake::formfactor
