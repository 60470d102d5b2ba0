// Box barge, verification.md §1: flat faces, so the mesh is exact and every quantity must equal its
// closed form to round-off (1e-9 relative).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <tuple>
#include <vector>

#include "floodline/hull/equilibrium.hpp"
#include "floodline/hull/hydrostatics.hpp"
#include "section2d.hpp"
#include "test_hulls.hpp"

namespace fh = floodline::hull;
namespace ft = floodline::testing;

namespace {
constexpr double kDeg = 3.14159265358979323846 / 180.0;
const double L = 100, B = 20, D = 10, T = 5, KG = 6;

void expect_rel(double actual, double expected, double rel, const char* what) {
  EXPECT_NEAR(actual, expected, rel * std::max(1.0, std::abs(expected))) << what;
}

// Independent 2-D reference (tests/support/section2d.hpp): the box section below the heeled waterline that
// holds ∇/L, and the lever of its centroid about G.
double section_gz(double heel_rad) {
  const ft::Pt b = ft::heeled_centroid(-B / 2, B / 2, 0, D, heel_rad, B * T);
  return ft::lever(b, {0.0, KG}, heel_rad);
}

}  // namespace

TEST(BoxBarge, DeckEdgeIsTheFourTopCorners) {
  // The deck's long edges are straight: their ends are all the points the least height needs.
  const fh::Hull hull = ft::box_barge();
  std::vector<Eigen::Vector3d> edge = hull.deck_edge();
  std::sort(edge.begin(), edge.end(),
            [](const auto& a, const auto& b) { return std::tie(a.x(), a.y()) < std::tie(b.x(), b.y()); });
  const std::vector<Eigen::Vector3d> corners{{0, -B / 2, D}, {0, B / 2, D}, {L, -B / 2, D}, {L, B / 2, D}};
  EXPECT_EQ(edge, corners);
}

TEST(BoxBarge, DeckEdgeRunsFromTheAftEndToTheFp) {
  // A box from x = −5 to 105 m with Lpp 100 m: the deck aft of the AP (a stern overhang, the first to go
  // under by the stern) is in, the end forward of the FP (where a bulb's top would be) is not.
  fh::TriangleMesh m = fh::make_box_mesh(110, B, D);
  for (auto& v : m.vertices) v.x() -= 5.0;
  const fh::Hull hull(m, {L, B, D, L / 2});
  std::vector<Eigen::Vector3d> edge = hull.deck_edge();
  std::sort(edge.begin(), edge.end(), [](const auto& a, const auto& b) { return a.y() < b.y(); });
  EXPECT_EQ(edge, (std::vector<Eigen::Vector3d>{{-5, -B / 2, D}, {-5, B / 2, D}}));
}

TEST(BoxBarge, DeckFreeboardIsTheLowDeckCornersHeight) {
  // Upright at T the deck is D − T above the water; heeled φ about the centreline at T, the low corners are
  // (D − T) cos φ − (B/2) sin φ above it, and under water past the deck edge's immersion, all along.
  const fh::Hull hull = ft::box_barge();
  for (const double heel_deg : {0.0, 10.0, 40.0}) {
    const double phi = heel_deg * kDeg;
    const fh::DeckFreeboard f = fh::deck_freeboard(hull, fh::to_attitude({T, phi, 0.0}, hull.particulars()));
    ASSERT_TRUE(f.least_m) << heel_deg;
    const double expected = (D - T) * std::cos(phi) - B / 2 * std::sin(phi);
    EXPECT_NEAR(*f.least_m, expected, 1e-12) << heel_deg;
    if (expected < 0.0) {
      ASSERT_TRUE(f.immersed_x_m) << heel_deg;
      EXPECT_EQ(*f.immersed_x_m, (std::array<double, 2>{0.0, L}));
    } else {
      EXPECT_FALSE(f.immersed_x_m) << heel_deg;
    }
  }
}

