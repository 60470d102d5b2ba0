#pragma once
// Does the hull look like a ship in ship axes? A mesh drawn in other axes (z down, the bow at x = 0, the
// keel not on the baseline) floats and gives numbers, all of them wrong; these checks turn the common
// mistakes into warnings (issue: real meshes). Each warning says what was seen and which ship-file key
// fixes it.
#include <string>
#include <vector>

#include "floodline/engine/ship.hpp"

namespace floodline::engine {

// The tolerances: keel within 0.5 % of the depth (at least 0.01 m) of z = 0; the hull's y extent centred on
// the centreline and its volume's centroid on it within 0.5 % of the breadth; the lower half of the depth
// not holding more than 5 % more volume per metre than the upper half (an upside-down hull does); the
// forward end not fuller than the aft end by a factor of 1.5 (widest point of the last 3 % of the length);
// ship.breadth_m within 1 % of the hull's greatest breadth at or below the design waterline (the draft of
// the ds condition, else of the heaviest load case; without load cases, the hull's whole breadth).
std::vector<std::string> hull_plausibility_warnings(const Ship& ship);

}  // namespace floodline::engine
