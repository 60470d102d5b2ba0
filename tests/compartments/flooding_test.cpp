// Flooding references, verification.md §1 (box barge L 100, B 20, D 10 m, T 5 m, KG 6 m), and the
// properties a flooded equilibrium must have.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "floodline/base/error.hpp"
#include "floodline/compartments/flooding.hpp"
#include "section2d.hpp"
#include "test_compartments.hpp"
#include "test_hulls.hpp"

namespace fc = floodline::compartments;
namespace fh = floodline::hull;
namespace ft = floodline::testing;

using floodline::testing::box_compartment;

namespace {
constexpr double kDeg = 3.14159265358979323846 / 180.0;
const double L = 100, B = 20, D = 10, T = 5, KG = 6, V = L * B * T;

fc::LoadingCondition barge_load() {
  fc::LoadingCondition lc;
  lc.name = "LC";
  lc.items.push_back({"barge", 10250.0, {50.0, 0.0, KG}});
  return lc;
}

struct Barge {
  fh::Hull hull = ft::box_barge();
  std::vector<fc::Compartment> comps;
  fc::DamageResult flood(const std::vector<fc::CompartmentDefinition>& defs,
                         const std::vector<std::size_t>& breached, fc::FloodingOptions o = {},
                         const std::vector<fc::Opening>& openings = {}) {
    comps = fc::build_compartments(hull, defs);
    return fc::flood({hull, comps, openings, {}}, barge_load(), {"D", breached}, o);
  }
};

}  // namespace

TEST(LostBuoyancy, MidshipCompartmentSinkageAndGm) {
  Barge b;
  const fc::DamageResult r = b.flood({box_compartment("C1", {40, 60}, {-10, 10}, {0, 10})}, {0});
  ASSERT_EQ(r.status, fc::DamageStatus::survives) << r.message;
  const double t1 = T * L / (L - 20);  // 6.25
  EXPECT_NEAR(r.equilibrium.waterplane.draft_m, t1, 1e-9);
  EXPECT_NEAR(r.equilibrium.attitude.heel_rad, 0.0, 1e-12);
  EXPECT_NEAR(r.equilibrium.waterplane.trim_m, 0.0, 1e-9);
  const double gm = t1 / 2 + (L - 20) * B * B * B / (12 * V) - KG;  // 2.4583
  EXPECT_NEAR(r.equilibrium.gm_m, gm, 1e-9);
  EXPECT_NEAR(gm, 2.4583, 1e-4);
  EXPECT_NEAR(r.flood_water_t, 1.025 * 20 * B * t1, 1e-6);
}

TEST(AddedWeight, MidshipCompartmentSameRightingMoment) {
  Barge b;
  fc::FloodingOptions o;
  o.method = fc::FloodingMethod::added_weight;
  const fc::DamageResult r = b.flood({box_compartment("C1", {40, 60}, {-10, 10}, {0, 10})}, {0}, o);
  ASSERT_EQ(r.status, fc::DamageStatus::survives) << r.message;
  // verification.md §1: 1.9667 m with the flood water's free surface; ∇·2.4583 = (∇ + 2500)·1.9667.
  const double t1 = 6.25, gm_lb = t1 / 2 + 80 * B * B * B / (12 * V) - KG;
  const double gm_aw = V * gm_lb / (V + 2500);
  EXPECT_NEAR(r.gm_added_weight_m, gm_aw, 1e-8);
  EXPECT_NEAR(r.gm_added_weight_m, 1.9667, 1e-4);
  EXPECT_NEAR(r.equilibrium.waterplane.draft_m, t1, 1e-9);
}

TEST(LostBuoyancy, BowCompartmentTrimsByTheBow) {
  Barge b;
  const fc::DamageResult r = b.flood({box_compartment("BOW", {90, 100}, {-10, 10}, {0, 10})}, {0});
  ASSERT_EQ(r.status, fc::DamageStatus::survives) << r.message;
  const double trim_angle = std::atan(r.equilibrium.waterplane.trim_m / L);
  EXPECT_NEAR(trim_angle / kDeg, -2.4184, 1e-4);  // negative trim = by the bow
  EXPECT_LT(r.equilibrium.draft_fwd_m, D);        // bow still below the deck at the FP? (deck at 10 m)
}

