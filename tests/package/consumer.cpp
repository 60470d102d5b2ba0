// A library user's program built against the installed package: box barge volume at T = 5 m.
#include <cmath>
#include <cstdio>

#include "floodline/hull/hydrostatics.hpp"

int main() {
  namespace h = floodline::hull;
  const h::Hull hull(h::make_box_mesh(100, 20, 10), {100, 20, 10, 50});
  const h::Hydrostatics r = h::hydrostatics(hull, {5.0, 0.0, 0.0}, {});
  std::printf("volume %.6f m3\n", r.volume_m3);
  return std::abs(r.volume_m3 - 10000.0) < 1e-6 ? 0 : 1;
}