TEST(BoxBarge, HydrostaticsEqualClosedForms) {
  const fh::Hull hull = ft::box_barge();
  const fh::Hydrostatics h = fh::hydrostatics(hull, {T, 0.0, 0.0}, {});
  const double rel = 1e-9;
  EXPECT_EQ(h.status, fh::HydrostaticsStatus::floating);
  expect_rel(h.volume_m3, 10000.0, rel, "volume");
  expect_rel(h.displacement_t, 10250.0, rel, "displacement");
  expect_rel(h.lcb_m, 50.0, rel, "LCB");
  EXPECT_NEAR(h.tcb_m, 0.0, 1e-12);
  expect_rel(h.kb_m, 2.5, rel, "KB");
  expect_rel(h.waterplane_area_m2, 2000.0, rel, "Awp");
  expect_rel(h.lcf_m, 50.0, rel, "LCF");
  expect_rel(h.bmt_m, B * B / (12 * T), rel, "BMt");
  expect_rel(h.bml_m, L * L / (12 * T), rel, "BMl");
  expect_rel(h.kmt_m, 2.5 + B * B / (12 * T), rel, "KMt");
  expect_rel(h.kml_m, 2.5 + L * L / (12 * T), rel, "KMl");
  expect_rel(h.tpc_t_per_cm, 20.5, rel, "TPC");
  expect_rel(h.mct_tm_per_cm, 10250.0 * (L * L / (12 * T)) / (100 * L), rel, "MCT from BMl");
  // verification.md: MCT 1 cm = Δ·GMl/(100 L) = 167.25 t·m/cm with GMl = 163.167 m (KG = 6 m).
  expect_rel(fh::mct_tm_per_cm(h, KG, L), 10250.0 * (2.5 + L * L / (12 * T) - KG) / (100 * L), rel,
             "MCT with KG");
  EXPECT_NEAR(fh::mct_tm_per_cm(h, KG, L), 167.25, 0.005);
  expect_rel(h.cb, 1.0, rel, "Cb");
  expect_rel(h.cp, 1.0, rel, "Cp");
  expect_rel(h.cm, 1.0, rel, "Cm");
  expect_rel(h.cwp, 1.0, rel, "Cwp");
  expect_rel(h.midship_area_m2, B * T, rel, "midship area");
  expect_rel(h.wetted_area_m2, L * B + 2 * L * T + 2 * B * T, rel, "wetted area");
}

TEST(BoxBarge, OutsideTheHullIsDryOrSubmergedNeverNaN) {
  const fh::Hull hull = ft::box_barge();
  const fh::Hydrostatics dry = fh::hydrostatics(hull, {-1.0, 0.0, 0.0}, {});
  EXPECT_EQ(dry.status, fh::HydrostaticsStatus::dry);
  EXPECT_EQ(dry.volume_m3, 0.0);
  const fh::Hydrostatics sub = fh::hydrostatics(hull, {12.0, 0.0, 0.0}, {});
  EXPECT_EQ(sub.status, fh::HydrostaticsStatus::submerged);
  expect_rel(sub.volume_m3, L * B * D, 1e-12, "whole volume");
  expect_rel(sub.kb_m, D / 2, 1e-12, "KB submerged");
  EXPECT_EQ(sub.waterplane_area_m2, 0.0);
  EXPECT_EQ(sub.bmt_m, 0.0);
  for (double heel : {0.0, 45.0, 89.999, 90.0, 135.0, 180.0}) {
    const fh::Hydrostatics h = fh::hydrostatics(hull, {5.0, heel * kDeg, 0.0}, {});
    for (double v : {h.volume_m3, h.kb_m, h.bmt_m, h.bml_m, h.cb, h.cm, h.cp, h.cwp, h.midship_area_m2})
      EXPECT_TRUE(std::isfinite(v)) << "heel " << heel;
  }
}

TEST(BoxBarge, WallSidedGzUpToDeckEdgeImmersion) {
  const fh::Hull hull = ft::box_barge();
  const fh::MassProperties m{10250.0, {50.0, 0.0, KG}};
  const double gm = T / 2 + B * B / (12 * T) - KG, bmt = B * B / (12 * T);
  // Deck edge immerses and bilge emerges at tan φ = min(2(D-T)/B, 2T/B) = 0.5 -> 26.57°.
  for (double deg = 1.0; deg <= 26.0; deg += 1.0) {
    const double phi = deg * kDeg;
    const fh::GzPoint p = fh::gz_at_heel(hull, m, phi, {});
    ASSERT_EQ(p.status, fh::EquilibriumStatus::converged);
    const double wall = std::sin(phi) * (gm + 0.5 * bmt * std::tan(phi) * std::tan(phi));
    EXPECT_NEAR(p.gz_m, wall, 1e-9) << deg << "°";
    EXPECT_NEAR(p.waterplane.trim_m, 0.0, 1e-9);
  }
}