TEST(LostBuoyancy, WingCompartmentHeelsToItsSideAndItsMirrorTheOtherWay) {
  Barge a, b;
  const fc::DamageResult port = a.flood({box_compartment("WP", {40, 60}, {6, 10}, {0, 10})}, {0});
  const fc::DamageResult stbd = b.flood({box_compartment("WS", {40, 60}, {-10, -6}, {0, 10})}, {0});
  ASSERT_EQ(port.status, fc::DamageStatus::survives);
  ASSERT_EQ(stbd.status, fc::DamageStatus::survives);
  EXPECT_LT(port.equilibrium.attitude.heel_rad, -0.01);  // port down: negative heel
  EXPECT_GT(stbd.equilibrium.attitude.heel_rad, 0.01);
  EXPECT_NEAR(port.equilibrium.attitude.heel_rad, -stbd.equilibrium.attitude.heel_rad, 1e-10);
  EXPECT_NEAR(port.gz_max_m, stbd.gz_max_m, 1e-9);
  EXPECT_NEAR(port.range_rad, stbd.range_rad, 1e-9);
  EXPECT_EQ(port.heel_direction, -1.0);
  // GZ starts at zero at θe and rises, positive = against the heel.
  EXPECT_NEAR(port.gz.front().gz_m, 0.0, 1e-9);
  EXPECT_GT(port.heel_direction * port.gz[5].gz_m, 0.0);
}

// The deck edge's least height over the final waterline, from the figures the equilibrium reports: on the
// box its points are the deck's four corners, so with the trim at zero the lowest is a corner on the low
// side, (D − T) cos φ − (B/2) |sin φ| above the water.
TEST(DeckEdge, FreeboardIsTheLowCornersHeightOverTheFinalWaterline) {
  Barge b;
  const fc::DamageResult r = b.flood({box_compartment("WS", {40, 60}, {-10, -6}, {0, 10})}, {0});
  ASSERT_EQ(r.status, fc::DamageStatus::survives) << r.message;
  const double phi = r.equilibrium.attitude.heel_rad;
  ASSERT_GT(phi, 0.01);
  ASSERT_NEAR(r.equilibrium.waterplane.trim_m, 0.0, 1e-9);
  ASSERT_TRUE(r.deck_edge.least_m);
  EXPECT_NEAR(*r.deck_edge.least_m,
              (D - r.equilibrium.waterplane.draft_m) * std::cos(phi) - B / 2 * std::sin(phi), 1e-9);
  EXPECT_FALSE(r.deck_edge.immersed_x_m);
}

// Flooded over its aft 20 m the barge trims by the stern until its deck aft is under: the deck edge's
// points there (the box's corners at x = 0) are that far under, (D − draft aft) cos θ along the vertical.
TEST(DeckEdge, ADeckUnderWaterIsToldWhereAndHowDeep) {
  Barge b;
  const fc::DamageResult r = b.flood({box_compartment("AFT", {0, 20}, {-10, 10}, {0, 10})}, {0});
  ASSERT_TRUE(fc::has_floating_position(r)) << r.message;
  ASSERT_NEAR(r.equilibrium.attitude.heel_rad, 0.0, 1e-9);
  ASSERT_GT(r.equilibrium.draft_aft_m, D);
  const double theta = std::atan(r.equilibrium.waterplane.trim_m / L);
  ASSERT_TRUE(r.deck_edge.least_m);
  EXPECT_NEAR(*r.deck_edge.least_m, (D - r.equilibrium.draft_aft_m) * std::cos(theta), 1e-9);
  ASSERT_TRUE(r.deck_edge.immersed_x_m);
  EXPECT_EQ((*r.deck_edge.immersed_x_m)[0], 0.0);
  EXPECT_EQ((*r.deck_edge.immersed_x_m)[1], 0.0);
}

