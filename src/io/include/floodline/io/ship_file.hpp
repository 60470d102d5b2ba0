#pragma once
// Ship files (YAML, interfaces.md "Ship file"; every key in docs/ship-file.md) and the offsets tables they
// name. The one place that turns files into the engine's Ship.
#include <string>
#include <vector>

#include "floodline/engine/ship.hpp"
#include "floodline/hull/mesh.hpp"

namespace floodline::io {

// Reads and validates a ship file. Throws InputError naming the file, the line and the key for anything
// that is missing, unknown, malformed or out of range.
engine::Ship load_ship(const std::string& path);

// Offsets table CSV: header x_m,z_m,half_breadth_m; stations in increasing x; points keel to deck.
std::vector<hull::Station> read_offsets_csv(const std::string& path);

}  // namespace floodline::io
