// The example ships' hulls and carved compartments with their flat faces (bulkheads, decks, tank tops)
// integrated as polygons agree with the same meshes integrated triangle by triangle at every plane: the
// geometry the index runs on, not only the test prisms of tests/hull/flat_faces_test.cpp.
#include <gtest/gtest.h>

#include "flat_faces.hpp"
#include "floodline/io/ship_file.hpp"

namespace fe = floodline::engine;

namespace {

void compare_ship(const char* path, std::size_t planes_per_geometry) {
  const fe::Ship ship = floodline::io::load_ship(path);
  std::size_t edges = 0, with_faces = 0;
  edges += floodline::testing::compare_random_planes(ship.hull.mesh(), static_cast<int>(planes_per_geometry),
                                                     ship.hull.particulars(), "hull");
  for (const auto& c : ship.compartments) {
    const std::size_t e = floodline::testing::compare_random_planes(
        c.geometry.mesh(), static_cast<int>(planes_per_geometry), c.geometry.particulars(), c.name);
    edges += e;
    with_faces += e > 0 ? 1 : 0;
  }
  // Most rooms have at least one bulkhead or deck of three triangles or more.
  EXPECT_GT(with_faces, ship.compartments.size() / 2) << path;
  EXPECT_GT(edges, 0u);
}

}  // namespace

TEST(FlatFacesShips, CargoShipHullAndCompartments) {
  compare_ship(FLOODLINE_EXAMPLES "/cargo-ship/ship.yaml", 300);
}

TEST(FlatFacesShips, RoRoHullAndCompartments) {
  compare_ship(FLOODLINE_EXAMPLES "/ro-ro/ship.yaml", 100);
}