TEST(LostBuoyancy, TheCurvesFirstPointIsTheEquilibriumsOwn) {
  // assess_stability takes the GZ point at θe from the equilibrium's solve (Equilibrium::gz_point) instead of
  // solving it again; marked with a GZ no solve gives here, the mark must come through. Without one at hand
  // it solves the point from the equilibrium's plane, and the curves agree to the solver's tolerance.
  const fh::Hull hull = ft::box_barge();
  fc::LoadingCondition lc = barge_load();
  lc.items[0].centre_m[1] = 0.4;  // heeled to starboard
  const fh::FloatingBody body = fc::intact_body(hull, {}, lc);
  const fh::Environment env;
  fc::DamageResult r;
  r.equilibrium = fh::solve_equilibrium(body, env);
  ASSERT_EQ(r.equilibrium.status, fh::EquilibriumStatus::converged);
  ASSERT_EQ(r.equilibrium.gz_point.status, fh::EquilibriumStatus::converged);
  fc::DamageResult marked = r, none = r;
  marked.equilibrium.gz_point.gz_m = 0.125;
  none.equilibrium.gz_point = {};
  const fc::DamageResult a = fc::assess_stability(marked, body, {"D", {}}, {}, env, {});
  const fc::DamageResult b = fc::assess_stability(none, body, {"D", {}}, {}, env, {});
  ASSERT_GT(a.gz.size(), 10u);
  ASSERT_EQ(a.gz.size(), b.gz.size());
  EXPECT_EQ(a.gz.front().gz_m, 0.125);
  EXPECT_EQ(b.gz.front().status, fh::EquilibriumStatus::converged);
  EXPECT_NEAR(b.gz.front().gz_m, r.equilibrium.gz_point.gz_m, 1e-9);
  for (std::size_t k = 1; k < a.gz.size(); ++k) EXPECT_NEAR(a.gz[k].gz_m, b.gz[k].gz_m, 1e-8) << k;
}

TEST(LostBuoyancy, ZeroPermeabilityOrAboveTheWaterlineChangesNothing) {
  Barge a, b;
  const fc::DamageResult none = a.flood({box_compartment("C1", {40, 60}, {-10, 10}, {0, 10}, 0.0)}, {0});
  const fc::DamageResult high = b.flood({box_compartment("HIGH", {40, 60}, {-10, 10}, {6, 10})}, {0});
  for (const auto* r : {&none, &high}) {
    ASSERT_EQ(r->status, fc::DamageStatus::survives);
    EXPECT_NEAR(r->equilibrium.waterplane.draft_m, T, 1e-9);
    EXPECT_NEAR(r->equilibrium.gm_m, 3.0 + 1.0 / 6.0, 1e-9);
    EXPECT_NEAR(r->flood_water_t, 0.0, 1e-9);
  }
}

TEST(LostBuoyancy, UnprotectedOpeningLimitsTheRange) {
  Barge b;
  // An air pipe on the starboard deck edge amidships, 1 m above the deck: with the wall-sided deck edge
  // immersing at 26.57° the pipe end goes under a little later.
  const fc::Opening pipe{"air pipe", {50.0, -9.0, 11.0}, fc::OpeningKind::unprotected, -1};
  const fc::DamageResult r =
      b.flood({box_compartment("C1", {40, 60}, {-10, 10}, {0, 2}, 1.0)}, {0}, {}, {pipe});
  ASSERT_EQ(r.status, fc::DamageStatus::survives);
  ASSERT_TRUE(r.theta_v_by_opening);
  EXPECT_EQ(r.theta_v_opening, "air pipe");
  // Where it immerses, its height above the waterplane changes sign between the GZ points around θv.
  const double h = r.theta_v_rad;
  for (std::size_t k = 1; k < r.gz.size(); ++k)
    if (r.gz[k - 1].heel_rad <= h && r.gz[k].heel_rad >= h) {
      const auto height = [&](const fh::Attitude& a) {
        return fh::attitude_normal(a.heel_rad, a.trim_angle_rad).dot(pipe.position_m) - a.offset_m;
      };
      EXPECT_GE(height(r.gz[k - 1].attitude), 0.0);
      EXPECT_LT(height(r.gz[k].attitude), 0.0);
    }
  EXPECT_GT(h, 20 * kDeg);
  EXPECT_LT(h, 40 * kDeg);
  EXPECT_NEAR(r.range_rad, r.theta_v_rad - r.equilibrium.attitude.heel_rad, 1e-12);
  // GZmax only up to θv.
  for (const auto& p : r.gz) {
    if (p.heel_rad <= r.theta_v_rad) {
      EXPECT_LE(p.gz_m, r.gz_max_m + 1e-12);
    }
  }
}

