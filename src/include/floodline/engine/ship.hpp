#pragma once
// A ship as the engine sees it after reading its file: plain structs, validated, with the hull built.
// The numeric layers never parse files; this is the one place that turns a ship file into these structs.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "floodline/compartments/compartment.hpp"
#include "floodline/compartments/flooding.hpp"
#include "floodline/compartments/loading.hpp"
#include "floodline/engine/dynamics/ship_roll.hpp"
#include "floodline/hull/equilibrium.hpp"
#include "floodline/hull/hull.hpp"
#include "floodline/hull/hydrostatics.hpp"
#include "floodline/regulations/probabilistic.hpp"

namespace floodline::engine {

enum class ShipType { cargo, passenger };

struct ShipInfo {
  std::string name;
  ShipType type = ShipType::cargo;
  double subdivision_length_m = 0.0;  // Ls
  double breadth_m = 0.0;             // B
};

// A load case as the ship file gives it, resolved into masses and tank contents.
struct LoadCase {
  std::string name;
  compartments::LoadingCondition condition;
};

struct SubdivisionSpec {
  std::vector<double> zones_x_m;
  std::string ds, dp, dl;  // load case names for the deepest, partial and light draughts
  regulations::Edition edition = regulations::Edition::solas2009;
  regulations::SideCombination sides = regulations::SideCombination::mean;
  std::optional<int> persons_n1, persons_n2, persons_on_board, passengers;
  double lateral_area_m2 = 0.0, lateral_area_lever_m = 0.0;
  double survival_craft_moment_tm = 0.0;
};

struct Ship {
  std::string source_path;
  ShipInfo info;
  hull::Environment environment;
  hull::Hull hull;
  std::string hull_description;  // "box 100 x 20 x 10 m", "offsets hull.csv (41 stations)", ...
  std::vector<compartments::Compartment> compartments;
  std::vector<LoadCase> loadcases;
  std::vector<compartments::DamageCase> damage_cases;
  std::vector<compartments::Opening> openings;
  std::optional<SubdivisionSpec> subdivision;
  std::optional<dynamics::RollProperties> roll;  // `roll:` — inertia and damping for the roll dynamics
  std::vector<std::string> warnings;

  const LoadCase& loadcase(const std::string& name) const;  // throws InputError listing the known names
  const compartments::DamageCase& damage_case(const std::string& name) const;  // likewise
};

// Reads and validates a ship file (YAML, interfaces.md). Throws InputError naming the file, the line and
// the key for anything that is missing, unknown, malformed or out of range.
Ship load_ship(const std::string& path);

// Offsets table CSV: header x_m,z_m,half_breadth_m; stations in increasing x; points keel to deck.
std::vector<hull::Station> read_offsets_csv(const std::string& path);

}  // namespace floodline::engine
