// Ueda's attractor x'' + 0.05x' + x³ = 7.5 cos t: λ₁ = 0.1034 per unit time (Sprott 2003), 10⁵ periods.
#include <gtest/gtest.h>

#include "floodline/engine/dynamics/nonlinear.hpp"
#include "roll_models.hpp"

namespace dyn = floodline::engine::dynamics;

TEST(LyapunovSlow, UedaAttractor) {
    const dyn::Lyapunov l = dyn::lyapunov(floodline::testing::ueda(), {2.5, 0.0}, 1000, 100000, 200);
  EXPECT_NEAR(l.largest, 0.1034, 0.002);
  EXPECT_NEAR(l.sum, -0.05, 1e-6);
}