TEST(LostBuoyancy, TooMuchFloodingSinks) {
  Barge b;
  // Everything but 1 m at each end floods: 2 × 1 m × 20 m × 10 m = 400 m³ left for 10 000 m³ of displacement.
  const fc::DamageResult r = b.flood({box_compartment("ALL", {1, 99}, {-10, 10}, {0, 10})}, {0});
  EXPECT_EQ(r.status, fc::DamageStatus::sinks);
  EXPECT_FALSE(r.message.empty());
}

TEST(Tanks, FreeSurfaceMomentOfARectangularTankIsRhoLB3Over12) {
  Barge b;
  b.comps = fc::build_compartments(b.hull, {box_compartment("TANK", {40, 60}, {-5, 5}, {1, 4})});
  fc::LoadingCondition lc;
  lc.items.push_back({"barge", 10250.0 - 300.0, {50.0, 0.0, KG}});
  lc.tanks.push_back({0, 300.0, 1.0});  // half full: 1.5 m of fresh water
  const fc::LoadingSummary s = fc::summarize_loading(b.hull, b.comps, lc, {});
  ASSERT_EQ(s.equilibrium.status, fh::EquilibriumStatus::converged);
  const double fsm = 1.0 * 20 * 10 * 10 * 10 / 12.0;  // ρ l b³ / 12
  EXPECT_NEAR(s.free_surface_moment_tm, fsm, 1e-9 * fsm);
  EXPECT_NEAR(s.equilibrium.gm_solid_m - s.equilibrium.gm_m, fsm / 10250.0, 1e-9);
  EXPECT_NEAR(s.displacement_t, 10250.0, 1e-9);
}

TEST(Tanks, GzWithMovingLiquidEqualsExactClippingAt30Degrees) {
  Barge b;
  b.comps = fc::build_compartments(b.hull, {box_compartment("TANK", {40, 60}, {-5, 5}, {1, 4})});
  fc::LoadingCondition lc;
  lc.items.push_back({"barge", 10250.0 - 300.0, {50.0, 0.0, KG}});
  lc.tanks.push_back({0, 300.0, 1.0});
  const fh::FloatingBody body = fc::intact_body(b.hull, b.comps, lc);
  for (double deg : {10.0, 30.0, 50.0}) {
    const double h = deg * kDeg;
    const fh::GzPoint p = fh::gz_at_heel(body, h, {});
    ASSERT_EQ(p.status, fh::EquilibriumStatus::converged);
    // Reference: prismatic ship and tank, 2-D clipping of both sections.
    const ft::Pt buoy = ft::heeled_centroid(-B / 2, B / 2, 0, D, h, B * T);
    const ft::Pt liquid = ft::heeled_centroid(-5, 5, 1, 4, h, 15.0);
    const ft::Pt g{(300.0 * liquid.y) / 10250.0, ((10250.0 - 300.0) * KG + 300.0 * liquid.z) / 10250.0};
    EXPECT_NEAR(p.gz_m, ft::lever(buoy, g, h), 1e-9) << deg << "°";
  }
}

