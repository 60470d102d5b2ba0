#pragma once
// A ship as the engine sees it after reading its file: plain structs, validated, with the hull built.
// The numeric layers never parse files; this is the one place that turns a ship file into these structs.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "floodline/hull/equilibrium.hpp"
#include "floodline/hull/hull.hpp"
#include "floodline/hull/hydrostatics.hpp"

namespace floodline::engine {

enum class ShipType { cargo, passenger };

struct ShipInfo {
  std::string name;
  ShipType type = ShipType::cargo;
  double subdivision_length_m = 0.0;  // Ls
  double breadth_m = 0.0;             // B
};

// Simple load case: displacement and centre of gravity (tank fills come with the compartments layer).
struct LoadCase {
  std::string name;
  double displacement_t = 0.0;
  double lcg_m = 0.0, tcg_m = 0.0, vcg_m = 0.0;
  hull::MassProperties mass() const { return {displacement_t, Eigen::Vector3d(lcg_m, tcg_m, vcg_m)}; }
};

// A compartment as given in the ship file (a box clipped by the hull), kept for the compartments layer.
struct CompartmentSpec {
  std::string name;
  std::array<double, 2> x_m{}, y_m{}, z_m{};
  std::optional<double> permeability;
  std::optional<std::string>
      space_type;  // void|stores|accommodation|machinery|dry_cargo|container|ro_ro|liquid
};

struct DamageCaseSpec {
  std::string name;
  std::vector<std::string> compartments;
};

struct SubdivisionSpec {
  std::vector<double> zones_x_m;
  std::string ds, dp, dl;  // load case names for the deepest, partial and light draughts
};

struct Ship {
  std::string source_path;
  ShipInfo info;
  hull::Environment environment;
  hull::Hull hull;
  std::string hull_description;  // "box 100 x 20 x 10 m", "offsets hull.csv (41 stations)", ...
  std::vector<LoadCase> loadcases;
  std::vector<CompartmentSpec> compartments;
  std::vector<DamageCaseSpec> damage_cases;
  std::optional<SubdivisionSpec> subdivision;
  std::vector<std::string> warnings;

  const LoadCase& loadcase(const std::string& name) const;  // throws InputError listing the known names
};

// Reads and validates a ship file (YAML, interfaces.md). Throws InputError naming the file, the line and
// the key for anything that is missing, unknown, malformed or out of range.
Ship load_ship(const std::string& path);

// Offsets table CSV: header x_m,z_m,half_breadth_m; stations in increasing x; points keel to deck.
std::vector<hull::Station> read_offsets_csv(const std::string& path);

}  // namespace floodline::engine
