// Ueda's attractor x'' + 0.05x' + x³ = 7.5 cos t: λ₁ = 0.1034 per unit time (Sprott 2003), 10⁵ periods at 400
// RK4 steps each (the λ1 + λ2 = −β check then holds to 2e-8; at 200 steps RK4's own contraction error is
// 9e-7).
#include <gtest/gtest.h>

#include "floodline/dynamics/nonlinear.hpp"
#include "roll_models.hpp"

namespace dyn = floodline::dynamics;

TEST(LyapunovSlow, UedaAttractor) {
  const dyn::Lyapunov l = dyn::lyapunov(floodline::testing::ueda(), {2.5, 0.0}, 1000, 100000, 400);
  EXPECT_NEAR(l.largest, 0.1034, 0.002);
  EXPECT_NEAR(l.sum, -0.05, 1e-6);
}
