// SOLAS II-1 Part B-1 formulas against the hand-checked vectors of solas-b1.md §12 (tolerances there) and the
// invariants of §5: Σp = 1 over all groups of adjacent zones, Σ over barriers of p·Δr = p, r(B/2) = 1.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <tuple>

#include "floodline/base/error.hpp"
#include "floodline/regulations/solas_b1.hpp"

namespace fr = floodline::regulations;

namespace {
std::vector<double> zones_173() {  // 14 × 12 m + 5 m
  std::vector<double> z{0};
  for (int k = 0; k < 14; ++k) z.push_back(z.back() + 12);
  z.push_back(173);
  return z;
}
}  // namespace

TEST(SolasB1, T1toT4DensityCoefficients) {
  const auto c173 = fr::density_coefficients(173);
  EXPECT_NEAR(c173.j_m, 0.303030303, 1e-8);
  EXPECT_NEAR(c173.j_k, 0.151515152, 1e-8);
  EXPECT_NEAR(c173.b11, -65.34, 1e-8);
  EXPECT_NEAR(c173.b12, 11, 1e-8);  // T1: b0 = 11
  EXPECT_NEAR(c173.b21, -7.26, 1e-8);
  EXPECT_NEAR(c173.b22, 2.2, 1e-8);
  const auto c230 = fr::density_coefficients(230);
  EXPECT_NEAR(c230.j_m, 0.260869565, 1e-6);
  EXPECT_NEAR(c230.j_k, 0.147082, 1e-6);
  EXPECT_NEAR(c230.b11, -64.829786, 1e-6);
  EXPECT_NEAR(c230.b12, 11, 1e-6);
  EXPECT_NEAR(c230.b21, -12.872353, 1e-6);
  EXPECT_NEAR(c230.b22, 3.358005, 1e-6);
  const auto c300 = fr::density_coefficients(300);
  EXPECT_NEAR(c300.j_m, 0.2, 1e-6);
  EXPECT_NEAR(c300.j_k, 0.123324, 1e-6);
  EXPECT_NEAR(c300.b11, -85.292672, 1e-6);
  EXPECT_NEAR(c300.b12, 12.692308, 1e-6);
  EXPECT_NEAR(c300.b21, -28.348652, 1e-6);
  EXPECT_NEAR(c300.b22, 5.669730, 1e-6);
}

TEST(SolasB1, T5toT10P) {
  const auto c = fr::density_coefficients(173);
  EXPECT_NEAR(fr::p_interval(80, 92, 173, c), 0.02282822, 1e-8);
  EXPECT_NEAR(fr::p_interval(0, 12, 173, c), 0.04609619, 1e-8);
  EXPECT_NEAR(fr::p_interval(50, 80, 173, c), 0.10870546, 1e-8);
  EXPECT_NEAR(fr::p_interval(50, 110, 173, c), 0.27948074, 1e-8);
  EXPECT_NEAR(fr::p_interval(0, 173, 173, c), 1.0, 1e-12);
  const std::vector<double> z = {0, 72, 84, 96, 108, 173};
  EXPECT_NEAR(fr::p_zones(z, 2, 2, c), 0.03111883, 1e-8);
  EXPECT_NEAR(fr::p_zones(z, 2, 3, c), 0.01106548, 1e-8);
  // §11: the regulation's density for Ls > 198 m (not a fixed J_k).
  EXPECT_NEAR(fr::p_interval(80, 92, 230, fr::density_coefficients(230)), 0.0134371, 1e-7);
  EXPECT_NEAR(fr::p_interval(80, 92, 300, fr::density_coefficients(300)), 0.0092441, 1e-7);
}

TEST(SolasB1, T11SumOfPOverAllGroupsIsOne) {
  const auto z = zones_173();
  const auto c = fr::density_coefficients(173);
  double sum = 0;
  const int nz = static_cast<int>(z.size()) - 1;
  for (int j = 1; j <= nz; ++j)
    for (int n = 1; j + n - 1 <= nz; ++n) {
      const double p = fr::p_zones(z, j, n, c);
      EXPECT_GE(p, -1e-12);
      sum += p;
    }
  EXPECT_NEAR(sum, 1.0, 1e-12);
}

