// Properties that must hold for every hull fixture (conventions.md §9): Archimedes balance at the found
// equilibrium, symmetric hulls float upright, GZ odd in heel, invariance to translation and
// re-triangulation, a levelled liquid the least potential energy of its volume.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <vector>

#include "floodline/hull/equilibrium.hpp"
#include "floodline/hull/hydrostatics.hpp"
#include "test_hulls.hpp"

namespace fh = floodline::hull;
namespace ft = floodline::testing;

namespace {
constexpr double kDeg = 3.14159265358979323846 / 180.0;

struct Fixture {
  const char* name;
  std::function<fh::TriangleMesh()> mesh;
  double draft_m, kg_m;
};

std::vector<Fixture> fixtures() {
  return {
      {"box", [] { return fh::make_box_mesh(100, 20, 10); }, 5.0, 6.0},
      {"wigley", [] { return fh::make_wigley_mesh({}); }, 6.25, 4.0},
      {"transom", [] { return fh::loft_stations(ft::transom_stations()); }, 6.0, 5.5},
  };
}

fh::Hull make(const fh::TriangleMesh& m) {
  return fh::Hull(m, fh::particulars_from_extent(m));
}

// Mass of the fixture at its draft, G on the vertical through B (so level equilibrium exists for symmetric
// hulls).
fh::MassProperties mass_at_draft(const fh::Hull& hull, const Fixture& f) {
  const fh::Hydrostatics h = fh::hydrostatics(hull, {f.draft_m, 0.0, 0.0}, {});
  return {h.displacement_t, {h.lcb_m, 0.0, f.kg_m}};
}

}  // namespace

class HullProperties : public ::testing::TestWithParam<Fixture> {};

TEST_P(HullProperties, ArchimedesBalanceAtEquilibrium) {
  const Fixture& f = GetParam();
  const fh::Hull hull = make(f.mesh());
  for (const double tcg : {0.0, 0.4}) {
    fh::MassProperties m = mass_at_draft(hull, f);
    m.centre_of_gravity_m[0] -= 1.5;  // trims as well
    m.centre_of_gravity_m[1] = tcg;   // heels as well
    const fh::Equilibrium e = fh::solve_equilibrium(hull, m, {});
    ASSERT_EQ(e.status, fh::EquilibriumStatus::converged) << f.name;
    const Eigen::Vector3d n = fh::attitude_normal(e.attitude.heel_rad, e.attitude.trim_angle_rad);
    const fh::ImmersedIntegrals in = fh::integrate_immersed(hull, n, e.attitude.offset_m);
    EXPECT_NEAR(in.volume_m3 * 1.025, m.displacement_t, 1e-9 * m.displacement_t) << f.name;
    // B on the vertical through G: (B - G) × n = 0.
    const Eigen::Vector3d bg = in.volume_moment_m4 / in.volume_m3 - m.centre_of_gravity_m;
    EXPECT_LT(bg.cross(n).norm(), 1e-9 * hull.particulars().length_m) << f.name;
    EXPECT_GT(e.gm_m, 0.0) << f.name;
  }
}

TEST_P(HullProperties, SymmetricHullFloatsUpright) {
  const Fixture& f = GetParam();
  const fh::Hull hull = make(f.mesh());
  const fh::Equilibrium e = fh::solve_equilibrium(hull, mass_at_draft(hull, f), {});
  ASSERT_EQ(e.status, fh::EquilibriumStatus::converged);
  EXPECT_NEAR(e.attitude.heel_rad, 0.0, 1e-12) << f.name;
  EXPECT_NEAR(e.waterplane.draft_m, f.draft_m, 1e-9) << f.name;
  EXPECT_NEAR(e.waterplane.trim_m, 0.0, 1e-9) << f.name;
}

TEST_P(HullProperties, GzIsOddInHeel) {
  const Fixture& f = GetParam();
  const fh::Hull hull = make(f.mesh());
  const fh::MassProperties m = mass_at_draft(hull, f);
  for (double deg : {5.0, 15.0, 30.0, 50.0, 75.0, 90.0, 120.0}) {
    const fh::GzPoint a = fh::gz_at_heel(hull, m, deg * kDeg, {});
    const fh::GzPoint b = fh::gz_at_heel(hull, m, -deg * kDeg, {});
    ASSERT_EQ(a.status, fh::EquilibriumStatus::converged) << f.name << " " << deg;
    ASSERT_EQ(b.status, fh::EquilibriumStatus::converged) << f.name << " " << -deg;
    EXPECT_NEAR(a.gz_m, -b.gz_m, 1e-9) << f.name << " " << deg;
    EXPECT_NEAR(a.attitude.trim_angle_rad, b.attitude.trim_angle_rad, 1e-9) << f.name << " " << deg;
  }
}

