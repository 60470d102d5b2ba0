// GZ curve summaries, KN cross curves, and the solver on harder cases.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <vector>

#include "floodline/base/error.hpp"
#include "floodline/hull/equilibrium.hpp"
#include "test_hulls.hpp"

namespace fh = floodline::hull;
namespace ft = floodline::testing;
using ft::TransomWithTanks;

namespace {
constexpr double kDeg = 3.14159265358979323846 / 180.0;
std::vector<double> heels(double a, double step, double b) {
  std::vector<double> h;
  for (double x = a; x <= b + 1e-9; x += step) h.push_back(x * kDeg);
  return h;
}

}  // namespace

TEST(GzCurve, BoxBargeSummary) {
  const fh::Hull hull = ft::box_barge();
  const fh::MassProperties m{10250.0, {50.0, 0.0, 6.0}};
  const fh::GzCurve c = fh::gz_curve(hull, m, heels(0, 1, 90), {});
  ASSERT_EQ(c.status, fh::EquilibriumStatus::converged);
  ASSERT_EQ(c.points.size(), 91u);
  // At 90° the box lies on its side with B at half depth (5 m) below G (6 m): GZ = -1 m exactly, so the
  // curve vanishes between 60° (GZ = 1.1479 m) and 90°.
  EXPECT_NEAR(c.points[90].gz_m, -1.0, 1e-9);
  ASSERT_TRUE(c.vanishing_found);
  EXPECT_GT(c.vanishing_angle_rad, 60 * kDeg);
  EXPECT_LT(c.vanishing_angle_rad, 90 * kDeg);
  EXPECT_NEAR(c.range_rad, c.vanishing_angle_rad, 1e-12);
  double best = 0;
  for (const auto& p : c.points) best = std::max(best, p.gz_m);
  EXPECT_EQ(c.gz_max_m, best);
  EXPECT_NEAR(c.heel_at_gz_max_rad, 37 * kDeg, 1.5 * kDeg);
}

TEST(GzCurve, VanishingAngleIsInterpolatedWhereGzChangesSign) {
  const fh::Hull hull = ft::box_barge();
  const fh::MassProperties m{10250.0, {50.0, 0.0, 8.5}};  // high KG: GZ vanishes well before 90°
  const fh::GzCurve c = fh::gz_curve(hull, m, heels(0, 2, 90), {});
  ASSERT_TRUE(c.vanishing_found);
  // Refine around the reported angle: GZ changes sign within the 2° interval around it.
  const double v = c.vanishing_angle_rad;
  EXPECT_GT(fh::gz_at_heel(hull, m, v - 2 * kDeg, {}).gz_m, 0.0);
  EXPECT_LT(fh::gz_at_heel(hull, m, v + 2 * kDeg, {}).gz_m, 0.0);
  EXPECT_NEAR(c.range_rad, v, 1e-12);
}

TEST(KnCurve, EqualsGzPlusKgSinOnAPrism) {
  // For a prismatic hull free trim stays zero, so KN = GZ + KG sin φ exactly.
  const fh::Hull hull = ft::box_barge();
  const std::vector<double> h = heels(0, 10, 80);
  const std::vector<fh::GzPoint> kn = fh::kn_curve(hull, 10250.0, 50.0, h, {});
  const fh::GzCurve gz = fh::gz_curve(hull, {10250.0, {50.0, 0.0, 6.0}}, h, {});
  for (std::size_t i = 0; i < h.size(); ++i)
    EXPECT_NEAR(kn[i].gz_m, gz.points[i].gz_m + 6.0 * std::sin(h[i]), 1e-9);
}

TEST(GzCurve, FreeTrimMovesTheTrimOfAnAsymmetricHull) {
  // The transom hull is not symmetric fore and aft: heeling changes the trim needed for balance.
  const fh::Hull hull = ft::transom_hull();
  const fh::Hydrostatics h = fh::hydrostatics(hull, {6.0, 0.0, 0.0}, {});
  const fh::MassProperties m{h.displacement_t, {h.lcb_m, 0.0, 5.5}};
  const fh::GzPoint p0 = fh::gz_at_heel(hull, m, 0.0, {});
  const fh::GzPoint p60 = fh::gz_at_heel(hull, m, 60 * kDeg, {});
  ASSERT_EQ(p60.status, fh::EquilibriumStatus::converged);
  EXPECT_NEAR(p0.waterplane.trim_m, 0.0, 1e-8);
  EXPECT_GT(std::abs(p60.waterplane.trim_m), 0.01);
}

