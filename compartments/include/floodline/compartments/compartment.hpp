#pragma once
// Rooms and tanks carved from the hull, with their SOLAS II-1/7-3 permeabilities and their placement
// relative to the damage zones, the sides and the decks.
#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "floodline/hull/hull.hpp"
#include "floodline/hull/mesh.hpp"

namespace floodline::compartments {

// SOLAS II-1/7-3 space categories.
enum class SpaceType {
  void_space,
  stores,
  accommodation,
  machinery,
  dry_cargo,
  container,
  ro_ro,
  liquid,
  cargo_liquid
};
const char* to_string(SpaceType t);
// Throws InputError naming `where` for an unknown name.
SpaceType parse_space_type(const std::string& name, const std::string& where);

// The three SOLAS initial conditions: deepest (ds), partial (dp) and light service (dl) draught.
enum class Draught { ds, dp, dl };

struct Permeability {
  double ds = 0.95, dp = 0.95, dl = 0.95;
  double at(Draught d) const { return d == Draught::ds ? ds : d == Draught::dp ? dp : dl; }
};

// SOLAS II-1/7-3.1 and 7-3.2 (Table of permeabilities): general spaces have one value at every draught,
// cargo spaces depend on the draught. Liquid tanks: 0.95 here; 7-3.1 asks for "0 or 0.95, whichever leads to
// the more severe requirement", which the index evaluates by also taking the tank as intact (μ = 0).
Permeability solas_permeability(SpaceType t);

struct Box {
  std::array<double, 2> x_m{}, y_m{}, z_m{};
};

struct CompartmentDefinition {
  std::string name;
  Box region;                              // clipped by the hull (ignored when `mesh` is given)
  std::optional<hull::TriangleMesh> mesh;  // its own closed mesh instead of a box, also clipped by the hull
  SpaceType type = SpaceType::void_space;
  std::optional<double> permeability;  // overrides the SOLAS value at every draught
  std::string where;                   // for messages: "ship.yaml:12 (compartments[3])"
};

enum class Side { port, starboard, centre };
const char* to_string(Side s);

struct Compartment {
  std::string name;
  SpaceType type = SpaceType::void_space;
  Permeability permeability;
  Box region;            // as defined
  Box bounds;            // extents of the carved geometry
  double volume_m3 = 0;  // hull ∩ region
  hull::Hull geometry;   // closed mesh of hull ∩ region, integrated with the hull's kernel
  // A compartment given as its own mesh: that mesh (ship axes, validated and outward), before the hull
  // clipped it; region is then its extent. Null for a box. A design study moves its vertices on a plane.
  std::shared_ptr<const hull::TriangleMesh> own_mesh = nullptr;
  bool from_mesh() const { return own_mesh != nullptr; }
};

// Carves hull ∩ region (CGAL corefinement, once) and builds its moment tree. Throws InputError naming
// `def.where` if the region does not meet the hull or the permeability is outside [0, 1].
Compartment carve_compartment(const hull::Hull& hull, const CompartmentDefinition& def);

// Overlap of two compartments' regions inside the hull (m³): 0 when their boxes do not meet.
double overlap_volume_m3(const hull::Hull& hull, const Box& a, const Box& b);
// Overlap of two carved compartments (m³): the volume of their intersection, 0 when their extents only touch.
struct Compartment;
double overlap_volume_m3(const Compartment& a, const Compartment& b);

// Carves every compartment and checks them together: names unique, no two overlapping by more than
// `overlap_tolerance_m3` (the message names both and the overlap volume), the sum of volumes not above the
// hull's. Throws InputError. The compartments are carved on `threads` threads (0: every core), with the same
// result for any count.
std::vector<Compartment> build_compartments(const hull::Hull& hull,
                                            const std::vector<CompartmentDefinition>& defs,
                                            double overlap_tolerance_m3 = 1e-3, int threads = 0);

// Where a compartment sits, derived from its geometry.
struct Placement {
  int first_zone = 0, last_zone = 0;  // damage zones spanned, numbered from 1 at the aft end
  Side side = Side::centre;
  // Distance of the inboard boundary from the shell, square to the centreline at the deepest draught
  // (SOLAS II-1/7-1.1.2, mean over the compartment's length); B/2 for a compartment reaching the centreline.
  double b_m = 0.0;
  double z_bottom_m = 0.0, z_top_m = 0.0;  // the decks (or tank top / bottom) that bound it
  double shell_half_breadth_m = 0.0;  // mean half-breadth of the hull at ds over the compartment's length
};

// `zones_x_m`: zone limits from the aft terminal to the forward terminal. Throws InputError when the
// compartment lies outside the zones.
Placement place(const Compartment& c, const hull::Hull& hull, const std::vector<double>& zones_x_m,
                double deepest_draught_m);

// Half-breadth of the hull at (x, z): the largest |y| of the hull surface on the line {x, z} (0 if the line
// misses the hull).
double half_breadth_m(const hull::Hull& hull, double x_m, double z_m);
// The same at height z at each of the stations `xs_m` (in any order), in one pass over the shell: each
// triangle is tried only at the stations within its x extent. Every compartment's placement takes 21 of them
// per index, so a study pays this once per variant.
std::vector<double> half_breadths_m(const hull::Hull& hull, const std::vector<double>& xs_m, double z_m);

}  // namespace floodline::compartments