TEST(SolasB1, SumOfPIsOneForRandomLayoutsIncludingLongShips) {
  std::mt19937 rng(20261214);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    const double ls = 80.0 + 320.0 * u(rng);  // 80..400 m, both density branches
    const int nz = 2 + static_cast<int>(u(rng) * 24);
    std::vector<double> cuts;
    for (int k = 0; k < nz - 1; ++k) cuts.push_back(ls * u(rng));
    std::sort(cuts.begin(), cuts.end());
    std::vector<double> z{0};
    for (double c : cuts)
      if (c - z.back() > 1e-3 * ls && ls - c > 1e-3 * ls) z.push_back(c);
    z.push_back(ls);
    const int zones = static_cast<int>(z.size()) - 1;
    const auto c = fr::density_coefficients(ls);
    const double breadth = 10 + 30 * u(rng);
    double sum = 0;
    for (int j = 1; j <= zones; ++j)
      for (int n = 1; j + n - 1 <= zones; ++n) {
        const double p = fr::p_zones(z, j, n, c);
        EXPECT_GE(p, -1e-12) << "Ls " << ls << " j " << j << " n " << n;
        sum += p;
        // Σ over barriers of p·[r(b_k) - r(b_k-1)] = p, for random bulkhead positions.
        double b1 = 0.5 * breadth * u(rng), b2 = 0.5 * breadth * u(rng);
        if (b1 > b2) std::swap(b1, b2);
        const double parts = fr::p_zones_barrier(z, j, n, b1, 0.0, breadth, c) +
                             fr::p_zones_barrier(z, j, n, b2, b1, breadth, c) +
                             fr::p_zones_barrier(z, j, n, 0.5 * breadth, b2, breadth, c);
        EXPECT_NEAR(parts, p, 1e-12);
      }
    EXPECT_NEAR(sum, 1.0, 1e-12) << "Ls " << ls << ", " << zones << " zones";
  }
}

TEST(SolasB1, T12toT14R) {
  const auto c = fr::density_coefficients(173);
  EXPECT_NEAR(fr::r_factor(80, 92, 4, 173, 26, c), 0.60939665, 1e-8);
  EXPECT_NEAR(fr::r_factor(0, 12, 4, 173, 26, c), 0.52501905, 1e-8);
  EXPECT_NEAR(fr::r_factor(80, 92, 13, 173, 26, c), 1.0, 1e-12);
  EXPECT_NEAR(fr::r_factor(0, 173, 4, 173, 26, c), 0.49724980, 1e-8);
  EXPECT_EQ(fr::r_factor(80, 92, 0, 173, 26, c), 0.0);
  // §9.3: wing only p·r, wing + inboard p·(1 - r); two bulkheads at 2 and 4 m.
  const std::vector<double> z = {0, 80, 92, 173};
  EXPECT_NEAR(fr::p_zones_barrier(z, 2, 1, 4, 0, 26, c), 0.01391144, 1e-8);
  EXPECT_NEAR(fr::p_zones_barrier(z, 2, 1, 13, 4, 26, c), 0.00891678, 1e-8);
  EXPECT_NEAR(fr::p_zones_barrier(z, 2, 1, 2, 0, 26, c), 0.00814571, 1e-8);
  EXPECT_NEAR(fr::p_zones_barrier(z, 2, 1, 4, 2, 26, c), 0.00576573, 1e-8);
  const std::vector<double> z2 = {0, 72, 84, 96, 173};
  EXPECT_NEAR(fr::p_zones_barrier(z2, 2, 2, 4, 0, 26, c), 0.01386568, 1e-8);
}

TEST(SolasB1, T15toT19S) {
  using fr::Edition;
  using fr::ShipType;
  EXPECT_NEAR(fr::s_final(0.10, 14, 10, ShipType::cargo, Edition::solas2009), 0.924074, 1e-6);
  EXPECT_NEAR(fr::s_final(0.10, 14, 10, ShipType::passenger, Edition::solas2009), 0.730545, 1e-6);
  EXPECT_NEAR(fr::s_final(0.10, 14, 10, ShipType::passenger, Edition::solas2020, true), 0.608075, 1e-6);
  EXPECT_NEAR(fr::s_final(0.10, 14, 27, ShipType::cargo, Edition::solas2009), 0.774597 * 0.924074, 1e-6);
  EXPECT_NEAR(fr::s_final(0.30, 40, 0, ShipType::cargo, Edition::solas2009), 1.0, 1e-12);
  EXPECT_NEAR(fr::s_intermediate(0.04, 6, 8, ShipType::passenger), 0.909988, 1e-6);
  EXPECT_EQ(fr::s_intermediate(0.04, 6, 16, ShipType::passenger), 0.0);
  const double mp = fr::moment_passengers_tm(1000, 26);
  EXPECT_NEAR(mp, 877.5, 1e-9);
  EXPECT_NEAR(fr::s_mom(0.08, 15000, mp), 0.683761, 1e-6);
  EXPECT_NEAR(fr::s_mom(0.10, 15000, mp), 1.0, 1e-12);
  EXPECT_NEAR(fr::moment_wind_tm(1500, 8), 146.8489, 1e-4);
}

