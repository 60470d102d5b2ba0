// Flat faces integrated as polygons (hull.hpp, detail::FaceEdge) against the same faces integrated as the
// mesh's triangles: the two are the same integrals summed in another order, so every immersed integral agrees
// to round-off at every plane — a convex face (a hull section's cap), a face that is not convex (two
// waterline chords at once), faces the plane crosses at a vertex, and a face lying in or almost in the plane.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "flat_faces.hpp"
#include "floodline/hull/hull.hpp"
#include "floodline/hull/hydrostatics.hpp"
#include "floodline/hull/mesh.hpp"

namespace fh = floodline::hull;
using floodline::testing::compare_random_planes;
using floodline::testing::expect_same;

namespace {

using Section = std::vector<std::array<double, 2>>;  // (y, z), counter-clockwise seen from +x
using Caps = std::vector<std::array<int, 3>>;        // triangulation of the section, counter-clockwise

using Boundary =
    std::vector<std::array<int, 2>>;  // the section's directed boundary edges, region on the left

// A prism x ∈ [0, length] over `section`, its two end caps triangulated by `caps` (flat faces x = const),
// its sides one quad (two triangles) per boundary edge (by default the section's outline, in order).
fh::TriangleMesh prism(const Section& section, const Caps& caps, double length, Boundary boundary = {}) {
  fh::TriangleMesh m;
  const int n = static_cast<int>(section.size());
  if (boundary.empty())
    for (int i = 0; i < n; ++i) boundary.push_back({i, (i + 1) % n});
  for (const double x : {0.0, length})
    for (const auto& p : section) m.vertices.emplace_back(x, p[0], p[1]);
  for (const auto& t : caps) {
    m.triangles.push_back({n + t[0], n + t[1], n + t[2]});  // x = length, normal +x
    m.triangles.push_back({t[0], t[2], t[1]});              // x = 0, normal -x
  }
  for (const auto& [i, j] : boundary) {
    m.triangles.push_back({i, j, n + j});
    m.triangles.push_back({i, n + j, n + i});
  }
  if (fh::enclosed_volume_m3(m) < 0)
    for (auto& t : m.triangles) std::swap(t[1], t[2]);
  return m;
}

Caps fan(int n) {
  Caps c;
  for (int i = 1; i + 1 < n; ++i) c.push_back({0, i, i + 1});
  return c;
}

// A ship-like section: flat bottom, round bilge and flared sides up to a flat deck (convex, 26 vertices).
Section ship_section() {
  Section s;
  constexpr double pi = 3.14159265358979323846;
  for (int i = 0; i <= 12; ++i) {  // starboard, keel to deck
    const double a = -0.5 * pi + 0.5 * pi * i / 12.0;
    s.push_back({6.0 + 2.0 * std::cos(a) + 0.05 * i, 2.0 + 2.0 * std::sin(a) + 0.6 * i});
  }
  const std::size_t half = s.size();
  for (std::size_t i = half; i-- > 0;) s.push_back({-s[i][0], s[i][1]});
  return s;
}

// A U (not convex): a waterline across both posts cuts the face in two chords.
Section u_section() {
  return {{-5, 0}, {5, 0}, {5, 6}, {3, 6}, {3, 2}, {-3, 2}, {-3, 6}, {-5, 6}};
}
Caps u_caps() {
  return {{0, 1, 4}, {1, 2, 4}, {2, 3, 4}, {0, 4, 5}, {0, 5, 7}, {5, 6, 7}};
}

}  // namespace

TEST(FlatFaces, ConvexCapsAgreeWithTheirTriangles) {
  const Section s = ship_section();
  const fh::TriangleMesh m = prism(s, fan(static_cast<int>(s.size())), 30.0);
  EXPECT_GT(compare_random_planes(m, 2000, fh::particulars_from_extent(m)), 0u);
}

TEST(FlatFaces, ACapThatIsNotConvexAgreesWithItsTriangles) {
  const fh::TriangleMesh m = prism(u_section(), u_caps(), 12.0);
  EXPECT_GT(compare_random_planes(m, 2000, fh::particulars_from_extent(m)), 0u);
}

TEST(FlatFaces, ACapWithAHoleAgreesWithItsTriangles) {
  // A square tube: each cap is a ring, bounded by two loops (outer counter-clockwise, inner clockwise).
  const Section s = {{-5, 0}, {5, 0}, {5, 10}, {-5, 10}, {-2, 3}, {2, 3}, {2, 7}, {-2, 7}};
  Caps caps;
  Boundary boundary;
  for (int i = 0; i < 4; ++i) {
    const int j = (i + 1) % 4;
    caps.push_back({i, j, 4 + j});
    caps.push_back({i, 4 + j, 4 + i});
    boundary.push_back({i, j});
    boundary.push_back({4 + j, 4 + i});
  }
  const fh::TriangleMesh m = prism(s, caps, 20.0, boundary);
  EXPECT_NEAR(fh::enclosed_volume_m3(m), 20.0 * (100.0 - 16.0), 1e-9);
  EXPECT_GT(compare_random_planes(m, 2000, fh::particulars_from_extent(m)), 0u);
}