TEST_P(HullProperties, InvariantUnderTranslation) {
  const Fixture& f = GetParam();
  const fh::TriangleMesh m = f.mesh();
  const fh::Hull a = make(m);
  const Eigen::Vector3d d(731.25, -48.5, 113.0);
  const fh::Hull b(ft::translated(m, d), a.particulars());  // same particulars: plane moved by hand below
  for (double deg : {0.0, 20.0, 60.0}) {
    const Eigen::Vector3d n = fh::attitude_normal(deg * kDeg, 0.01);
    const double c = n.dot(Eigen::Vector3d(50, 0, f.draft_m));
    const fh::ImmersedIntegrals ia = fh::integrate_immersed(a, n, c);
    const fh::ImmersedIntegrals ib = fh::integrate_immersed(b, n, c + n.dot(d));
    const double v = ia.volume_m3, s = a.particulars().length_m;
    EXPECT_NEAR(ib.volume_m3, v, 1e-9 * v) << f.name;
    EXPECT_LT((ib.volume_moment_m4 / ib.volume_m3 - d - ia.volume_moment_m4 / v).norm(), 1e-9 * s) << f.name;
    EXPECT_NEAR(ib.waterplane_area_m2, ia.waterplane_area_m2, 1e-9 * ia.waterplane_area_m2) << f.name;
    const Eigen::Vector3d fa = ia.waterplane_moment_m3 / ia.waterplane_area_m2;
    const Eigen::Vector3d fb = ib.waterplane_moment_m3 / ib.waterplane_area_m2;
    EXPECT_LT((fb - d - fa).norm(), 1e-9 * s) << f.name;
    const Eigen::Matrix3d ca = ia.waterplane_second_m4 - ia.waterplane_area_m2 * fa * fa.transpose();
    const Eigen::Matrix3d cb = ib.waterplane_second_m4 - ib.waterplane_area_m2 * fb * fb.transpose();
    EXPECT_LT((ca - cb).norm(), 1e-9 * ca.norm()) << f.name;
  }
}

TEST_P(HullProperties, InvariantUnderRetriangulation) {
  const Fixture& f = GetParam();
  const fh::TriangleMesh m = f.mesh();
  const fh::Hull a = make(m);
  const fh::Hull b(ft::refined(m), a.particulars());
  for (double deg : {0.0, 25.0, 70.0}) {
    const fh::Hydrostatics ha = fh::hydrostatics(a, {f.draft_m, deg * kDeg, 0.7}, {});
    const fh::Hydrostatics hb = fh::hydrostatics(b, {f.draft_m, deg * kDeg, 0.7}, {});
    for (auto [x, y] : {std::pair{ha.volume_m3, hb.volume_m3},
                        {ha.lcb_m, hb.lcb_m},
                        {ha.tcb_m, hb.tcb_m},
                        {ha.kb_m, hb.kb_m},
                        {ha.waterplane_area_m2, hb.waterplane_area_m2},
                        {ha.lcf_m, hb.lcf_m},
                        {ha.bmt_m, hb.bmt_m},
                        {ha.bml_m, hb.bml_m},
                        {ha.wetted_area_m2, hb.wetted_area_m2},
                        {ha.midship_area_m2, hb.midship_area_m2}})
      EXPECT_NEAR(x, y, 1e-9 * std::max(1.0, std::abs(x))) << f.name << " heel " << deg;
  }
}

TEST_P(HullProperties, VolumeIsMonotoneInDraftAndReachesTheWholeHull) {
  const Fixture& f = GetParam();
  const fh::Hull hull = make(f.mesh());
  double prev = -1.0;
  for (double t = -1.0; t <= hull.box_max()[2] + 1.0; t += 0.25) {
    const fh::Hydrostatics h = fh::hydrostatics(hull, {t, 0.0, 0.0}, {});
    EXPECT_GE(h.volume_m3, prev - 1e-9);
    prev = h.volume_m3;
  }
  EXPECT_NEAR(prev, hull.total_volume_m3(), 1e-9 * prev);
  // dV/dT = Awp: central difference agrees with the exact waterplane area.
  const double dt = 1e-4;
  const double v1 = fh::hydrostatics(hull, {f.draft_m + dt, 0.0, 0.0}, {}).volume_m3;
  const double v0 = fh::hydrostatics(hull, {f.draft_m - dt, 0.0, 0.0}, {}).volume_m3;
  const double awp = fh::hydrostatics(hull, {f.draft_m, 0.0, 0.0}, {}).waterplane_area_m2;
  EXPECT_NEAR((v1 - v0) / (2 * dt), awp, 1e-5 * awp) << f.name;
}