TEST(GzCurve, WarmStartDoesNotChangeTheAnswer) {
  const fh::Hull hull = ft::wigley();
  const fh::MassProperties m{2777.0, {50.0, 0.0, 4.0}};
  const fh::GzCurve c = fh::gz_curve(hull, m, heels(0, 1, 80), {});
  for (std::size_t i = 0; i < c.points.size(); i += 13) {
    const fh::GzPoint cold = fh::gz_at_heel(hull, m, c.points[i].heel_rad, {});
    EXPECT_NEAR(cold.gz_m, c.points[i].gz_m, 1e-9);
  }
}

TEST(Equilibrium, BadMassIsAnInputError) {
  const fh::Hull hull = ft::box_barge();
  EXPECT_THROW(fh::solve_equilibrium(hull, {-5.0, {50, 0, 6}}, {}), floodline::InputError);
  EXPECT_THROW(fh::solve_equilibrium(hull, {100.0, {std::nan(""), 0, 6}}, {}), floodline::InputError);
  fh::Environment env;
  env.water_density_t_per_m3 = 0;
  EXPECT_THROW(fh::solve_equilibrium(hull, {100.0, {50, 0, 6}}, env), floodline::InputError);
}

TEST(GzPoint, SlopesAreExactOnABoxBarge) {
  // Below deck-edge immersion (26.6°) a box's heeled waterplane passes through the upright waterline's
  // centre, so the plane offset is c = T cos φ with T = 5 m: dc/dφ = −T sin φ; G amidships keeps trim at 0.
  const fh::Hull hull = ft::box_barge();
  const fh::MassProperties m{10250.0, {50.0, 0.0, 6.0}};
  for (double deg : {0.0, 5.0, 12.0, 20.0}) {
    const fh::GzPoint p = fh::gz_at_heel(hull, m, deg * kDeg, {});
    ASSERT_EQ(p.status, fh::EquilibriumStatus::converged);
    EXPECT_NEAR(p.offset_slope_m_per_rad, -5.0 * std::sin(deg * kDeg), 1e-9) << deg;
    EXPECT_NEAR(p.trim_slope, 0.0, 1e-12) << deg;
  }
}

TEST(GzPoint, SlopesMatchCentralDifferencesOnAnAsymmetricHull) {
  // The transom hull trims as it heels. Central differences over ±δ: truncation δ²/6·|x'''| ~ 1e-9, and the
  // solver's tolerances divided by 2δ: the offset's (10⁻¹² of the volume over the waterplane area, ~10⁻¹¹ m)
  // gives 5·10⁻⁸ m/rad, the trim's (the lever tolerance 10⁻¹⁰·L over BML, ~10⁻¹⁰ rad) 5·10⁻⁷.
  const fh::Hull hull = ft::transom_hull();
  const fh::Hydrostatics h = fh::hydrostatics(hull, {6.0, 0.0, 0.0}, {});
  const fh::MassProperties m{h.displacement_t, {h.lcb_m, 0.0, 5.5}};
  constexpr double kDelta = 1e-4;
  for (double deg : {10.0, 30.0, 50.0}) {
    const fh::GzPoint p = fh::gz_at_heel(hull, m, deg * kDeg, {});
    const fh::GzPoint lo = fh::gz_at_heel(hull, m, deg * kDeg - kDelta, {});
    const fh::GzPoint hi = fh::gz_at_heel(hull, m, deg * kDeg + kDelta, {});
    ASSERT_EQ(p.status, fh::EquilibriumStatus::converged);
    const double dc = (hi.attitude.offset_m - lo.attitude.offset_m) / (2 * kDelta);
    const double dt = (hi.attitude.trim_angle_rad - lo.attitude.trim_angle_rad) / (2 * kDelta);
    EXPECT_GT(std::abs(p.trim_slope), 1e-3) << deg;  // the case is not trivial
    EXPECT_NEAR(p.offset_slope_m_per_rad, dc, 1e-7) << deg;
    EXPECT_NEAR(p.trim_slope, dt, 1e-6) << deg;
  }
}