TEST(BoxBarge, GzBeyondDeckEdgeEqualsExactClipping) {
  const fh::Hull hull = ft::box_barge();
  const fh::MassProperties m{10250.0, {50.0, 0.0, KG}};
  for (double deg : {27.0, 30.0, 35.0, 40.0, 50.0, 60.0, 70.0, 80.0, 90.0, 100.0}) {
    const fh::GzPoint p = fh::gz_at_heel(hull, m, deg * kDeg, {});
    ASSERT_EQ(p.status, fh::EquilibriumStatus::converged) << deg;
    EXPECT_NEAR(p.gz_m, section_gz(deg * kDeg), 1e-9) << deg << "°";
  }
  // The published values (verification.md §1), given to 4 decimals.
  EXPECT_NEAR(fh::gz_at_heel(hull, m, 40 * kDeg, {}).gz_m, 2.0957, 5e-5);
  EXPECT_NEAR(fh::gz_at_heel(hull, m, 60 * kDeg, {}).gz_m, 1.1479, 5e-5);
}

TEST(BoxBarge, EquilibriumAndGm) {
  const fh::Hull hull = ft::box_barge();
  const fh::Equilibrium e = fh::solve_equilibrium(hull, {10250.0, {50.0, 0.0, KG}}, {});
  ASSERT_EQ(e.status, fh::EquilibriumStatus::converged);
  EXPECT_NEAR(e.waterplane.draft_m, 5.0, 1e-9);
  EXPECT_NEAR(e.attitude.heel_rad, 0.0, 1e-12);
  EXPECT_NEAR(e.waterplane.trim_m, 0.0, 1e-9);
  EXPECT_NEAR(e.gm_m, 3.0 + 1.0 / 6.0, 1e-9);               // 3.1667
  EXPECT_NEAR(e.gml_m, 2.5 + L * L / (12 * T) - KG, 1e-7);  // 163.167
}

TEST(BoxBarge, TrimLeverIsWallSidedUntilAnEndGoesUnderOrComesOut) {
  // Held upright at a trim angle θ, the trimming lever of a box is the wall-sided formula in the longitudinal
  // plane, sin θ (GMl + ½ BMl tan²θ), positive towards level, while the ends stay wet and dry: tan θ ≤
  // min(2(D − T), 2T)/L = 0.1, 5.71°. Both signs of θ, to round-off.
  const fh::Hull hull = ft::box_barge();
  fh::FloatingBody body;
  body.hull = &hull;
  body.fixed = {10250.0, {50.0, 0.0, KG}};
  const double bml = L * L / (12 * T), gml = T / 2 + bml - KG;
  EXPECT_NEAR(fh::trim_lever_at(body, 0.0, {}).lever_m, 0.0, 1e-9);
  for (double deg : {-5.5, -3.0, -1.0, 1.0, 3.0, 5.5}) {
    const double t = deg * kDeg;
    const fh::TrimLeverPoint p = fh::trim_lever_at(body, t, {});
    ASSERT_EQ(p.status, fh::EquilibriumStatus::converged);
    EXPECT_NEAR(p.lever_m, std::sin(t) * (gml + 0.5 * bml * std::tan(t) * std::tan(t)), 1e-9 * gml) << deg;
    // The plane through the centre of flotation (L/2, 0, T), normal (sin θ, 0, cos θ).
    EXPECT_NEAR(p.offset_m, L / 2 * std::sin(t) + T * std::cos(t), 1e-9) << deg;
  }
}

TEST(BoxBarge, TrimByLcgIsWallSidedExact) {
  // LCG 2 m aft of amidships: exact for a box while the ends stay wet and dry: tan θ = (x_G - 50)/(BMl... )
  // via the longitudinal wall-sided relation  x_B - 50 = BMl tan θ,  z_B = T/2 + BMl tan²θ / 2,  B above...
  // G.
  const fh::Hull hull = ft::box_barge();
  const double lcg = 48.0;
  const fh::Equilibrium e = fh::solve_equilibrium(hull, {10250.0, {lcg, 0.0, KG}}, {});
  ASSERT_EQ(e.status, fh::EquilibriumStatus::converged);
  EXPECT_GT(e.waterplane.trim_m, 0.0);  // LCG aft: trim by the stern
  const double bml = L * L / (12 * T);
  const double tan_t = e.waterplane.trim_m / L;  // for a box, trim/L = tan θ
  // Equilibrium: B - G parallel to the normal (-sin θ, 0, cos θ)·... in ship axes: (x_B - x_G) = -(z_B - z_G)
  // tan θ.
  const double xb = 50.0 - bml * tan_t, zb = T / 2 + 0.5 * bml * tan_t * tan_t;
  EXPECT_NEAR((xb - lcg), (zb - KG) * tan_t, 1e-9);
  EXPECT_NEAR(e.draft_aft_m - e.draft_fwd_m, e.waterplane.trim_m, 1e-12);
  EXPECT_NEAR(0.5 * (e.draft_aft_m + e.draft_fwd_m), 5.0, 1e-9);  // rotation about the centre of flotation
}

