#pragma once
// Progressive flooding in time through a network of openings (first part of the progressive-flooding work:
// the ship held fixed, the sea a level plane). Each room's water has a level surface; through every opening
// water flows by Bernoulli, Q = Cd·w·√(2g)·∫ √(h_up − max(z, h_down)) dz over the opening's height (a
// submerged part under the full head difference, a free part under its local head), in either direction.
// Steps are implicit (backward Euler on the rooms' water volumes), solved by Newton with the sparse Jacobian
// factorised by SuiteSparse UMFPACK (pattern analysed once, refactorised per iteration).
#include <string>
#include <vector>

#include "floodline/compartments/compartment.hpp"

namespace floodline::compartments {

// An opening between two rooms of the network, or a room and the sea (index −1).
struct FloodOpening {
  std::string name;
  int from = -1, to = -1;  // room indices in the network (−1: the sea); flow positive from → to
  double area_m2 = 0.0;
  double discharge_coefficient = 0.6;  // Cd in (0, 1]
  double z_bottom_m = 0.0,
         z_top_m = 0.0;  // vertical extent in ship axes; equal: a small opening at that height
};

struct FloodingNetwork {
  std::vector<std::size_t> rooms;  // compartment indices
  std::vector<FloodOpening> openings;
  // Throws InputError naming the opening: a room index outside the network, an opening joining a room to
  // itself or the sea to the sea, a negative area, Cd outside (0, 1], z_top below z_bottom.
  void validate(std::size_t compartment_count) const;
};

struct FixedShipFloodingOptions {
  double sea_level_m = 0.0;  // the sea surface, z in ship axes (the ship held fixed)
  double duration_s = 600.0, dt_s = 0.5;
  Draught draught = Draught::ds;  // which permeability of each room
  double gravity_m_per_s2 = 9.80665;
  // Below this head (m) the flow is taken linear in the head, Q ∝ Δh/√ε instead of √Δh, so that Newton's
  // Jacobian stays finite as two levels meet; a head of 1 mm changes Q by less than 0.1 % above it.
  double linear_head_m = 1e-6;
  double newton_tolerance_m3 = 1e-10;  // on every room's water volume
  int max_newton_iterations = 50;
  int record_every = 1;  // keep every n-th step in the history (the last one always)
  void validate() const;
};

struct FloodingState {
  double time_s = 0.0;
  std::vector<double> water_m3;       // per room (already net of permeability)
  std::vector<double> level_m;        // per room: the water surface z
  std::vector<double> flow_m3_per_s;  // per opening, positive from → to
};

struct FloodingHistory {
  bool converged = true;  // every step's Newton met its tolerance
  std::string message;
  std::vector<FloodingState> states;  // the initial state first
  double sea_inflow_m3 = 0.0;         // ∫ of the flow from the sea over the run (net)
  int newton_iterations = 0;          // total
};

// Floods a fixed ship from dry rooms (or from `initial_water_m3`, one value per room) for the duration.
// The level of a room with water W is where μ × (its volume below that plane) = W, from a table of 257 exact
// volumes and waterplane areas per room interpolated by cubic Hermite (exact for prismatic rooms, 1e-6
// relative in a Wigley bow, tested); a full room's level
// rises above its top as a stiff reservoir (area 1e-6 of its largest waterplane), so a closed full room
// holds its water but passes flow through.
FloodingHistory flood_fixed_ship(const std::vector<Compartment>& compartments, const FloodingNetwork& network,
                                 const FixedShipFloodingOptions& options,
                                 const std::vector<double>& initial_water_m3 = {});

// Flow (m³/s, positive from the `up`-named side to the other) through one opening with water levels h_from
// and h_to on its two sides, and its derivatives with respect to both levels. Exposed for tests.
struct OpeningFlow {
  double q_m3_per_s = 0.0, dq_dh_from = 0.0, dq_dh_to = 0.0;
};
OpeningFlow opening_flow(const FloodOpening& o, double h_from_m, double h_to_m, double gravity_m_per_s2,
                         double linear_head_m);

}  // namespace floodline::compartments
