#pragma once
// Compartment fixtures shared by the compartments and regulations tests.
#include <array>
#include <string>

#include "floodline/compartments/compartment.hpp"

namespace floodline::testing {

// A box compartment (clipped by the hull when carved) with one permeability at every draught.
inline compartments::CompartmentDefinition box_compartment(const std::string& name, std::array<double, 2> x,
                                                           std::array<double, 2> y, std::array<double, 2> z,
                                                           double permeability = 1.0) {
  compartments::CompartmentDefinition d;
  d.name = name;
  d.region = {x, y, z};
  d.permeability = permeability;
  d.where = "test " + name;
  return d;
}

}  // namespace floodline::testing
