// Which solved surfaces share a lightmap chart. A curved surface arrives as many planar surfaces
// (a UV sphere: one per triangle, since no two are coplanar); one chart each would leave a
// gutter round every triangle and a seam at every edge. Grouping: from the first surface not yet
// charted, grow over surfaces of the same material that share a vertex with the chart (breadth
// first, in surface order), taking one while every member's normal — its own included — stays
// within `cone_degrees` of the chart's area-weighted mean normal. Projected along that mean, the
// members are then drawn with at least cos(cone) of the density, facing the same way. Walls 90°
// apart stay apart, and so do surfaces of two materials (a light in its ceiling), where radiosity
// jumps and a shared chart would filter one into the other.
//
// A chart of a surface folded over itself within the cone (a spiral ramp seen from above) would
// overlap itself: not detected here.
#pragma once

#include <vector>

#include "scene/mesher.h"

namespace radbake::lightmap {

// Each chart's surfaces (ascending), charts in order of their first surface; surfaces without
// patches appear in none. cone_degrees 0: each surface alone (so do surfaces meeting at 0°).
std::vector<std::vector<int>> group_chart_surfaces(const scene::PatchMesh& mesh, double cone_degrees);

}  // namespace radbake::lightmap