TEST(SolasB1, SMomIsCappedFromItsCappingGzOn) {
  // 0.04 + M/Δ = 0.0985 m for 877.5 t·m on 15 000 t: from that double on s_mom is exactly 1, below it not.
  for (const double displacement : {15000.0, 16391.0 * 1.025, 3.0, 1e6})
    for (const double m_heel : {877.5, 146.8489, 1e-3, 1234.5678}) {
      const double gz = fr::s_mom_capping_gz_m(displacement, m_heel);
      ASSERT_TRUE(std::isfinite(gz));
      EXPECT_NEAR(gz, 0.04 + m_heel / displacement, 4 * std::numeric_limits<double>::epsilon() * gz);
      EXPECT_EQ(fr::s_mom(gz, displacement, m_heel), 1.0);
      EXPECT_LT(fr::s_mom(std::nextafter(gz, 0.0), displacement, m_heel), 1.0);
      EXPECT_EQ(fr::s_mom(2 * gz, displacement, m_heel), 1.0);
    }
  EXPECT_EQ(fr::s_mom_capping_gz_m(15000, 0.0), -std::numeric_limits<double>::infinity());
  EXPECT_EQ(fr::s_mom_capping_gz_m(0.0, 877.5), std::numeric_limits<double>::infinity());
  EXPECT_EQ(fr::s_mom_capping_gz_m(-1.0, 877.5), std::numeric_limits<double>::infinity());
}

TEST(SolasB1, FinalTargetsAreThoseSFinalCapsAt) {
  using fr::Edition;
  using fr::ShipType;
  const fr::FinalTargets big = fr::s_final_targets(ShipType::passenger, Edition::solas2020, true);
  EXPECT_EQ(big.gz_max_m, 0.20);
  EXPECT_EQ(big.range_deg, 20.0);
  for (const auto& [type, edition, roro] : {std::tuple{ShipType::cargo, Edition::solas2009, true},
                                            std::tuple{ShipType::cargo, Edition::solas2020, true},
                                            std::tuple{ShipType::passenger, Edition::solas2009, true},
                                            std::tuple{ShipType::passenger, Edition::solas2020, false}}) {
    const fr::FinalTargets t = fr::s_final_targets(type, edition, roro);
    EXPECT_EQ(t.gz_max_m, 0.12);
    EXPECT_EQ(t.range_deg, 16.0);
    // At the targets s_final is 1 exactly (θe 0), below either it is not (a fourth root: one ulp below still
    // rounds to 1).
    EXPECT_EQ(fr::s_final(t.gz_max_m, t.range_deg, 0.0, type, edition, roro), 1.0);
    EXPECT_LT(fr::s_final(0.999 * t.gz_max_m, t.range_deg, 0.0, type, edition, roro), 1.0);
    EXPECT_LT(fr::s_final(t.gz_max_m, 0.999 * t.range_deg, 0.0, type, edition, roro), 1.0);
  }
  EXPECT_EQ(fr::s_final(0.20, 20.0, 0.0, ShipType::passenger, Edition::solas2020, true), 1.0);
  EXPECT_LT(fr::s_final(0.20, 19.99, 0.0, ShipType::passenger, Edition::solas2020, true), 1.0);
}

