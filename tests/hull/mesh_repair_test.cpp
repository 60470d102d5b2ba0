// Meshes as design tools export them (issue: real meshes): the defects of the two public hulls that were
// rejected — self-intersections at the stem top, a zero-area flap on the centreplane whose edge three
// triangles share, a hull exported as two halves whose centreplane faces overlap — are found with their
// places, and repair_mesh removes them without changing what lies below the waterplane.
#include <gtest/gtest.h>

#include "defect_meshes.hpp"
#include "floodline/base/error.hpp"
#include "floodline/hull/hull.hpp"
#include "floodline/hull/hydrostatics.hpp"
#include "floodline/hull/mesh.hpp"
#include "test_hulls.hpp"

namespace fh = floodline::hull;
namespace ft = floodline::testing;
using ft::centreplane_flap;
using ft::stem_top_fold;
using ft::two_halves;
using ft::wigley_params;

namespace {

fh::Hydrostatics at_draft(const fh::TriangleMesh& mesh, double draft, double heel_deg = 0.0) {
  fh::TriangleMesh m = mesh;
  fh::validate_hull_mesh(m, "test", nullptr);
  const fh::Hull h(m, {100, 20, 10, 50});
  return fh::hydrostatics(h, fh::Waterplane{draft, heel_deg * 3.14159265358979323846 / 180.0, 0.0},
                          fh::Environment{});
}

std::string first_error(fh::TriangleMesh m) {
  const auto c = fh::check_and_orient_mesh(m);
  return c.ok() ? std::string() : c.errors.front();
}

}  // namespace

TEST(MeshDefects, StemTopFoldIsNamedWithCoordinatesAndRepaired) {
  fh::TriangleMesh m = stem_top_fold();
  const std::string e = first_error(m);
  EXPECT_NE(e.find("intersects itself"), std::string::npos) << e;
  EXPECT_NE(e.find("1-based"), std::string::npos) << e;
  EXPECT_NE(e.find(" at ("), std::string::npos) << e;
  try {
    fh::TriangleMesh copy = m;
    fh::validate_hull_mesh(copy, "hull.stl", nullptr);
    FAIL() << "accepted a self-intersecting mesh";
  } catch (const floodline::MeshError& err) {
    EXPECT_NE(std::string(err.what()).find("repair: true"), std::string::npos) << err.what();
  }
  const fh::MeshRepair r = fh::repair_mesh(m, 1e-6);
  EXPECT_GT(r.self_intersections_before, 0u);
  EXPECT_EQ(r.self_intersections_after, 0u);
  EXPECT_TRUE(r.changed());
  EXPECT_EQ(first_error(m), "");
  // Below the waterplane nothing changed: the fold is at the deck (z = 10 m), the waterline at 6.25 m.
  const fh::TriangleMesh intact = fh::make_wigley_mesh(wigley_params());
  const auto a = at_draft(intact, 6.25), b = at_draft(m, 6.25);
  EXPECT_NEAR(b.volume_m3, a.volume_m3, 1e-9 * a.volume_m3);
  EXPECT_NEAR(b.kb_m, a.kb_m, 1e-9);
  EXPECT_NEAR(b.bmt_m, a.bmt_m, 1e-9);
  EXPECT_NEAR(b.lcb_m, a.lcb_m, 1e-9);
}

TEST(MeshDefects, CentreplaneFlapIsNamedAndRemoved) {
  fh::TriangleMesh m = centreplane_flap();
  const std::string e = first_error(m);
  EXPECT_NE(e.find("degenerate"), std::string::npos) << e;
  EXPECT_NE(e.find("triangle " + std::to_string(m.triangles.size())), std::string::npos) << e;  // 1-based
  const fh::MeshRepair r = fh::repair_mesh(m, 1e-6);
  EXPECT_EQ(r.degenerate_triangles_removed, 1u);
  EXPECT_EQ(first_error(m), "");
  const fh::TriangleMesh intact = fh::make_wigley_mesh(wigley_params());
  EXPECT_EQ(m.triangles.size(), intact.triangles.size());
  const auto a = at_draft(intact, 5.0, 10.0), b = at_draft(m, 5.0, 10.0);
  EXPECT_NEAR(b.volume_m3, a.volume_m3, 1e-9 * a.volume_m3);
  EXPECT_NEAR(b.kmt_m, a.kmt_m, 1e-9);
}

TEST(MeshDefects, ThreeTriangleEdgeIsNamedWhenNotDegenerate) {
  // A fin on the centreplane: a real (non-zero-area) triangle hanging off a keel edge.
  fh::TriangleMesh m = centreplane_flap();
  m.vertices.back().z() -= 0.5;
  const std::string e = first_error(m);
  EXPECT_NE(e.find("shared by 3 triangles"), std::string::npos) << e;
  EXPECT_NE(e.find("at ("), std::string::npos) << e;
}

TEST(MeshDefects, OverlappingHalvesAreUnited) {
  fh::TriangleMesh m = two_halves();
  EXPECT_NE(first_error(m).find("intersects itself"), std::string::npos) << first_error(m);
  const fh::MeshRepair r = fh::repair_mesh(m, 1e-6);
  EXPECT_EQ(r.components_united, 1u);
  EXPECT_NEAR(r.volume_before_m3, 20000.0, 1e-6);
  EXPECT_NEAR(r.volume_after_m3, 20000.0, 1e-6);
  EXPECT_EQ(first_error(m), "");
  // The union is the box: its hydrostatics are the box's to round-off, upright and heeled.
  for (double heel : {0.0, 20.0}) {
    const auto a = at_draft(fh::make_box_mesh(100, 20, 10), 6.0, heel), b = at_draft(m, 6.0, heel);
    EXPECT_NEAR(b.volume_m3, a.volume_m3, 1e-9 * a.volume_m3);
    EXPECT_NEAR(b.kb_m, a.kb_m, 1e-9);
    EXPECT_NEAR(b.tcb_m, a.tcb_m, 1e-9);
    EXPECT_NEAR(b.kmt_m, a.kmt_m, 1e-8);
  }
}