TEST(GzCurve, HermiteGuessIsCloserThanTheTurnedPlane) {
  // Each point's guess from the points before it (their values and slopes) against where that point
  // converged, and the previous point's plane turned to the new heel (what a curve's second point gets).
  const fh::Hull hull = ft::transom_hull();
  const fh::Hydrostatics h = fh::hydrostatics(hull, {6.0, 0.0, 0.0}, {});
  const fh::MassProperties m{h.displacement_t, {h.lcb_m, 0.0, 5.5}};
  const fh::GzCurve c = fh::gz_curve(hull, m, heels(0, 1, 40), {});
  ASSERT_EQ(c.status, fh::EquilibriumStatus::converged);
  double sum = 0, sum_turned = 0;
  for (std::size_t k = 3; k < c.points.size(); ++k) {
    const std::vector<fh::GzPoint> before(c.points.begin(), c.points.begin() + static_cast<long>(k));
    const fh::GzPoint& p = c.points[k];
    const std::optional<fh::Attitude> g = fh::next_gz_guess(before, p.heel_rad);
    const std::optional<fh::Attitude> turned = fh::next_gz_guess(before.back(), p.heel_rad);
    ASSERT_TRUE(g && turned);
    const double err = std::abs(g->offset_m - p.attitude.offset_m);
    const double err_turned = std::abs(turned->offset_m - p.attitude.offset_m);
    const double terr = std::abs(g->trim_angle_rad - p.attitude.trim_angle_rad);
    const double terr_turned = std::abs(turned->trim_angle_rad - p.attitude.trim_angle_rad);
    // The waterline crossing the mesh's vertices puts kinks in the second derivative, which no polynomial
    // follows: the worst points here are 1/125 of the turned plane's error, most 1/1000 or less.
    EXPECT_LT(err, err_turned / 20) << k;
    EXPECT_LT(terr, terr_turned / 20) << k;
    sum += err;
    sum_turned += err_turned;
  }
  EXPECT_LT(sum, sum_turned / 300);  // 1/1500 measured: the points between kinks are far better
}

TEST(GzPoint, EveryPointBalancesExactlyAtItsAttitude) {
  // The transom hull (it trims as it heels) with two partly filled tanks, a GZ curve of 1° steps: most
  // points end on a last Newton step of ≤ 10⁻⁹ taken to first order instead of by a new evaluation
  // (equilibrium.cpp, kFirstOrderStep). Integrated afresh at each returned attitude, the body must balance
  // to the solver's tolerances and give the returned GZ. The GZ differs from the fresh one only by the
  // step's second-order terms (~10⁻¹⁵ m) and by the liquids' levels, each within 10⁻¹³ of its tank's
  // volume (a moment of 10⁻¹³·V_tank·(tank extent), over Δ): that is the bound asserted.
  const TransomWithTanks ship;
  const fh::FloatingBody& body = ship.body;
  const fh::Hull &hull = ship.hull, &wing = ship.wing, &fore = ship.fore;
  const fh::Environment env;
  const fh::EquilibriumOptions o;
  const fh::GzCurve c = fh::gz_curve(body, heels(0, 1, 50), env, o);
  ASSERT_EQ(c.status, fh::EquilibriumStatus::converged);
  const double vt = body.displacement_t() / env.water_density_t_per_m3;
  const double length = hull.particulars().length_m;
  const double gz_bound = 1e-13 * (1.025 * wing.total_volume_m3() * 30 + 0.85 * fore.total_volume_m3() * 15) /
                              body.displacement_t() +
                          1e-14;
  for (const fh::GzPoint& p : c.points) {
    ASSERT_EQ(p.status, fh::EquilibriumStatus::converged) << p.heel_rad / kDeg;
    const double st = std::sin(p.attitude.trim_angle_rad), ct = std::cos(p.attitude.trim_angle_rad);
    const double sh = std::sin(p.heel_rad), ch = std::cos(p.heel_rad);
    const Eigen::Vector3d n = fh::attitude_normal(p.heel_rad, p.attitude.trim_angle_rad);
    const Eigen::Vector3d el(ct, -st * sh, -st * ch), et(0.0, ch, -sh);
    const fh::ImmersedIntegrals in = fh::integrate_immersed(hull, n, p.attitude.offset_m);
    const Eigen::Vector3d g = body.centre_of_gravity_m(n);
    const Eigen::Vector3d d = in.volume_moment_m4 - in.volume_m3 * g;
    EXPECT_LE(std::abs(in.volume_m3 - vt), o.volume_tolerance * vt) << p.heel_rad / kDeg;
    EXPECT_LE(std::abs(d.dot(el)), o.lever_tolerance_m * length * vt) << p.heel_rad / kDeg;
    EXPECT_NEAR(p.gz_m, -d.dot(et) / in.volume_m3, gz_bound) << p.heel_rad / kDeg;
  }
}

