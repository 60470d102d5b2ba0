// A library user's program built against the installed package: the box barge's volume at T = 5 m, and the
// SOLAS index of examples/cargo-ship loaded from its ship file, against the value the command line prints
// (tests/golden/out/cargo.index.json.out: A = 0.99815851136594…, R = 0.60615…).
#include <cmath>
#include <cstdio>

#include "floodline/floodline.hpp"

int main() {
  namespace h = floodline::hull;
  const h::Hull hull(h::make_box_mesh(100, 20, 10), {100, 20, 10, 50});
  const h::Hydrostatics r = h::hydrostatics(hull, {5.0, 0.0, 0.0}, {});
  std::printf("volume %.6f m3\n", r.volume_m3);
  if (std::abs(r.volume_m3 - 10000.0) > 1e-6) return 1;

  const floodline::engine::Ship ship = floodline::io::load_ship(FLOODLINE_EXAMPLES "/cargo-ship/ship.yaml");
  const floodline::regulations::IndexResult index = floodline::engine::subdivision_index(ship);
  std::printf("A = %.12f, R = %.12f, %zu cases\n", index.attained_index, index.required_index,
              index.results.size());
  return std::abs(index.attained_index - 0.9981585113659446) < 1e-9 &&
                 std::abs(index.required_index - 0.6061538461538462) < 1e-12 && index.results.size() == 543
             ? 0
             : 1;
}