TEST(Tanks, UprightSurfacesAndLevelHintsOnlyMoveWhereTheLevelsStart) {
  Barge b;
  b.comps = fc::build_compartments(b.hull, {box_compartment("WING", {40, 60}, {2, 10}, {0, 10}),
                                            box_compartment("TANK", {20, 40}, {-8, 0}, {1, 4}),
                                            box_compartment("FULL", {70, 80}, {-5, 5}, {1, 3})});
  fc::LoadingCondition lc = barge_load();
  lc.items[0].mass_t -= 240.0 + 200.0;
  lc.tanks.push_back({1, 240.0, 1.0});  // half full: its surface at z = 2.5 upright
  lc.tanks.push_back({2, 200.0, 1.0});  // pressed full: no free surface
  const std::vector<Eigen::Vector3d> up = fc::upright_liquid_surfaces(b.comps, lc);
  ASSERT_EQ(up.size(), 2u);
  EXPECT_NEAR(up[0].x(), 30.0, 1e-9);
  EXPECT_NEAR(up[0].y(), -4.0, 1e-9);
  EXPECT_NEAR(up[0].z(), 2.5, 1e-12);
  EXPECT_FALSE(up[1].allFinite());

  const fc::Arrangement ship{b.hull, b.comps, {}, {}};
  const fc::DamageResult plain = fc::flood(ship, lc, {"D", {0}}, {});
  fc::FloodingOptions hinted;
  hinted.liquid_surface_hints = &up;
  const fc::DamageResult with = fc::flood(ship, lc, {"D", {0}}, hinted);
  // A hint far from the surface is only a poor start: the same answer.
  std::vector<Eigen::Vector3d> far = up;
  far[0].z() += 50.0;
  hinted.liquid_surface_hints = &far;
  const fc::DamageResult poor = fc::flood(ship, lc, {"D", {0}}, hinted);
  for (const fc::DamageResult* r : {&with, &poor}) {
    ASSERT_EQ(r->status, plain.status);
    ASSERT_EQ(r->gz.size(), plain.gz.size());
    // The solvers' tolerances: lever 1e-10 per metre of Lpp, so θe to that over GM and GZ to 1e-8 m.
    EXPECT_NEAR(r->equilibrium.attitude.heel_rad, plain.equilibrium.attitude.heel_rad,
                1e-8 / plain.equilibrium.gm_m);
    for (std::size_t k = 0; k < plain.gz.size(); ++k) EXPECT_NEAR(r->gz[k].gz_m, plain.gz[k].gz_m, 1e-8) << k;
  }
  ASSERT_GT(std::abs(plain.equilibrium.attitude.heel_rad), 1 * kDeg);  // the levels really move

  // The equilibrium says where its free surfaces are: on the level plane of each liquid there.
  const fh::FloatingBody body = fc::stage_body(b.hull, b.comps, lc, {{0, true, 0.0}}, {}, {});
  const fh::Equilibrium& e = with.equilibrium;
  ASSERT_EQ(e.liquid_levels.surface_centres_m.size(), body.liquids.size());
  const Eigen::Vector3d n = fh::attitude_normal(e.attitude.heel_rad, e.attitude.trim_angle_rad);
  const fh::LiquidState tank = fh::level_liquid(body.liquids[0], n, std::nan(""));
  EXPECT_NEAR(n.dot(e.liquid_levels.surface_centres_m[0]), tank.offset_m, 1e-9);
  EXPECT_FALSE(e.liquid_levels.surface_centres_m[1].allFinite());  // pressed full
}

TEST(Tanks, FillsAndErrors) {
  Barge b;
  b.comps = fc::build_compartments(b.hull, {box_compartment("TANK", {40, 60}, {-5, 5}, {1, 4})});
  const fc::Compartment& t = b.comps[0];
  EXPECT_NEAR(t.volume_m3, 600.0, 1e-9);
  EXPECT_NEAR(fc::tank_fill_volume_m3(t, fc::FillKind::fraction, 0.25, "w"), 150.0, 1e-9);
  EXPECT_NEAR(fc::tank_fill_volume_m3(t, fc::FillKind::sounding_m, 1.5, "w"), 300.0, 1e-9);
  EXPECT_THROW(fc::tank_fill_volume_m3(t, fc::FillKind::fraction, 1.2, "w"), floodline::InputError);
  EXPECT_THROW(fc::tank_fill_volume_m3(t, fc::FillKind::volume_m3, 601.0, "w"), floodline::InputError);
  EXPECT_THROW(fc::tank_fill_volume_m3(t, fc::FillKind::sounding_m, 3.5, "w"), floodline::InputError);
  fc::LoadingCondition lc;
  lc.items.push_back({"barge", 9950.0, {50.0, 0.0, KG}});
  lc.tanks.push_back({0, 300.0, 0.0});
  EXPECT_THROW(fh::solve_equilibrium(fc::intact_body(b.hull, b.comps, lc), {}), floodline::InputError);
}

TEST(Tanks, BreachedTankLosesItsLiquidOrKeepsIt) {
  Barge b;
  b.comps = fc::build_compartments(b.hull, {box_compartment("TANK", {40, 60}, {-5, 5}, {0, 4})});
  fc::LoadingCondition lc;
  lc.items.push_back({"barge", 10250.0 - 1.025 * 800.0, {50.0, 0.0, KG}});
  lc.tanks.push_back({0, 800.0, 1.025});  // full of sea water
  // Full of sea water and wholly below the waterline: breaching it changes nothing (water for water).
  const fc::DamageResult lose = fc::flood({b.hull, b.comps, {}, {}}, lc, {"D", {0}}, {});
  fc::FloodingOptions keep;
  keep.breached_tanks_keep_liquid = true;
  const fc::DamageResult kept = fc::flood({b.hull, b.comps, {}, {}}, lc, {"D", {0}}, keep);
  ASSERT_EQ(lose.status, fc::DamageStatus::survives);
  EXPECT_NEAR(lose.equilibrium.waterplane.draft_m, T, 1e-9);
  EXPECT_NEAR(kept.equilibrium.waterplane.draft_m, T, 1e-9);
  // Lost buoyancy refers GM to the ship without the tank's water (Δ − 820 t); keeping it, to Δ: the righting
  // moments agree.
  EXPECT_NEAR((10250.0 - 820.0) * lose.equilibrium.gm_m, 10250.0 * kept.equilibrium.gm_m, 1e-7);
}