TEST(GzPoint, ScreenedPointsAreWithinTheirCorrections) {
  // A screened point (GzAccuracy::screened) is the guess's evaluation and Newton's step from it to first
  // order, the liquids levelled (or turned) at the step's attitude. Along a curve screened point by point,
  // each is compared with the point converged from the same guess and the same level starts: their GZ must
  // differ by less than the corrections the screened step made (GzPoint::screen_gz_m — FloodingOptions takes
  // ten times that as its margin), and the screened plane must lie within its step of the converged one.
  const TransomWithTanks ship;
  const fh::FloatingBody& body = ship.body;
  const fh::Environment env;
  fh::LiquidLevelHints hints;
  std::vector<fh::GzPoint> curve;
  int screened = 0;
  double worst = 0.0;  // the largest |GZ difference| / screen_gz_m seen
  for (const double heel : heels(0, 1, 40)) {
    const std::optional<fh::Attitude> guess = fh::next_gz_guess(curve, heel);
    fh::LiquidLevelHints same = hints;
    curve.push_back(
        fh::gz_at_heel(body, heel, env, {}, guess ? &*guess : nullptr, &hints, fh::GzAccuracy::screened));
    const fh::GzPoint& p = curve.back();
    ASSERT_EQ(p.status, fh::EquilibriumStatus::converged) << heel / kDeg;
    const fh::GzPoint q = fh::gz_at_heel(body, heel, env, {}, guess ? &*guess : nullptr, &same);
    ASSERT_EQ(q.status, fh::EquilibriumStatus::converged) << heel / kDeg;
    EXPECT_FALSE(q.screened);
    EXPECT_EQ(q.screen_gz_m, 0.0);
    if (!p.screened) {
      EXPECT_EQ(p.gz_m, q.gz_m) << heel / kDeg;  // not screened: the converged point itself
      continue;
    }
    ++screened;
    EXPECT_GT(p.screen_gz_m, 0.0) << heel / kDeg;
    EXPECT_TRUE(std::isnan(p.keel_draft_m)) << heel / kDeg;  // not searched for a screened point
    EXPECT_LE(std::abs(p.gz_m - q.gz_m), p.screen_gz_m) << heel / kDeg;
    EXPECT_LE(std::abs(p.attitude.offset_m - q.attitude.offset_m), p.screen_offset_m) << heel / kDeg;
    EXPECT_LE(std::abs(p.attitude.trim_angle_rad - q.attitude.trim_angle_rad), p.screen_trim_rad)
        << heel / kDeg;
    worst = std::max(worst, std::abs(p.gz_m - q.gz_m) / p.screen_gz_m);
  }
  // Upright (no guess) and the first point after it are converged; the rest of the curve is screened.
  EXPECT_GE(screened, 35);
  // On the Ro-Ro's mesh the worst point reached 0.094 of its corrections (waterlines crossing vertices);
  // on this hull, where a 1° step crosses few, the remainder is second order: 4·10⁻⁶ of them measured, so
  // 10⁻⁴ fails when a first-order term is left out (without the turned liquids' −Cc·δn: 7·10⁻⁴).
  EXPECT_LT(worst, 1e-4);
}

TEST(GzCurve, LiquidLevelsAlongTheCurveAreTheLevelsAndTheirSlopes) {
  // What gz_at_heel keeps of each liquid along a curve (LiquidLevelHints::along_curve), from which the next
  // point's first levels start: the level's offset at the point's attitude and its slope in heel along the
  // curve. Checked against level_liquid afresh at the attitude and against central differences along the
  // curve; and the curve with those starts against points computed without any (each level converges to
  // its tolerance wherever it starts, so the GZ agree to the liquids' level tolerance).
  const TransomWithTanks ship;
  const fh::FloatingBody& body = ship.body;
  const fh::Hull &hull = ship.hull, &wing = ship.wing, &fore = ship.fore;
  const fh::Environment env;
  const fh::GzCurve c = fh::gz_curve(body, heels(0, 1, 30), env);
  ASSERT_EQ(c.status, fh::EquilibriumStatus::converged);
  const double gz_bound = 1e-13 * (1.025 * wing.total_volume_m3() * 30 + 0.85 * fore.total_volume_m3() * 15) /
                              body.displacement_t() +
                          1e-14;
  fh::LiquidLevelHints hints;
  std::vector<fh::GzPoint> curve;
  int checked = 0;
  for (const double heel : heels(0, 1, 30)) {
    const std::optional<fh::Attitude> guess = fh::next_gz_guess(curve, heel);
    curve.push_back(fh::gz_at_heel(body, heel, env, {}, guess ? &*guess : nullptr, &hints));
    const fh::GzPoint& p = curve.back();
    ASSERT_EQ(p.status, fh::EquilibriumStatus::converged) << heel / kDeg;
    // The same curve as gz_curve's (which keeps its hints the same way), and a point without any start.
    EXPECT_EQ(p.gz_m, c.points[curve.size() - 1].gz_m) << heel / kDeg;
    const fh::GzPoint cold = fh::gz_at_heel(body, heel, env, {}, guess ? &*guess : nullptr);
    EXPECT_NEAR(p.gz_m, cold.gz_m, gz_bound + 1e-10 * hull.particulars().length_m) << heel / kDeg;
    ASSERT_FALSE(hints.along_curve.empty());
    const fh::LiquidLevelHints::CurvePoint& kept = hints.along_curve.back();
    EXPECT_EQ(kept.heel_rad, heel);
    ASSERT_LE(hints.along_curve.size(), 3u);
    auto level_at = [&](std::size_t i, double dh) {
      const double t = p.attitude.trim_angle_rad + p.trim_slope * dh;
      return fh::level_liquid(body.liquids[i], fh::attitude_normal(heel + dh, t), 0.0).offset_m;
    };
    for (std::size_t i = 0; i < body.liquids.size(); ++i) {
      // The level to its 10⁻¹³ volume tolerance: offsets within 10⁻¹³·V/A of each other (A ≥ 30 m²).
      EXPECT_NEAR(kept.offset_m[i], level_at(i, 0.0), 1e-12) << heel / kDeg << " liquid " << i;
      if (heel < 1.5 * kDeg) continue;  // the slope at upright, where the central difference crosses it
      const double d = 1e-5;
      const double slope = (level_at(i, d) - level_at(i, -d)) / (2 * d);
      // The difference's error: d²/6 times the third derivative (~1 m per rad³ here) plus the levels' 10⁻¹²
      // m over 2·10⁻⁵; where a vertex lies within d the difference straddles a kink in the curvature.
      EXPECT_NEAR(kept.offset_slope_m_per_rad[i], slope, 1e-6 + 1e-4 * std::abs(slope)) << heel / kDeg;
      ++checked;
    }
  }
  EXPECT_GT(checked, 50);
}

