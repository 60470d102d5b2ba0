#pragma once
// Private: surface moments of triangles (see detail::SurfaceMoments in hull.hpp).
#include <cmath>
#include <cstring>

#include "floodline/hull/hull.hpp"

namespace floodline::hull::detail {

inline void clear(SurfaceMoments& m) {
  std::memset(&m, 0, sizeof(m));
}

inline void add(SurfaceMoments& acc, const SurfaceMoments& m) {
  for (int j = 0; j < 3; ++j) acc.a0[j] += m.a0[j];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) acc.m1[i][j] += m.m1[i][j];
  for (int s = 0; s < 6; ++s)
    for (int j = 0; j < 3; ++j) acc.m2[s][j] += m.m2[s][j];
  acc.area += m.area;
}

// Adds the moments of the flat triangle (a, b, c), normal by the right-hand rule. Exact: over a triangle
// ∫ p_i dA = A·S_i/3 and ∫ p_i p_k dA = A/12·(Σ_v v_i v_k + S_i S_k) with S = a + b + c, and N dA = Nv/A dA.
inline void accumulate_triangle(SurfaceMoments& acc, const double* a, const double* b, const double* c) {
  const double e1[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  const double e2[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  const double nv[3] = {0.5 * (e1[1] * e2[2] - e1[2] * e2[1]), 0.5 * (e1[2] * e2[0] - e1[0] * e2[2]),
                        0.5 * (e1[0] * e2[1] - e1[1] * e2[0])};
  const double area = std::sqrt(nv[0] * nv[0] + nv[1] * nv[1] + nv[2] * nv[2]);
  const double s[3] = {a[0] + b[0] + c[0], a[1] + b[1] + c[1], a[2] + b[2] + c[2]};
  // Symmetric pairs in the order xx, yy, zz, xy, xz, yz.
  constexpr int pa[6] = {0, 1, 2, 0, 0, 1};
  constexpr int pb[6] = {0, 1, 2, 1, 2, 2};
  double q[6];
  for (int k = 0; k < 6; ++k) {
    const int i = pa[k], l = pb[k];
    q[k] = (a[i] * a[l] + b[i] * b[l] + c[i] * c[l] + s[i] * s[l]) * (1.0 / 12.0);
  }
  for (int j = 0; j < 3; ++j) {
    acc.a0[j] += nv[j];
    for (int i = 0; i < 3; ++i) acc.m1[i][j] += nv[j] * s[i] * (1.0 / 3.0);
    for (int k = 0; k < 6; ++k) acc.m2[k][j] += nv[j] * q[k];
  }
  acc.area += area;
}

// Adds the moments of a flat face's edge, i.e. of its triangle (o, a, b), whose vector area is area·σ e_k
// (signed: a fan over a face that is not convex has triangles of both orientations). The wetted area adds
// the signed area too, so a face's edges sum to its area.
inline void accumulate_face_edge(SurfaceMoments& acc, const FaceEdge& e) {
  const int k = e.axis;
  const double nv = e.sign * e.area;
  acc.a0[k] += nv;
  for (int i = 0; i < 3; ++i) acc.m1[i][k] += nv * e.s[i] * (1.0 / 3.0);
  for (int s = 0; s < 6; ++s) acc.m2[s][k] += nv * e.q[s] * (1.0 / 12.0);
  acc.area += e.area;
}

}  // namespace floodline::hull::detail
