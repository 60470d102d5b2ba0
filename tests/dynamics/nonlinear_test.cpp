// Nonlinear roll, chaos diagnostics and capsize (verification.md §5).
#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include "floodline/base/error.hpp"
#include "floodline/dynamics/nonlinear.hpp"
#include "roll_models.hpp"

namespace dyn = floodline::dynamics;

namespace {
constexpr double kPi = 3.14159265358979323846;

// The normalised softening oscillator x'' + βx' + x − x³ = F cos ωt (capsize at |x| = 1).
dyn::RollModel softening(double beta, double f, double omega) {
  dyn::RollModel m = dyn::softening_cubic(1.0, 1.0, beta);
  m.forcing = f;
  m.frequency = omega;
  return m;
}

// Melnikov threshold by quadrature along the separatrix velocity v(t): F = β ∫v² / |∫ v e^{iωt}|.
double melnikov_numeric(double beta, double omega, double (*v)(double)) {
  const double a = -60, b = 60;
  const int n = 240000;
  const double h = (b - a) / n;
  double vv = 0;
  std::complex<double> vf = 0;
  for (int k = 0; k <= n; ++k) {
    const double t = a + k * h, w = (k == 0 || k == n) ? 1 : (k % 2 ? 4 : 2);
    vv += w * v(t) * v(t);
    vf += w * v(t) * std::exp(std::complex<double>(0, omega * t));
  }
  return beta * vv / std::abs(vf);  // Simpson weights cancel in the ratio
}
double v_softening(double t) {
  return 1.0 / std::sqrt(2.0) / std::pow(std::cosh(t / std::sqrt(2.0)), 2);
}
double v_escape(double t) {
  return -1.5 * std::tanh(t / 2) / std::pow(std::cosh(t / 2), 2);
}
}  // namespace

TEST(Melnikov, ClosedFormsEqualTheMelnikovIntegral) {
  for (double beta : {0.05, 0.2})
    for (double omega : {0.6, 0.85, 1.2}) {
      EXPECT_NEAR(dyn::melnikov_softening(beta, omega), melnikov_numeric(beta, omega, v_softening),
                  1e-9 * dyn::melnikov_softening(beta, omega));
      EXPECT_NEAR(dyn::melnikov_escape(beta, omega), melnikov_numeric(beta, omega, v_escape),
                  1e-9 * dyn::melnikov_escape(beta, omega));
    }
}

TEST(Lyapunov, ExponentsSumToMinusTheDamping) {
  const dyn::Lyapunov l = dyn::lyapunov(floodline::testing::ueda(), {2.5, 0.0}, 200, 2000, 400);
  EXPECT_NEAR(l.sum, -0.05, 1e-6);
  EXPECT_GT(l.largest, 0.05);  // chaotic
  const dyn::Lyapunov s = dyn::lyapunov(softening(0.1, 0.05, 0.8), {0.0, 0.0}, 200, 500);
  EXPECT_FALSE(s.capsized);
  EXPECT_NEAR(s.sum, -0.1, 1e-6);
  EXPECT_LT(s.largest, 0.0);  // a periodic attractor
}

TEST(Poincare, LinearForcedOscillatorReachesItsSteadyAmplitude) {
  dyn::RollModel m;  // x'' + 0.2x' + x = 0.3 cos 0.7t
  m.damping = 0.2;
  m.forcing = 0.3;
  m.frequency = 0.7;
  const auto pts = dyn::poincare(m, {0.5, 0.0}, 200, 20);
  EXPECT_EQ(dyn::detect_period(pts), 1);
  // Steady state x = A cos(ωt − δ): at t = kT, x = A cos δ, v = A ω sin δ.
  const double w = 0.7, a = 0.3 / std::hypot(1 - w * w, 0.2 * w), d = std::atan2(0.2 * w, 1 - w * w);
  EXPECT_NEAR(pts.back().phi, a * std::cos(d), 1e-8);
  EXPECT_NEAR(pts.back().rate, a * w * std::sin(d), 1e-8);
}

TEST(GzFit, RecoversAQuinticAndKeepsTheVanishingAngle) {
  const double phi_v = 0.9, a1 = 1.2, a3 = -0.4;
  const double a5 = -(a1 / std::pow(phi_v, 4) + a3 / std::pow(phi_v, 2));
  std::vector<double> h, gz;
  for (int k = 0; k <= 30; ++k) {
    const double p = phi_v * k / 30;
    h.push_back(p);
    gz.push_back(a1 * p + a3 * p * p * p + a5 * std::pow(p, 5));
  }
  const dyn::GzFit f = dyn::fit_gz_quintic(h, gz, phi_v);
  EXPECT_NEAR(f.a1, a1, 1e-10);
  EXPECT_NEAR(f.a3, a3, 1e-10);
  EXPECT_NEAR(f.a5, a5, 1e-10);
  EXPECT_NEAR(f.a1 * phi_v + f.a3 * std::pow(phi_v, 3) + f.a5 * std::pow(phi_v, 5), 0.0, 1e-12);
  const dyn::RollModel m = dyn::model_from_gz(f, 9.80665, 8.0, 0.2, 0.01);
  EXPECT_NEAR(m.restoring(phi_v), 0.0, 1e-12);
  EXPECT_NEAR(m.c1, 9.80665 * a1 / (64 * 1.2), 1e-12);  // ω0² = g·GM/(k²(1 + a))
  EXPECT_EQ(m.capsize_angle, phi_v);
}