TEST(SolasB1, HeelFactorFollowsTheSquareRootLawNotALinearRamp) {
  // Halfway between θmin and θmax a linear ramp gives 0.5; the regulation gives sqrt(0.5).
  EXPECT_NEAR(fr::heel_factor_k(27.5, fr::ShipType::cargo), std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(fr::heel_factor_k(11.0, fr::ShipType::passenger), std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(fr::heel_factor_k(27.0, fr::ShipType::cargo), 0.774597, 1e-6);
  EXPECT_EQ(fr::heel_factor_k(25.0, fr::ShipType::cargo), 1.0);
  EXPECT_EQ(fr::heel_factor_k(30.0, fr::ShipType::cargo), 0.0);
  EXPECT_EQ(fr::heel_factor_k(-31.0, fr::ShipType::cargo), 0.0);  // |θe|
}

TEST(SolasB1, T20V) {
  EXPECT_NEAR(fr::v_factor(12.0, 7.0), 0.512821, 1e-6);
  EXPECT_NEAR(fr::v_factor(14.8, 7.0), 0.8, 1e-9);
  EXPECT_NEAR(fr::v_factor(18.0, 7.0), 0.936170, 1e-6);
  EXPECT_EQ(fr::v_factor(21.0, 7.0), 1.0);
  EXPECT_EQ(fr::v_factor(6.0, 7.0), 0.0);
}

TEST(SolasB1, T21toT23RequiredIndex) {
  EXPECT_NEAR(fr::required_index_cargo(173), 0.606154, 1e-6);
  EXPECT_NEAR(fr::required_index_cargo(187), 0.622419, 1e-6);
  EXPECT_NEAR(fr::required_index_cargo(90), 0.444926, 1e-6);
  EXPECT_NEAR(fr::required_index_cargo(100), 0.492063, 1e-6);
  EXPECT_NEAR(fr::required_index_cargo(100.0 + 1e-9), 0.492063, 1e-6);  // continuous at 100 m
  EXPECT_THROW(fr::required_index_cargo(79), floodline::InputError);
  EXPECT_NEAR(fr::required_index_passenger_2009(173, 1000, 200), 0.735422, 1e-6);
  EXPECT_NEAR(fr::required_index_passenger_2009(173, 0, 0), 0.675283, 1e-6);
  EXPECT_NEAR(fr::required_index_passenger_2020(399), 0.722, 1e-6);
  EXPECT_NEAR(fr::required_index_passenger_2020(400), 0.722, 1e-6);
  EXPECT_NEAR(fr::required_index_passenger_2020(1000), 0.801156, 1e-6);
  EXPECT_NEAR(fr::required_index_passenger_2020(1350), 0.847330, 1e-6);
  EXPECT_NEAR(fr::required_index_passenger_2020(3000), 0.875514, 1e-6);
  EXPECT_NEAR(fr::required_index_passenger_2020(6000), 0.900556, 1e-6);
  EXPECT_NEAR(fr::required_index_passenger_2020(6001), 0.901369, 1e-6);
  EXPECT_NEAR(fr::required_index_passenger_2020(10000), 0.917333, 1e-6);
  EXPECT_THROW(fr::required_index_passenger_2020(0), floodline::InputError);
  EXPECT_EQ(fr::partial_index_floor(fr::ShipType::cargo), 0.5);
  EXPECT_EQ(fr::partial_index_floor(fr::ShipType::passenger), 0.9);
}

TEST(SolasB1, T24T25FromAGzTable) {
  const std::vector<double> heel = {5, 10, 15, 20, 25, 30}, gz = {0.00, 0.05, 0.09, 0.11, 0.08, -0.02};
  const fr::GzSummary a = fr::summarize_gz_table(heel, gz);
  EXPECT_NEAR(a.theta_v_deg, 29, 1e-9);
  EXPECT_NEAR(a.range_deg, 24, 1e-9);
  EXPECT_NEAR(a.gz_max_m, 0.11, 1e-12);
  EXPECT_NEAR(
      fr::s_final(a.gz_max_m, a.range_deg, a.theta_e_deg, fr::ShipType::cargo, fr::Edition::solas2009),
      0.978482, 1e-6);
  EXPECT_NEAR(
      fr::s_final(a.gz_max_m, a.range_deg, a.theta_e_deg, fr::ShipType::passenger, fr::Edition::solas2009),
      0.978482, 1e-6);
  const fr::GzSummary b = fr::summarize_gz_table(heel, gz, 18.0);
  EXPECT_NEAR(b.theta_v_deg, 18, 1e-9);
  EXPECT_NEAR(b.range_deg, 13, 1e-9);
  EXPECT_NEAR(b.gz_max_m, 0.102, 1e-12);
  EXPECT_NEAR(
      fr::s_final(b.gz_max_m, b.range_deg, b.theta_e_deg, fr::ShipType::cargo, fr::Edition::solas2009),
      0.911613, 1e-6);
}

TEST(SolasB1, AttainedIndexAndPartialDraught) {
  EXPECT_NEAR(fr::attained_index(0.8, 0.7, 0.9), 0.4 * 0.8 + 0.4 * 0.7 + 0.2 * 0.9, 1e-15);
  EXPECT_NEAR(fr::partial_draught_m(10, 5), 8, 1e-12);
}