TEST(FlatFaces, CapsWhoseTrianglesDoNotShareVertexNumbers) {
  // The same cap with its fan's apex stored twice (two vertex numbers, one position) for half of the fan:
  // the face falls into two pieces whose seams are boundary edges of both, run both ways. Their terms cancel.
  const Section s = ship_section();
  fh::TriangleMesh m = prism(s, fan(static_cast<int>(s.size())), 30.0);
  const auto apex = static_cast<std::int32_t>(s.size());  // vertex 0 of the x = length cap
  m.vertices.push_back(m.vertices[static_cast<std::size_t>(apex)]);
  const auto twin = static_cast<std::int32_t>(m.vertices.size() - 1);
  int moved = 0;
  for (auto& t : m.triangles) {
    const bool on_cap = m.vertices[static_cast<std::size_t>(t[0])].x() == 30.0 &&
                        m.vertices[static_cast<std::size_t>(t[1])].x() == 30.0 &&
                        m.vertices[static_cast<std::size_t>(t[2])].x() == 30.0;
    if (!on_cap || moved >= 12) continue;
    for (auto& v : t)
      if (v == apex) {
        v = twin;
        ++moved;
      }
  }
  ASSERT_EQ(moved, 12);
  EXPECT_GT(compare_random_planes(m, 1000, fh::particulars_from_extent(m)), 0u);
}

TEST(FlatFaces, OnlyFacesOfThreeOrMoreTrianglesBecomePolygons) {
  const Section s = ship_section();
  const fh::TriangleMesh m = prism(s, fan(static_cast<int>(s.size())), 30.0);
  const fh::Hull h(m, fh::particulars_from_extent(m));
  // Two caps of 24 triangles become 2 × 26 boundary edges; the 26 side quads stay 52 triangles (the deck and
  // the flat bottom are axis-aligned quads of two triangles).
  EXPECT_EQ(h.face_edges().size(), 52u);
  EXPECT_EQ(h.corners().size(), 52u);
  const fh::Hull box(fh::make_box_mesh(10, 4, 3), {10, 4, 3, 5});
  EXPECT_TRUE(box.face_edges().empty());
}

TEST(FlatFaces, PlanesThroughVerticesAndAlongTheFaces) {
  // Waterplanes through cap vertices (a crossing exactly at a corner counts it dry on both edges), and
  // planes that contain a cap or are tilted from it by round-off (x = const planes: n = ±e_x, and a normal
  // 1e-17 from it), where the waterline's point x0 would lie far outside the face.
  const Section s = ship_section();
  const fh::TriangleMesh m = prism(s, fan(static_cast<int>(s.size())), 30.0);
  const fh::HullParticulars p = fh::particulars_from_extent(m);
  const fh::Hull polygons(m, p, fh::FlatFaces::as_polygons);
  const fh::Hull triangles(m, p, fh::FlatFaces::as_triangles);
  for (const double heel : {0.0, 0.3, 1.0})
    for (const auto& v : s) {
      const Eigen::Vector3d n = fh::attitude_normal(heel, 0.0);
      expect_same(polygons, triangles, n, n.dot(Eigen::Vector3d(0, v[0], v[1])),
                  "vertex plane heel " + std::to_string(heel) + " y " + std::to_string(v[0]) + " z " +
                      std::to_string(v[1]));
    }
  for (const double tilt : {0.0, 1e-17, -1e-17, 1e-12, 1e-6})
    for (const double x : {0.0, 30.0})
      for (const double sign : {1.0, -1.0}) {
        const Eigen::Vector3d n = Eigen::Vector3d(sign, tilt, 0.5 * tilt).normalized();
        const fh::ImmersedIntegrals in = fh::integrate_immersed(polygons, n, sign * x);
        EXPECT_TRUE(std::isfinite(in.volume_m3) && std::isfinite(in.waterplane_second_m4.sum()));
        const double gamma = std::abs(tilt) * std::sqrt(1.25);
        const double h_error = 16.0 * std::numeric_limits<double>::epsilon() * (30.0 + 10.0 + x);
        const double waterline_error = gamma > 0 ? std::min(h_error / gamma, 30.0) : 0.0;
        expect_same(polygons, triangles, n, sign * x,
                    "cap plane, tilt " + std::to_string(tilt) + ", x " + std::to_string(x), waterline_error);
      }
}
