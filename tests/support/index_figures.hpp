#pragma once
// Comparing two indices of one ship whose GZ figures came by different paths (screened or converged GZ
// points, IndexOptions::screen_gz_points): shared by the regulations and engine tests.
#include <gtest/gtest.h>

#include "floodline/regulations/probabilistic.hpp"

namespace floodline::testing {

// Case by case: the same status, θe (the same equilibrium), final set and stop flag; GZmax, the range and
// s within the given tolerances. Returns how many cases have a range that ends short of 16° with s > 0 (an
// opening or GZ vanishing ends it: an interpolation whose ends the screening must converge).
inline int expect_same_figures(const regulations::IndexResult& a, const regulations::IndexResult& b,
                               double gz_tol_m, double range_tol_deg, double s_tol) {
  EXPECT_EQ(a.results.size(), b.results.size());
  int short_ranges = 0;
  for (std::size_t i = 0; i < a.results.size() && i < b.results.size(); ++i) {
    const regulations::CaseResult &x = a.results[i], &y = b.results[i];
    EXPECT_EQ(x.status, y.status) << i;
    EXPECT_EQ(x.theta_e_deg, y.theta_e_deg) << i;
    EXPECT_EQ(x.gz_stopped_at_targets, y.gz_stopped_at_targets) << i;
    EXPECT_EQ(x.final_set, y.final_set) << i;
    EXPECT_NEAR(x.gz_max_m, y.gz_max_m, gz_tol_m) << i;
    EXPECT_NEAR(x.range_deg, y.range_deg, range_tol_deg) << i;
    EXPECT_NEAR(x.s, y.s, s_tol) << i;
    short_ranges += x.range_deg > 0.0 && x.range_deg < 16.0 - 1e-9 && x.s > 0.0 ? 1 : 0;
  }
  return short_ranges;
}

}  // namespace floodline::testing