TEST(Compartments, BadGeometryIsAnInputError) {
  const fh::Hull hull = ft::box_barge();
  EXPECT_THROW(fc::build_compartments(hull, {box_compartment("OUT", {120, 130}, {-5, 5}, {0, 5})}),
               floodline::InputError);
  try {
    fc::build_compartments(hull, {box_compartment("A", {40, 60}, {-10, 10}, {0, 10}),
                                  box_compartment("B", {55, 70}, {-10, 10}, {0, 10})});
    FAIL() << "overlap accepted";
  } catch (const floodline::InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("'A' and 'B' overlap by 1000"), std::string::npos) << m;
  }
  // Sharing a face is not an overlap.
  EXPECT_NO_THROW(fc::build_compartments(hull, {box_compartment("A", {40, 60}, {-10, 10}, {0, 10}),
                                                box_compartment("B", {60, 70}, {-10, 10}, {0, 10})}));
  EXPECT_THROW(fc::build_compartments(hull, {box_compartment("P", {40, 60}, {-10, 10}, {0, 10}, 1.5)}),
               floodline::InputError);
}

TEST(Compartments, CarvedFromACurvedHull) {
  // A slab of the Wigley hull: its volume is the hull's volume between two waterplanes' worth of x.
  const fh::Hull hull = ft::wigley();
  const std::vector<fc::Compartment> c =
      fc::build_compartments(hull, {box_compartment("MID", {40, 60}, {-20, 20}, {-1, 20})});
  const std::vector<fc::Compartment> aft =
      fc::build_compartments(hull, {box_compartment("AFT", {-1, 40}, {-20, 20}, {-1, 20})});
  const std::vector<fc::Compartment> fwd =
      fc::build_compartments(hull, {box_compartment("FWD", {60, 101}, {-20, 20}, {-1, 20})});
  EXPECT_NEAR(c[0].volume_m3 + aft[0].volume_m3 + fwd[0].volume_m3, hull.total_volume_m3(),
              1e-6 * hull.total_volume_m3());
  EXPECT_NEAR(aft[0].volume_m3, fwd[0].volume_m3, 1e-6 * aft[0].volume_m3);  // fore-and-aft symmetric
}

TEST(Compartments, PlacementFromGeometry) {
  const fh::Hull hull = ft::box_barge();
  const auto c = fc::build_compartments(hull, {box_compartment("W", {40, 60}, {6, 10}, {2, 10}),
                                               box_compartment("C", {20, 45}, {-10, 10}, {0, 2})});
  const std::vector<double> zones = {0, 20, 40, 60, 80, 100};
  const fc::Placement w = fc::place(c[0], hull, zones, 5.0);
  EXPECT_EQ(w.side, fc::Side::port);
  EXPECT_EQ(w.first_zone, 3);
  EXPECT_EQ(w.last_zone, 3);
  EXPECT_NEAR(w.b_m, 4.0, 1e-9);  // shell at 10 m, inboard boundary at 6 m
  const fc::Placement dbl = fc::place(c[1], hull, zones, 5.0);
  EXPECT_EQ(dbl.side, fc::Side::centre);
  EXPECT_EQ(dbl.first_zone, 2);
  EXPECT_EQ(dbl.last_zone, 3);
  EXPECT_NEAR(dbl.b_m, 10.0, 1e-12);
  EXPECT_NEAR(dbl.z_top_m, 2.0, 1e-12);
  EXPECT_THROW(fc::place(c[0], hull, {0, 20, 40}, 5.0), floodline::InputError);
}