TEST(BoxBarge, OffCentreWeightHeelsToItsSideByTheWallSidedAngle) {
  const fh::Hull hull = ft::box_barge();
  const double gm = T / 2 + B * B / (12 * T) - KG, bmt = B * B / (12 * T);
  for (double tcg : {0.3, -0.3}) {
    const fh::Equilibrium e = fh::solve_equilibrium(hull, {10250.0, {50.0, tcg, KG}}, {});
    ASSERT_EQ(e.status, fh::EquilibriumStatus::converged);
    // G to port (tcg > 0) lists the ship to port: negative heel (heel is positive starboard down).
    EXPECT_LT(e.attitude.heel_rad * tcg, 0.0);
    const double phi = std::abs(e.attitude.heel_rad);
    // Upright-G lever equals the transverse shift of G: sin φ (GM + ½ BMt tan²φ) = |tcg| cos φ.
    EXPECT_NEAR(std::sin(phi) * (gm + 0.5 * bmt * std::tan(phi) * std::tan(phi)),
                std::abs(tcg) * std::cos(phi), 1e-9);
  }
  const auto a = fh::solve_equilibrium(hull, {10250.0, {50.0, 0.3, KG}}, {});
  const auto b = fh::solve_equilibrium(hull, {10250.0, {50.0, -0.3, KG}}, {});
  EXPECT_NEAR(a.attitude.heel_rad, -b.attitude.heel_rad, 1e-12);
}

TEST(BoxBarge, NegativeGmLollsToTheWallSidedAngle) {
  const fh::Hull hull = ft::box_barge();
  const double kg = 9.5, gm = T / 2 + B * B / (12 * T) - kg, bmt = B * B / (12 * T);
  ASSERT_LT(gm, 0.0);
  const fh::Equilibrium e = fh::solve_equilibrium(hull, {10250.0, {50.0, 0.0, kg}}, {});
  ASSERT_EQ(e.status, fh::EquilibriumStatus::converged);
  EXPECT_NEAR(std::tan(std::abs(e.attitude.heel_rad)), std::sqrt(-2 * gm / bmt), 1e-9);  // angle of loll
  EXPECT_GT(e.gm_m, 0.0);  // stable at the loll angle: GM there is 2|GM_upright|/cos²... positive
  EXPECT_NEAR(e.gm_m, -2.0 * gm / std::cos(e.attitude.heel_rad), 1e-6);
}

TEST(BoxBarge, TooHeavySinksWithAStatus) {
  const fh::Hull hull = ft::box_barge();
  const fh::Equilibrium e = fh::solve_equilibrium(hull, {20600.0, {50.0, 0.0, KG}}, {});
  EXPECT_EQ(e.status, fh::EquilibriumStatus::sinks);
  EXPECT_FALSE(e.message.empty());
  const fh::GzPoint p = fh::gz_at_heel(hull, {20600.0, {50.0, 0.0, KG}}, 0.3, {});
  EXPECT_EQ(p.status, fh::EquilibriumStatus::sinks);
  // A sunk point carries no lever and no waterplane (it used to be checked only for isfinite of its default).
  EXPECT_EQ(p.gz_m, 0.0);
  EXPECT_FALSE(p.waterplane_defined);
}

TEST(BoxBarge, WaterlineLengthBreadthAndCoefficientsAreTheBoxsAtAnyHeel) {
  // Below deck-edge immersion a box's waterplane is a rectangle L x B/cos φ: Lwl = L, Bwl = B/cos φ; upright
  // Cb = Cm = Cp = Cwp = 1 on (Lpp, Bwl, T).
  const fh::Hull h = ft::box_barge();
  for (double heel_deg : {0.0, 10.0, 25.0}) {
    const double phi = heel_deg * 3.14159265358979323846 / 180.0;
    const auto s = fh::hydrostatics(h, {5.0, phi, 0.0}, {});
    EXPECT_NEAR(s.lwl_m, 100.0, 1e-9) << heel_deg;
    EXPECT_NEAR(s.bwl_m, 20.0 / std::cos(phi), 1e-9) << heel_deg;
    EXPECT_TRUE(s.basis_is_lpp);
    EXPECT_DOUBLE_EQ(s.basis_length_m, 100.0);
  }
  const auto up = fh::hydrostatics(h, {5.0, 0.0, 0.0}, {});
  for (double c : {up.cb, up.cm, up.cp, up.cwp}) EXPECT_NEAR(c, 1.0, 1e-12);
}
