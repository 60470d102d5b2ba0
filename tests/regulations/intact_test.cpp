// IS Code 2008 general criteria on curves with closed-form areas.
#include <gtest/gtest.h>

#include <cmath>

#include "floodline/regulations/intact.hpp"

namespace fr = floodline::regulations;

namespace {
constexpr double kRad = 0.017453292519943295769;
}

TEST(IsCode, AreasOfASineCurveMatchTheirClosedForms) {
  // GZ = a·sin 2φ: ∫₀^θ = a(1 − cos 2θ)/2. Trapezoid on 1° steps: relative error ≈ (2·kRad)²/12 ≈ 1e-4.
  const double a = 0.8;
  std::vector<double> h, g;
  for (int d = 0; d <= 90; ++d) {
    h.push_back(d);
    g.push_back(a * std::sin(2 * d * kRad));
  }
  const auto c = fr::is_code_general_criteria(h, g, 2 * a);
  ASSERT_EQ(c.size(), 6u);
  const double a30 = a * (1 - std::cos(60 * kRad)) / 2, a40 = a * (1 - std::cos(80 * kRad)) / 2;
  EXPECT_NEAR(c[0].value, a30, 1.5e-4 * a30);
  EXPECT_NEAR(c[1].value, a40, 1.5e-4 * a40);
  EXPECT_NEAR(c[2].value, a40 - a30, 1.5e-4 * a40);
  EXPECT_NEAR(c[3].value, a, 1e-12);  // the largest GZ at 30° or beyond is the maximum at 45°
  EXPECT_NEAR(c[4].value, 45.0, 1e-12);
  for (const auto& x : c) EXPECT_TRUE(x.passes) << x.description;
}

TEST(IsCode, DownfloodingCutsTheAreasAndShortCurvesFail) {
  std::vector<double> h, g;
  for (int d = 0; d <= 35; ++d) {
    h.push_back(d);
    g.push_back(0.5 * std::sin(2 * d * kRad));
  }
  // The curve stops at 35°: the 0–40° and 30–40° areas cannot be shown, so they fail.
  const auto short_curve = fr::is_code_general_criteria(h, g, 1.0);
  EXPECT_FALSE(short_curve[1].passes);
  EXPECT_FALSE(short_curve[2].passes);
  // With θf = 32° the areas run to 32° and the curve covers them.
  const auto cut = fr::is_code_general_criteria(h, g, 1.0, 32.0);
  EXPECT_NEAR(cut[1].value, 0.5 * (1 - std::cos(64 * kRad)) / 2, 1e-4);
  EXPECT_TRUE(cut[1].passes);
  EXPECT_FALSE(fr::is_code_general_criteria(h, g, 0.1)[5].passes);  // GM 0.1 < 0.15
}
