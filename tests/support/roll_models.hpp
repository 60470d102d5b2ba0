#pragma once
// Reference roll systems shared by the dynamics tests.
#include "floodline/dynamics/nonlinear.hpp"

namespace floodline::testing {

// Ueda's oscillator x'' + 0.05x' + x³ = 7.5 cos t (Sprott 2003: λ₁ = 0.1034).
inline dynamics::RollModel ueda() {
  dynamics::RollModel m;
  m.damping = 0.05;
  m.c1 = 0;
  m.c3 = 1;
  m.forcing = 7.5;
  m.frequency = 1;
  return m;
}

}  // namespace floodline::testing