TEST(Compartments, HalfBreadthsInOnePassAreEachStationsOwn) {
  // half_breadths_m tries each triangle only at the stations within its x extent; half_breadth_m tries every
  // triangle. On the Wigley hull, at its mesh stations (where edges lie in the plane x = const), between
  // them, past its ends, given out of order and twice: the same bits at every station and height.
  const fh::Hull hull = ft::wigley();
  std::vector<double> xs = {-1.0, 0.0, 100.0, 101.0, 50.0, 37.5, 0.625, 99.4, 12.3456789, 50.0, 1.25};
  for (int k = 0; k < 40; ++k) xs.push_back(100.0 * ((k * 37) % 40) / 39.0);
  for (double z : {0.0, 1.0, 3.3, 6.25, 9.9}) {
    const std::vector<double> all = fc::half_breadths_m(hull, xs, z);
    ASSERT_EQ(all.size(), xs.size());
    for (std::size_t k = 0; k < xs.size(); ++k)
      EXPECT_EQ(all[k], fc::half_breadth_m(hull, xs[k], z)) << "x = " << xs[k] << ", z = " << z;
  }
  EXPECT_GT(fc::half_breadth_m(hull, 50.0, 3.3), 0.0);  // the stations do reach the hull
  EXPECT_TRUE(fc::half_breadths_m(hull, {}, 3.0).empty());
  // The box's end faces lie in the planes of its end stations, and every shell triangle there starts or
  // ends on them: a station at either end is reached only by triangles it bounds, at the end of its range.
  const fh::Hull box = ft::box_barge();
  const double length = box.particulars().length_m, half_b = 0.5 * box.particulars().breadth_m;
  const std::vector<double> ends = fc::half_breadths_m(box, {length, 0.0, 0.5 * length}, 2.0);
  for (std::size_t k = 0; k < ends.size(); ++k) EXPECT_EQ(ends[k], half_b) << k;
}

TEST(Permeability, SolasTable) {
  EXPECT_EQ(fc::solas_permeability(fc::SpaceType::stores).ds, 0.60);
  EXPECT_EQ(fc::solas_permeability(fc::SpaceType::machinery).dl, 0.85);
  EXPECT_EQ(fc::solas_permeability(fc::SpaceType::dry_cargo).ds, 0.70);
  EXPECT_EQ(fc::solas_permeability(fc::SpaceType::dry_cargo).dp, 0.80);
  EXPECT_EQ(fc::solas_permeability(fc::SpaceType::ro_ro).dp, 0.90);
  EXPECT_EQ(fc::solas_permeability(fc::SpaceType::ro_ro).dl, 0.95);
  EXPECT_THROW(fc::parse_space_type("garage", "w"), floodline::InputError);
}

TEST(Compartments, OwnMeshIsClippedByTheHullAndChecked) {
  // A box mesh standing out of the hull's side: only hull ∩ mesh counts. The same room as a box gives the
  // same compartment; an open mesh is rejected.
  const fh::Hull hull = ft::box_barge();
  fc::CompartmentDefinition m;
  m.name = "MESH";
  m.where = "room.off";
  m.mesh = ft::translated(fh::make_box_mesh(20, 30, 4), {40, 0, 0});  // x 40–60, y −15…15, z 0–4
  const auto a = fc::build_compartments(hull, {m});
  const auto b = fc::build_compartments(hull, {box_compartment("BOX", {40, 60}, {-15, 15}, {0, 4})});
  EXPECT_NEAR(a[0].volume_m3, 20 * 20 * 4, 1e-9);
  EXPECT_NEAR(a[0].volume_m3, b[0].volume_m3, 1e-9);
  EXPECT_NEAR(a[0].bounds.y_m[1], 10.0, 1e-12);
  // Overlap with a box compartment is measured on the geometry.
  try {
    fc::build_compartments(hull, {m, box_compartment("UP", {50, 70}, {-10, 10}, {2, 10})});
    FAIL() << "overlap accepted";
  } catch (const floodline::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("overlap by 400"), std::string::npos) << e.what();
  }
  fc::CompartmentDefinition open = m;
  open.mesh->triangles.pop_back();
  EXPECT_THROW(fc::build_compartments(hull, {open}), floodline::MeshError);
}

