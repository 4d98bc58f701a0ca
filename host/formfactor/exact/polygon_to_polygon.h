// The exact area-to-area form factor between two planar convex polygons without occluders: the
// double contour integral (Stokes' theorem applied twice to the area integral of cos θ_i cos θ_j / πr²)
//
//     A_i F_ij = (1/4π) Σ_p Σ_q (e_p·e_q) ∫_p ∫_q ln|P_p(s) − Q_q(t)|² ds dt
//
// over the edges p of i and q of j, each term from edge_pair_integral.h (closed form for parallel,
// collinear and shared edges; Gauss–Legendre over the outer edge otherwise).
//
// The contour form is exact only when each polygon lies wholly in front of the other's plane: it
// integrates the signed cosines, so a part behind would be subtracted instead of ignored. The part of
// each polygon behind the other's plane is therefore clipped away first (the pair's product of
// cosines is positive exactly on the product of the two clipped parts, because cos θ_i at a point of j
// depends only on that point's side of i's plane, and vice versa).
//
// Polygons: at least three vertices, planar, convex, counter-clockwise seen from the side they face.
#pragma once

#include <span>

#include <glm/vec3.hpp>

#include "formfactor/exact/edge_pair_integral.h"
#include "formfactor/exact/prepared_polygon.h"

namespace radbake::formfactor::exact {

// A_i F_ij, which equals A_j F_ji: the two orders run the very same arithmetic (the pair is put in a
// canonical order first), so reciprocity holds to the last bit and a pair needs computing once.
// 0 for coplanar polygons, polygons that see each other's backs, and ones wholly behind each other.
// Never negative (a rounding residue below 0 is returned as 0). std::invalid_argument for fewer than
// three vertices or a quadrature outside its ranges (order 1 … 64, min_ellipse > 1).
double area_form_factor(std::span<const glm::dvec3> i, std::span<const glm::dvec3> j, const ContourQuadrature& quadrature = {});

// The same for polygons prepared once: the form for building a matrix (on the Cornell shell it ran
// 2.7 times as fast as preparing both polygons on every call).
double area_form_factor(const PreparedPolygon& i, const PreparedPolygon& j, const ContourQuadrature& quadrature = {});

// F_ij, the fraction of what leaves i that reaches j: area_form_factor / A_i (0 when A_i is 0).
double form_factor(std::span<const glm::dvec3> emitter, std::span<const glm::dvec3> receiver,
                   const ContourQuadrature& quadrature = {});

}  // namespace radbake::formfactor::exact