TEST_P(HullProperties, ALevelledLiquidHasTheLeastPotentialEnergyOfItsVolume) {
  // The fixture as a tank. A liquid fills the part of it below its level plane, which of all regions of its
  // volume has the least potential energy n·M, M = ∫ p dV (the bathtub principle): the liquid levelled for
  // another normal is a region of the same volume, so n1·M(n1) ≤ n1·M(n0). Slack: the two levels' volumes
  // differ within their tolerance, and dE/dV is the level's offset, so |offset1|·|V1 − V0|, plus rounding.
  // This is why a tank's moment is the gradient of a concave function of the normal (docs/performance.md).
  const Fixture& f = GetParam();
  const fh::Hull tank = make(f.mesh());
  std::vector<Eigen::Vector3d> normals;
  for (const double heel : {0.0, 7.0, 23.0, -41.0, 65.0})
    for (const double trim : {-3.0, 0.0, 2.5})
      normals.push_back(fh::attitude_normal(heel * kDeg, trim * kDeg));
  for (const double fill : {0.05, 0.3, 0.5, 0.8, 0.97}) {
    const fh::LiquidLoad liquid{&tank, fill * tank.total_volume_m3(), 1.0};
    std::vector<fh::LiquidState> states;
    for (const Eigen::Vector3d& n : normals)
      states.push_back(fh::level_liquid(liquid, n, n.dot(0.5 * (tank.box_min() + tank.box_max()))));
    int strict = 0;
    for (std::size_t a = 0; a < normals.size(); ++a)
      for (std::size_t b = 0; b < normals.size(); ++b) {
        if (a == b) continue;
        const Eigen::Vector3d& n = normals[b];
        const fh::ImmersedIntegrals &own = states[b].integrals, &other = states[a].integrals;
        const double slack = std::abs(states[b].offset_m) * std::abs(own.volume_m3 - other.volume_m3) +
                             1e-12 * own.volume_m3 * tank.box_max().norm();
        const double own_energy = n.dot(own.volume_moment_m4), other_energy = n.dot(other.volume_moment_m4);
        EXPECT_LE(own_energy, other_energy + slack)
            << f.name << " fill " << fill << " normals " << a << ", " << b;
        strict += own_energy < other_energy - 1e-6 * own.volume_m3 ? 1 : 0;
      }
    // Turning the plane by degrees costs energy at second order: the inequality is strict, not a tie.
    EXPECT_GT(strict, static_cast<int>(normals.size() * (normals.size() - 1)) / 2)
        << f.name << " fill " << fill;
  }
}

// The deck edge (Hull::deck_edge): on each side of each station, the vertex of the deck furthest out and up.
// Every point is a mesh vertex on a face that looks up, no vertex at its x on its side lies further out
// and up, and the symmetric fixtures give each point its mirror.
TEST_P(HullProperties, DeckEdgeIsTheTopOuterCornerOfEachStationOnBothSides) {
  const Fixture& f = GetParam();
  const fh::TriangleMesh m = f.mesh();
  const fh::Hull hull = make(m);
  const auto& edge = hull.deck_edge();
  ASSERT_GE(edge.size(), 4u) << f.name;
  for (const Eigen::Vector3d& p : edge) {
    bool is_vertex = false, has_mirror = false;
    for (const Eigen::Vector3d& v : m.vertices) {
      is_vertex = is_vertex || v == p;
      const bool same_side = p.y() >= 0.0 ? v.y() >= 0.0 : v.y() <= 0.0;
      if (std::abs(v.x() - p.x()) < 1e-9 && same_side) {
        EXPECT_LE(v.z() + std::abs(v.y()), p.z() + std::abs(p.y()) + 1e-12) << f.name << " x " << p.x();
      }
    }
    for (const Eigen::Vector3d& q : edge)
      has_mirror = has_mirror || q == Eigen::Vector3d(p.x(), -p.y(), p.z());
    EXPECT_TRUE(is_vertex) << f.name;
    EXPECT_TRUE(has_mirror) << f.name << " x " << p.x() << " y " << p.y();
    // Above the design draft: the deck, not a point of the bottom.
    EXPECT_GT(p.z(), f.draft_m) << f.name << " x " << p.x();
  }
}

INSTANTIATE_TEST_SUITE_P(AllHulls, HullProperties, ::testing::ValuesIn(fixtures()),
                         [](const auto& param_info) { return std::string(param_info.param.name); });

TEST(Determinism, RepeatedEvaluationIsBitIdentical) {
  const fh::Hull hull = ft::wigley();
  const fh::Hydrostatics a = fh::hydrostatics(hull, {5.0, 0.3, 0.5}, {});
  for (int k = 0; k < 5; ++k) {
    const fh::Hydrostatics b = fh::hydrostatics(hull, {5.0, 0.3, 0.5}, {});
    EXPECT_EQ(a.volume_m3, b.volume_m3);
    EXPECT_EQ(a.bmt_m, b.bmt_m);
  }
}
