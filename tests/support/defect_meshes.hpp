#pragma once
// Meshes with the defects of the public hull meshes that design tools exported and floodline rejected
// (issue: real meshes). Shared by the hull tests and the command-line tests.
#include <cmath>
#include <stdexcept>

#include "floodline/hull/mesh.hpp"
#include "test_hulls.hpp"

namespace floodline::testing {

inline hull::WigleyParameters wigley_params() {
  hull::WigleyParameters p;
  p.stations = 41;
  p.waterlines = 21;
  return p;
}

// The Wigley hull with its deck-edge vertex at the station aft of the stem pushed across the centreplane
// to beyond the starboard side: the triangles that meet there pass through the starboard shell, at the
// stem top, far above the waterline (as in the 142 m combatant's mesh).
inline hull::TriangleMesh stem_top_fold() {
  hull::TriangleMesh m = hull::make_wigley_mesh(wigley_params());
  const double L = 100.0, D = 10.0;
  std::size_t best = 0;
  double best_x = -1.0;
  for (std::size_t i = 0; i < m.vertices.size(); ++i) {
    const auto& v = m.vertices[i];
    if (std::abs(v.z() - D) < 1e-9 && v.y() > 1e-6 && v.x() < L - 1e-6 && v.x() > best_x) {
      best_x = v.x();
      best = i;
    }
  }
  m.vertices[best].y() = -3.0 * m.vertices[best].y() - 0.2;
  return m;
}

// A zero-area flap on the centreplane: a triangle on a keel edge and that edge's midpoint, so the edge is
// shared by three triangles (as in the 230 m container ship's mesh).
inline hull::TriangleMesh centreplane_flap() {
  hull::TriangleMesh m = hull::make_wigley_mesh(wigley_params());
  for (const auto& t : m.triangles)
    for (int k = 0; k < 3; ++k) {
      const auto a = static_cast<std::size_t>(t[k]), b = static_cast<std::size_t>(t[(k + 1) % 3]);
      const auto& pa = m.vertices[a];
      const auto& pb = m.vertices[b];
      if (pa.y() == 0.0 && pb.y() == 0.0 && pa.z() == 0.0 && pb.z() == 0.0 && pa.x() > 40 && pa.x() < 60) {
        m.vertices.push_back(0.5 * (pa + pb));
        m.triangles.push_back({t[k], t[(k + 1) % 3], static_cast<std::int32_t>(m.vertices.size() - 1)});
        return m;
      }
    }
  throw std::logic_error("no keel edge found");
}

// A box hull 100 x 20 x 10 m exported as two closed halves whose centreplane faces overlap, each half's
// triangulated differently (coplanar overlapping faces on the centreplane).
inline hull::TriangleMesh two_halves() {
  return joined(grid_box({0, 0, 0}, {100, 10, 10}, {8, 2, 4}),
                grid_box({0, -10, 0}, {100, 0, 10}, {5, 3, 3}));
}

}  // namespace floodline::testing