TEST(MeshDefects, SmallGapsAreWeldedAndDuplicatesRemoved) {
  fh::TriangleMesh m = fh::make_wigley_mesh(wigley_params());
  // Every triangle with vertices of its own, moved by up to 1e-7 m: the file of a tool that writes
  // triangles one by one with rounded coordinates.
  fh::TriangleMesh soup;
  int n = 0;
  for (const auto& t : m.triangles) {
    std::array<std::int32_t, 3> nt{};
    for (int k = 0; k < 3; ++k) {
      Eigen::Vector3d p = m.vertices[static_cast<std::size_t>(t[k])];
      p.x() += 1e-7 * ((n++ % 3) - 1);
      soup.vertices.push_back(p);
      nt[k] = static_cast<std::int32_t>(soup.vertices.size() - 1);
    }
    soup.triangles.push_back(nt);
  }
  soup.triangles.push_back(soup.triangles[7]);  // the same triangle twice
  EXPECT_NE(first_error(soup), "");
  const fh::MeshRepair r = fh::repair_mesh(soup, 1e-5);
  EXPECT_GT(r.vertices_welded, 0u);
  EXPECT_EQ(r.duplicate_triangles_removed, 1u);
  EXPECT_EQ(first_error(soup), "");
  EXPECT_EQ(soup.triangles.size(), m.triangles.size());
  const auto a = at_draft(m, 6.25), b = at_draft(soup, 6.25);
  EXPECT_NEAR(b.volume_m3, a.volume_m3, 1e-5 * a.volume_m3);
}

TEST(MeshDefects, RepairOfAGoodMeshChangesNothing) {
  fh::TriangleMesh m = fh::make_wigley_mesh(wigley_params());
  const fh::TriangleMesh before = m;
  const fh::MeshRepair r = fh::repair_mesh(m, 1e-6);
  EXPECT_FALSE(r.changed());
  EXPECT_EQ(m.triangles.size(), before.triangles.size());
  const auto a = at_draft(before, 6.25, 15.0), b = at_draft(m, 6.25, 15.0);
  EXPECT_DOUBLE_EQ(b.volume_m3, a.volume_m3);
}

TEST(MeshDefects, RepairIsDeterministic) {
  fh::TriangleMesh a = stem_top_fold(), b = stem_top_fold();
  fh::repair_mesh(a, 1e-6);
  fh::repair_mesh(b, 1e-6);
  ASSERT_EQ(a.vertices.size(), b.vertices.size());
  ASSERT_EQ(a.triangles, b.triangles);
  for (std::size_t i = 0; i < a.vertices.size(); ++i) EXPECT_EQ(a.vertices[i], b.vertices[i]);
}

TEST(MeshFrame, MillimetresZDownStarboardAndAnOriginGiveTheShipAxesMesh) {
  const fh::TriangleMesh ship = fh::make_wigley_mesh(wigley_params());
  // The file: mm, x aft from a point 5 m forward of the FP, y to starboard, z down from 12 m above the keel.
  fh::TriangleMesh file = ship;
  for (auto& v : file.vertices) v = Eigen::Vector3d(105.0 - v.x(), -v.y(), 12.0 - v.z()) * 1000.0;
  for (auto& t : file.triangles) std::swap(t[1], t[2]);  // the mirror does not change the outward sense...
  // ...three flips are a mirror, so the file's winding as the tool writes it is outward in its own frame.
  fh::MeshFrame f;
  f.metres_per_unit = 0.001;
  f.x_forward = false;
  f.y_port = false;
  f.z_up = false;
  f.origin_m = {105.0, 0.0, 12.0};
  fh::to_ship_axes(file, f);
  ASSERT_EQ(file.vertices.size(), ship.vertices.size());
  for (std::size_t i = 0; i < ship.vertices.size(); ++i)
    EXPECT_LT((file.vertices[i] - ship.vertices[i]).norm(), 1e-9);
  EXPECT_EQ(file.triangles, ship.triangles);
}

TEST(MeshDefects, NestedPartsAreRejectedSideBySidePartsAccepted) {
  // #19 item 6: a box holding a second outward box (winding number 2 inside) crashed the carving and
  // counted its volume twice (Cb 1.24); an inner shell facing inwards is a cavity (winding 0). Both are
  // refused; two boxes side by side (a catamaran's demihulls) are a hull.
  const fh::TriangleMesh outer = ft::grid_box({0, -10, 0}, {100, 10, 10}, {2, 2, 2});
  const fh::TriangleMesh inner = ft::grid_box({40, -2, 2}, {60, 2, 6}, {1, 1, 1});
  std::string e = first_error(ft::joined(outer, inner));
  EXPECT_NE(e.find("inside another"), std::string::npos) << e;
  fh::TriangleMesh cavity = inner;
  for (auto& t : cavity.triangles) std::swap(t[1], t[2]);
  e = first_error(ft::joined(outer, cavity));
  EXPECT_NE(e.find("inside another"), std::string::npos) << e;
  const fh::TriangleMesh twin = ft::joined(ft::grid_box({0, -10, 0}, {100, -4, 10}, {2, 2, 2}),
                                           ft::grid_box({0, 4, 0}, {100, 10, 10}, {2, 2, 2}));
  EXPECT_EQ(first_error(twin), "");
  EXPECT_NEAR(fh::enclosed_volume_m3(twin), 2 * 100 * 6 * 10, 1e-9);
}
