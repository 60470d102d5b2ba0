#pragma once
// The design-study file of `floodline study` and `floodline optimise` (docs/studies.md), and the writer of a
// variant as a ship file that `floodline index` reproduces exactly.
#include <string>

#include "floodline/engine/ship.hpp"
#include "floodline/engine/study.hpp"

namespace floodline::io {

// Reads a study file; the parameters' base values come from `ship` (the plane given in the file must carry
// its compartments' faces). `ship_path` is the ship the command line gives: a `ship:` key in the study
// (relative to the study file) must name the same file. Throws InputError naming the file, line and key.
engine::Study read_study(const std::string& path, const engine::Ship& ship, const std::string& ship_path);

// Writes `variant` (apply_study of the ship read from `base_path`) as a ship file at `out_path`: the base
// file's content with each compartment box, the zone limits and the tank contents that changed replaced
// (numbers to 17 significant digits: they read back to the same bits), and every file path re-based on the
// new file's folder. A mesh compartment the variant moved is written beside it as OUT_STEM.N.NAME.off (N its
// place in the list, 17 digits, ship axes: the entry gives `units: m`, the ship's axes and origin 0), and its
// entry names that file. Comments are not kept. Throws InputError when a file cannot be written.
void write_ship_variant(const std::string& base_path, const engine::Ship& base, const engine::Ship& variant,
                        const std::string& out_path);

}  // namespace floodline::io
