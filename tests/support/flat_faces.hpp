#pragma once
// Compares a mesh's immersed integrals with its flat faces integrated as polygons and as triangles
// (hull.hpp, FlatFaces): the same integrals summed another way, equal to round-off at every plane.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include "floodline/hull/hull.hpp"
#include "floodline/hull/hydrostatics.hpp"

namespace floodline::testing {

namespace fh = floodline::hull;

// `waterline_error_m`: how far round-off can move the waterline on a face the plane meets at a small angle
// γ (h's own round-off over γ); whatever is integrated over the waterplane moves with it, in either method.
inline void expect_same(const fh::Hull& polygons, const fh::Hull& triangles, const Eigen::Vector3d& n,
                        double offset, const std::string& where, double waterline_error_m = 0.0) {
  const fh::ImmersedIntegrals a = fh::integrate_immersed(polygons, n, offset);
  const fh::ImmersedIntegrals b = fh::integrate_immersed(triangles, n, offset);
  // Scales: the geometry's volume, its box's surface and longest side. Each sum has a few hundred terms of
  // at most those magnitudes (coordinates are about the box's centre, and a face's apex triangles stay within
  // the face's size), so round-off stays below a few hundred ε of the scale: 1e-13 (the example ships' hulls
  // and rooms measured ≤ 3.1e-15 in volume).
  const Eigen::Vector3d size = triangles.box_max() - triangles.box_min();
  const double l = size.maxCoeff(), volume = triangles.total_volume_m3();
  const double area = 2.0 * (size[0] * size[1] + size[1] * size[2] + size[0] * size[2]);
  constexpr double tol = 1e-13;
  const double cap = 2.0 * waterline_error_m * l;  // a strip of that width across the face, on both sides
  EXPECT_NEAR(a.volume_m3, b.volume_m3, tol * volume) << where;
  EXPECT_NEAR(a.waterplane_area_m2, b.waterplane_area_m2, tol * area + cap) << where;
  EXPECT_NEAR(a.wetted_area_m2, b.wetted_area_m2, tol * area + cap) << where;
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(a.volume_moment_m4[k], b.volume_moment_m4[k], tol * volume * l) << where << " k " << k;
    EXPECT_NEAR(a.waterplane_moment_m3[k], b.waterplane_moment_m3[k], (tol * area + cap) * l)
        << where << " k " << k;
    for (int j = 0; j < 3; ++j)
      EXPECT_NEAR(a.waterplane_second_m4(k, j), b.waterplane_second_m4(k, j), (tol * area + cap) * l * l)
          << where << " " << k << j;
  }
}

// Planes of every heel and trim, through the whole depth, on both meshes. Returns how many face edges the
// polygon Hull has (0: the mesh has no flat face of three triangles or more, and the comparison is trivial).
inline std::size_t compare_random_planes(const fh::TriangleMesh& mesh, int count,
                                         const fh::HullParticulars& p, const std::string& name = "") {
  const fh::Hull polygons(mesh, p, fh::FlatFaces::as_polygons);
  const fh::Hull triangles(mesh, p, fh::FlatFaces::as_triangles);
  EXPECT_TRUE(triangles.face_edges().empty());
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> heel(-1.4, 1.4), trim(-0.3, 0.3), u(0.0, 1.0);
  for (int i = 0; i < count; ++i) {
    const Eigen::Vector3d n = fh::attitude_normal(heel(rng), trim(rng));
    double lo = INFINITY, hi = -INFINITY;
    for (const auto& v : mesh.vertices) {
      lo = std::min(lo, n.dot(v));
      hi = std::max(hi, n.dot(v));
    }
    expect_same(polygons, triangles, n, lo + u(rng) * (hi - lo), name + " plane " + std::to_string(i));
  }
  return polygons.face_edges().size();
}

}  // namespace floodline::testing