TEST(Models, Eq15QuinticFactorsIntoItsTwoVanishingAngles) {
  const dyn::RollModel m = dyn::quintic_eq15(0.34, 0.5, 1.0 / 3.0, 0.0014);
  EXPECT_NEAR(m.restoring(0.5), 0.0, 1e-14);
  EXPECT_NEAR(m.restoring(1.0 / 3.0), 0.0, 1e-14);
  EXPECT_NEAR(m.c1, 0.1156, 1e-12);  // the study's ε = ω0² = 0.1156
  EXPECT_NEAR(m.capsize_angle, 1.0 / 3.0, 1e-15);
  EXPECT_THROW(dyn::softening_cubic(0, 1, 0.1), floodline::InputError);
  dyn::RollModel bad;
  bad.damping = -0.1;
  EXPECT_THROW(bad.validate(), floodline::InputError);
  bad.damping = 0.1;
  bad.frequency = 0;
  EXPECT_THROW(bad.validate(), floodline::InputError);
}

TEST(Basin, UnforcedBasinHoldsEveryStateBelowTheSaddleEnergy) {
  const dyn::RollModel m = softening(0.1, 0.0, 0.85);
  dyn::BasinGrid g;
  g.phi_min = -1.2;
  g.phi_max = 1.2;
  g.rate_min = -1.0;
  g.rate_max = 1.0;
  g.phi_points = g.rate_points = 41;
  const dyn::Basin b = dyn::safe_basin(m, g);
  for (int j = 0; j < g.rate_points; ++j)
    for (int i = 0; i < g.phi_points; ++i) {
      const double x = g.phi_min + (g.phi_max - g.phi_min) * i / 40,
                   v = g.rate_min + (g.rate_max - g.rate_min) * j / 40;
      const double energy = 0.5 * v * v + 0.5 * x * x - 0.25 * x * x * x * x;  // saddle energy 1/4
      const bool safe = b.safe[static_cast<std::size_t>(j) * 41 + i];
      if (energy < 0.24 && std::abs(x) < 1) {
        EXPECT_TRUE(safe) << x << " " << v;
      }
      if (std::abs(x) > 1.05 && x * v > 0) {
        EXPECT_FALSE(safe) << x << " " << v;
      }
    }
}

TEST(Basin, ErosionSetsInAboveTheMelnikovThreshold) {
  const double beta = 0.1, omega = 0.85, fm = dyn::melnikov_softening(beta, omega);
  dyn::BasinGrid g;
  g.phi_min = -1.0;
  g.phi_max = 1.0;
  g.rate_min = -0.8;
  g.rate_max = 0.8;
  g.phi_points = g.rate_points = 61;
  g.periods = 16;
  const auto curve =
      dyn::integrity_curve(softening(beta, 0.0, omega), g, {0.5 * fm, 0.9 * fm, 2 * fm, 4 * fm});
  // Below the tangle the basin keeps (almost) all of its area; the integrity falls only above F_M.
  EXPECT_GT(curve[0].integrity, 0.95);
  EXPECT_GT(curve[1].integrity, 0.9);
  EXPECT_LT(curve[3].integrity, curve[1].integrity);
}

TEST(CapsizeBoundary, IsAboveTheMelnikovThresholdAndBelowTheCap) {
  const double beta = 0.1;
  const auto b = dyn::capsize_boundary(softening(beta, 0.0, 1.0), {0.7, 0.85, 1.0}, 1.0, 16);
  for (const auto& p : b) {
    ASSERT_TRUE(p.capsizes_below_max);
    EXPECT_GT(p.forcing, dyn::melnikov_softening(beta, p.frequency));
  }
}

TEST(WorkBudgets, CountsBeyondTheBudgetAreInputErrorsBeforeAnyAllocation) {
  // #19 items 7-8: `--count 2e9`, `--transient 2^31-1` (int overflow in transient + count), `--periods 1e12`,
  // basin grids of 2·10⁴ squared: refused at once, not after minutes or an out-of-memory kill.
  namespace d = floodline::dynamics;
  const d::RollModel m = d::softening_cubic(0.34, 0.6, 0.05);
  EXPECT_THROW(d::poincare(m, {0, 0}, 100, 2'000'000'000), floodline::InputError);
  EXPECT_THROW(d::poincare(m, {0, 0}, 2'147'483'647, 64), floodline::InputError);
  EXPECT_THROW(d::poincare(m, {0, 0}, -1, 64), floodline::InputError);
  EXPECT_THROW(d::simulate(m, {0, 0}, 1e12, 50), floodline::InputError);
  EXPECT_THROW(d::simulate(m, {0, 0}, 1e6, 50), floodline::InputError);  // 5·10⁷ stored samples
  EXPECT_THROW(d::lyapunov(m, {0, 0}, 100, 2'000'000'000), floodline::InputError);
  EXPECT_THROW(d::bifurcation(m, std::vector<double>(10000, 0.01), 1000, 1000), floodline::InputError);
  d::BasinGrid g;
  g.phi_min = g.rate_min = -1;
  g.phi_max = g.rate_max = 1;
  g.phi_points = g.rate_points = 20001;
  EXPECT_THROW(g.validate(), floodline::InputError);
  g.phi_points = g.rate_points = 100;
  EXPECT_NO_THROW(g.validate());
  // Within the budget they run.
  EXPECT_EQ(d::poincare(m, {0, 0}, 10, 8).size(), 8u);
}
