#pragma once
// Progressive flooding in time through a network of openings. Each room's water has a level surface, square
// to the sea's normal; through every opening water flows by Bernoulli, Q = Cd·w·√(2g)·∫ √(h_up − max(z,
// h_down)) dz over the opening's height (a submerged part under the full head difference, a free part under
// its local head), in either direction. Steps are implicit (backward Euler on the rooms' water volumes),
// solved by Newton with the sparse Jacobian factorised by SuiteSparse UMFPACK (pattern analysed once,
// refactorised per iteration). The ship is either held fixed (flood_fixed_ship) or floats free, its sinkage,
// heel and trim in quasi-static equilibrium with the water at every step (flood_progressive).
#include <optional>
#include <string>
#include <vector>

#include "floodline/compartments/compartment.hpp"
#include "floodline/compartments/flooding.hpp"
#include "floodline/hull/hydrostatics.hpp"

namespace floodline::compartments {

enum class FloodOpeningKind {
  open,            // always open (a hole, a doorway, a vent)
  door,            // closed until the head across it at its lower edge reaches collapse_head_m, then open
  cross_flooding,  // a cross-flooding duct or pipe (IMO Res. MSC.362(92)): open, and timed for equalisation
};
const char* to_string(FloodOpeningKind k);

// An opening between two rooms of the network, or a room and the sea (index −1).
struct FloodOpening {
  std::string name;
  int from = -1, to = -1;  // room indices in the network (−1: the sea); flow positive from → to
  double area_m2 = 0.0;
  double discharge_coefficient = 0.6;  // Cd in (0, 1]; for a duct, MSC.362(92)'s F = 1/√Σk
  double z_bottom_m = 0.0,
         z_top_m = 0.0;  // vertical extent in ship axes; equal: a small opening at that height
  FloodOpeningKind kind = FloodOpeningKind::open;
  double x_m = 0.0, y_m = 0.0;   // where it is in plan (ship axes): its heights follow heel and trim
  double collapse_head_m = 0.0;  // a door's strength: the head difference (m of sea water) it gives way at
};

struct FloodingNetwork {
  std::vector<std::size_t> rooms;  // compartment indices
  std::vector<FloodOpening> openings;
  // Breached compartments flooded at once (level with the sea, lost buoyancy), for flood_progressive: they
  // are not rooms of the network; an opening into one of them is an opening to the sea (−1).
  std::vector<std::size_t> open_to_sea;
  // Rooms (compartment indices, among `rooms`) whose air cannot escape: with air compressibility on, the
  // air trapped above their water is compressed isothermally and pushes back on the inflow.
  std::vector<std::size_t> unvented;
  // Throws InputError naming the opening: a room index outside the network, an opening joining a room to
  // itself or the sea to the sea, a negative area, Cd outside (0, 1], z_top below z_bottom, a door without a
  // positive collapse head; a room named twice or also open to the sea.
  void validate(std::size_t compartment_count) const;
};

// The network a damage case floods through. `ship_openings` name compartments (from/to are compartment
// indices, −1 the sea). The breached compartments either flood at once (breach_area_m2 = 0: open to the sea,
// the SOLAS assumption) or through a hole of breach_area_m2 each, a vertical slot over the compartment's
// height at its outboard side. The rooms are the compartments reached from the damage through the openings.
struct Breach {
  double area_m2 = 0.0;
  double discharge_coefficient = 0.6;
};
FloodingNetwork damage_network(const std::vector<Compartment>& compartments, const DamageCase& damage,
                               const std::vector<FloodOpening>& ship_openings, const Breach& breach = {},
                               const std::vector<std::size_t>& unvented = {});

// Air compressibility (optional): the air above an unvented room's water, at the atmospheric pressure when
// the run starts, is compressed isothermally (Boyle, p·V_air constant). Its gauge pressure acts as a head
// p_gauge/(ρg) added to the room's level wherever the level enters a flow (and a door's head). It is exact
// for openings below the room's water surface (a breach or a duct at the bottom); an opening into the air
// space is taken to see the same raised level.
struct AirModel {
  bool compressible = false;  // false: air escapes freely from every room
  double atmospheric_pressure_kpa = 101.325;
  double water_density_t_per_m3 = 1.025;  // of the water whose head the pressure is counted in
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
  AirModel air;
  void validate() const;
};

struct FloodingState {
  double time_s = 0.0;
  std::vector<double> water_m3;       // per room (already net of permeability)
  std::vector<double> level_m;        // per room: the water surface, n·p of its plane (z when upright)
  std::vector<double> flow_m3_per_s;  // per opening, positive from → to
  // The floating position (flood_progressive; for a fixed ship the level plane at the sea level).
  hull::Attitude attitude;
  hull::Waterplane waterplane;
};

struct FloodingEvent {
  double time_s = 0.0;
  std::string opening, what;  // e.g. "door 'D1' gives way at a head of 2.01 m"
};

struct FloodingHistory {
  bool converged = true;  // every step's Newton met its tolerance
  std::string message;
  std::vector<FloodingState> states;  // the initial state first
  std::vector<FloodingEvent> events;  // doors giving way
  double sea_inflow_m3 = 0.0;         // ∫ of the flow from the sea over the run (net)
  int newton_iterations = 0;          // total
};

// Floods a fixed ship from dry rooms (or from `initial_water_m3`, one value per room) for the duration.
// The level of a room with water W is where μ × (its volume below that plane) = W, from a table of 257 exact
// volumes and waterplane areas per room interpolated by cubic Hermite (exact for prismatic rooms, 1e-6
// relative in a Wigley bow, tested); a full room's level
// rises above its top as a stiff reservoir (area 1e-4 of its mean waterplane), so a closed full room
// holds its water but passes flow through.
FloodingHistory flood_fixed_ship(const std::vector<Compartment>& compartments, const FloodingNetwork& network,
                                 const FixedShipFloodingOptions& options,
                                 const std::vector<double>& initial_water_m3 = {});

// ---- The ship free to float -------------------------------------------------------------------------------

struct ProgressiveFloodingOptions {
  double duration_s = 600.0, dt_s = 0.5;
  FloodingOptions flooding;  // draught (permeabilities), the stages' GZ curves, the equilibrium solver
  // (g comes from the Environment flood_progressive is given, as for the floating body.)
  double linear_head_m = 1e-6;  // as FixedShipFloodingOptions
  double newton_tolerance_m3 = 1e-10;
  int max_newton_iterations = 50;
  // Each step the flows and the floating position are iterated together until the plane moves by less
  // than this (offset in m, angles in rad times Lpp).
  double coupling_tolerance_m = 1e-8;
  int max_coupling_iterations = 30;
  int record_every = 1;
  bool air_compressibility = false;  // the AirModel for the network's unvented rooms (sea water density)
  double atmospheric_pressure_kpa = 101.325;
  // Intermediate stages: the first states holding these fractions of the final water, and the state of
  // largest heel.
  std::vector<double> stage_fractions{0.25, 0.5, 0.75};
  // Stop once no opening carries more than settled_flow_m3_per_s (the end state), before the duration.
  bool stop_when_settled = true;
  double settled_flow_m3_per_s = 1e-6;
  void validate() const;
};

enum class ProgressiveStatus {
  settled,        // the flows died out: the end state is the final equilibrium
  flooding,       // still flowing when the duration ended
  sinks,          // at some stage no buoyancy can carry the ship
  capsizes,       // at some stage no stable floating position is left
  not_converged,  // a step's Newton or the coupling did not converge (reported, never NaN)
};
const char* to_string(ProgressiveStatus s);

struct ProgressiveStage {
  std::string label;  // "25 % of the final water", "largest heel", "final"
  double time_s = 0.0;
  std::vector<double> water_m3;  // per room of the network
  DamageResult result;           // floating position and GZ with that water held (added weight)
};

struct ProgressiveFlooding {
  ProgressiveStatus status = ProgressiveStatus::not_converged;
  std::string message;
  FloodingNetwork network;
  FloodingHistory history;               // with the floating position per state
  std::vector<ProgressiveStage> stages;  // intermediate ones in time order, then the final (last)
  double end_time_s = 0.0;
  // Through the cross-flooding openings (if any): the time after which none of them carries more than
  // settled_flow_m3_per_s; nullopt if they still flow at the end or the network has none.
  std::optional<double> equalisation_time_s;
  bool has_cross_flooding = false;
};

// Floods a damage case in time with the ship free to float: at t = 0 the breached rooms open to the sea are
// flooded (lost buoyancy) and the network's rooms dry (breached tanks lose their liquid, as in flood()); the
// floating position then follows the water quasi-statically. Rooms of the network other than the breached
// ones must hold no liquid in `lc` (InputError). `initial_water_m3` (one per room) starts from given water.
ProgressiveFlooding flood_progressive(const Arrangement& ship, const LoadingCondition& lc,
                                      const DamageCase& damage, const FloodingNetwork& network,
                                      const ProgressiveFloodingOptions& options,
                                      const std::vector<double>& initial_water_m3 = {});

// Flow (m³/s, positive from the `up`-named side to the other) through one opening with water levels h_from
// and h_to on its two sides, and its derivatives with respect to both levels. Exposed for tests.
struct OpeningFlow {
  double q_m3_per_s = 0.0, dq_dh_from = 0.0, dq_dh_to = 0.0;
};
OpeningFlow opening_flow(const FloodOpening& o, double h_from_m, double h_to_m, double gravity_m_per_s2,
                         double linear_head_m);

}  // namespace floodline::compartments