TEST(Capsize, AShipFloodedBeyondItsTrimStandsOnEndAndHasNoDraft) {
  // The 100 x 20 x 10 m box barge (Δ 10 250 t, G at x 50 m, KG 6 m) with its forward 40 m open to the sea
  // (μ 0.95): the aft 60 m hold 12 710 t, but their centre of buoyancy cannot come forward of x ≈ 35 m at
  // any trim that keeps the ship's bottom down, so the only balance is the barge past standing on its bow.
  // That is a capsize by the head, and the waterplane has no draft or trim (a trim in metres, tan of an angle
  // past 90°, would read as the opposite trim: +1 241 m "by the stern" was shown before).
  fh::Hull hull = fh::make_hull(fh::make_box_mesh(100, 20, 10), {100, 20, 10, 50}, "box 100 x 20 x 10");
  const auto comps =
      fc::build_compartments(hull, {box_compartment("F", {60, 100}, {-10, 10}, {0, 10}, 0.95)});
  fc::LoadingCondition lc;
  lc.items.push_back({"barge", 10250.0, {50.0, 0.0, 6.0}});
  const fc::DamageResult r = fc::flood({hull, comps, {}, {}}, lc, {"FWD", {0}});
  ASSERT_EQ(r.status, fc::DamageStatus::capsizes) << r.message;
  ASSERT_EQ(r.equilibrium.status, fh::EquilibriumStatus::converged);
  EXPECT_LT(r.equilibrium.attitude.trim_angle_rad, -90.0 * kDeg);
  EXPECT_FALSE(r.equilibrium.waterplane_defined);
  EXPECT_NE(r.message.find("standing on end"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("founders by the head"), std::string::npos) << r.message;
}

TEST(Capsize, AnUnstableBalanceSaysWhereItIs) {
  // The same barge with KG 9.9 m and its midship 10 m open to the sea: the flooded ship balances upright with
  // GM ≈ −1.1 m and has no stable heel. The message gives the balance's heel, trim angle and GM, from the
  // result.
  fh::Hull hull = fh::make_hull(fh::make_box_mesh(100, 20, 10), {100, 20, 10, 50}, "box 100 x 20 x 10");
  const auto comps = fc::build_compartments(hull, {box_compartment("M", {45, 55}, {-10, 10}, {0, 10}, 0.95)});
  fc::LoadingCondition lc;
  lc.items.push_back({"barge", 10250.0, {50.0, 0.0, 9.9}});
  const fc::DamageResult r = fc::flood({hull, comps, {}, {}}, lc, {"MID", {0}});
  ASSERT_EQ(r.status, fc::DamageStatus::capsizes) << r.message;
  const fh::Equilibrium& e = r.equilibrium;
  ASSERT_EQ(e.status, fh::EquilibriumStatus::converged);
  EXPECT_TRUE(e.waterplane_defined);
  EXPECT_LT(e.gm_m, -0.5);
  EXPECT_LT(std::abs(e.attitude.heel_rad), 0.05 * kDeg);
  std::ostringstream gm;
  gm.setf(std::ios::fixed);
  gm.precision(3);
  gm << "has GM " << e.gm_m << " m";
  EXPECT_NE(r.message.find("no stable floating position"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("at 0.0° heel and 0.0° trim, "), std::string::npos) << r.message;
  EXPECT_NE(r.message.find(gm.str()), std::string::npos) << r.message;
}

TEST(Capsize, NoStableHeelAnywhereIsCapsizeNotAFailure) {
  // The box barge with the port half of a 40 m midship length open to the sea (D 6 m deck, KG 6.5 m,
  // Δ 8200 t): GZ, held at any heel from −89° to 89°, heels it further to port everywhere but through an
  // unstable balance at about +39°. There is no floating position to find: the status is capsizes.
  fh::Hull hull = fh::make_hull(fh::make_box_mesh(100, 20, 6), {100, 20, 6, 50}, "box 100 x 20 x 6");
  const auto comps = fc::build_compartments(hull, {box_compartment("MP", {30, 70}, {0, 10}, {0, 6}, 1.0)});
  fc::LoadingCondition lc;
  lc.items.push_back({"barge", 8200.0, {50.0, 0.0, 6.5}});
  const fc::DamageResult r = fc::flood({hull, comps, {}, {}}, lc, {"HALF", {0}});
  EXPECT_EQ(r.status, fc::DamageStatus::capsizes) << r.message;
  EXPECT_NE(r.message.find("capsizes"), std::string::npos);
}