TEST(Equilibrium, ItsGzPointIsTheCurvesFirstPoint) {
  // A damaged-style equilibrium (G off the centreline, two slack tanks): the GZ point it carries is the one a
  // fixed-heel solve at its heel, started on its plane, finds: GZ 0 to the lever tolerance, the same plane,
  // slopes and keel draft. flood() takes it as the first point of the curve from θe instead of solving it
  // again.
  const TransomWithTanks ship;
  const fh::Environment env;
  const fh::EquilibriumOptions o;
  const fh::Equilibrium e = fh::solve_equilibrium(ship.body, env, o);
  ASSERT_EQ(e.status, fh::EquilibriumStatus::converged);
  ASSERT_GT(std::abs(e.attitude.heel_rad), 0.5 * kDeg);  // heeled, and trimmed by the transom
  const fh::GzPoint& q = e.gz_point;
  ASSERT_EQ(q.status, fh::EquilibriumStatus::converged);
  EXPECT_EQ(q.heel_rad, e.attitude.heel_rad);
  EXPECT_EQ(q.attitude.offset_m, e.attitude.offset_m);
  EXPECT_EQ(q.attitude.trim_angle_rad, e.attitude.trim_angle_rad);
  const double length = ship.hull.particulars().length_m;
  EXPECT_LE(std::abs(q.gz_m), o.lever_tolerance_m * length);
  fh::LiquidLevelHints hints = e.liquid_levels;
  const fh::GzPoint p = fh::gz_at_heel(ship.body, e.attitude.heel_rad, env, o, &e.attitude, &hints);
  ASSERT_EQ(p.status, fh::EquilibriumStatus::converged);
  EXPECT_NEAR(q.gz_m, p.gz_m, 2 * o.lever_tolerance_m * length);
  EXPECT_NEAR(q.attitude.offset_m, p.attitude.offset_m, 1e-9);
  EXPECT_NEAR(q.attitude.trim_angle_rad, p.attitude.trim_angle_rad, 1e-10);
  EXPECT_NEAR(q.offset_slope_m_per_rad, p.offset_slope_m_per_rad, 1e-6 * std::abs(p.offset_slope_m_per_rad));
  EXPECT_NEAR(q.trim_slope, p.trim_slope, 1e-6 * std::abs(p.trim_slope) + 1e-12);
  EXPECT_NEAR(q.keel_draft_m, p.keel_draft_m, 1e-9);
  // And the liquids' levels there, as a curve's first point records them for the next.
  ASSERT_EQ(e.liquid_levels.along_curve.size(), 1u);
  ASSERT_EQ(hints.along_curve.size(), 2u);
  for (std::size_t i = 0; i < ship.body.liquids.size(); ++i)
    EXPECT_NEAR(e.liquid_levels.along_curve[0].offset_m[i], hints.along_curve[1].offset_m[i], 1e-9);
}
