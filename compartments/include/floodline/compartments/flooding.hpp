#pragma once
// Flooding of damaged compartments: lost buoyancy at constant displacement (SOLAS II-1/7-2), the added-weight
// method for comparison, and flooding stages (each breached compartment with its own filling).
#include <Eigen/Core>
#include <string>
#include <vector>

#include "floodline/compartments/compartment.hpp"
#include "floodline/compartments/loading.hpp"
#include "floodline/hull/equilibrium.hpp"

namespace floodline::compartments {

enum class OpeningKind { unprotected, weathertight, watertight };
const char* to_string(OpeningKind k);

struct Opening {
  std::string name;
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  OpeningKind kind = OpeningKind::unprotected;
  int leads_to = -1;  // compartment index, -1 if none given
};

struct DamageCase {
  std::string name;
  std::vector<std::size_t> compartments;  // indices into the compartments
};

enum class FloodingMethod { lost_buoyancy, added_weight };

// A flooding stage: each breached compartment either open to the sea (its water level with the sea: lost
// buoyancy), or holding a given amount of sea water with its own free surface (an intermediate stage, or
// the added-weight method). An intermediate stage with filling fraction f holds f × the final water.
struct StageFilling {
  std::size_t compartment = 0;
  bool open_to_sea = true;
  double water_m3 = 0.0;  // when not open to the sea: the sea water inside (already times permeability)
};

struct FloodingOptions {
  Draught draught = Draught::ds;  // picks the SOLAS permeability of cargo spaces
  FloodingMethod method = FloodingMethod::lost_buoyancy;
  bool breached_tanks_keep_liquid =
      false;                 // false: a breached tank loses its liquid and floods with sea water
  double gz_step_deg = 1.0;  // GZ from the damaged equilibrium in the direction of the heel
  double gz_extent_deg = 60.0;
  // Stop the GZ curve once GZ has stayed positive over `stop_range_deg` from θe and reached `stop_gz_m`: what
  // the index does when s can no longer change (SOLAS s_final caps GZmax and Range). 0 = the whole extent.
  double stop_range_deg = 0.0, stop_gz_m = 0.0;
  // The points of the GZ curve after θe screened (hull::GzAccuracy::screened: one evaluation each instead of
  // two) and converged only where a figure of the result takes their value: GZmax and its candidates, the
  // ends of the vanishing angle's and an opening's interpolation, and any point whose sign or threshold
  // test the screening leaves open. θe, GZmax, θv, the range and s are then those of converged points
  // (within the solver's tolerances of a curve converged everywhere; the points' guesses come from
  // screened neighbours), while the other points of `gz` are screened values (flagged in each GzPoint).
  // For the index, which shows no curve; a result whose curve is shown or written keeps this false.
  bool screen_gz_points = false;
  hull::EquilibriumOptions equilibrium;
  // Optional, kept alive by the caller: upright_liquid_surfaces() of the loading condition the calculation
  // uses (one point per entry of its tanks). The equilibrium's liquid levels start there; only a starting
  // point, so results agree with a calculation without it to the solvers' tolerances.
  const std::vector<Eigen::Vector3d>* liquid_surface_hints = nullptr;
  void validate() const;
};

enum class DamageStatus {
  survives,               // stable equilibrium with a positive range
  no_positive_stability,  // equilibrium, but GZ does not rise above zero beyond it
  capsizes,               // no stable floating position (heel beyond 90° or negative GM everywhere found)
  sinks,                  // the remaining buoyancy cannot carry the displacement
  no_equilibrium,         // the solver did not converge (reported, never NaN)
};
const char* to_string(DamageStatus s);
// Whether the status comes with a stable equilibrium and its GZ curve (survives, no positive stability): only
// then do θe, GZmax and the range describe the damaged ship (a capsize at a converged heel has a floating
// position, see has_floating_position below, but no GZ curve).
inline bool has_gz_figures(DamageStatus s) {
  return s == DamageStatus::survives || s == DamageStatus::no_positive_stability;
}

struct OpeningState {
  std::string name;
  OpeningKind kind = OpeningKind::unprotected;
  double height_above_waterline_m = 0.0;  // at the equilibrium, along the vertical
  bool immersed = false;                  // at the equilibrium
  bool immerses_in_range = false;         // along the GZ curve before the vanishing angle
  double immersion_heel_rad = 0.0;        // where it first goes under, if it does
};

struct DamageResult {
  std::string name;
  std::vector<std::string> compartments;
  DamageStatus status = DamageStatus::no_equilibrium;
  std::string message;
  FloodingMethod method = FloodingMethod::lost_buoyancy;
  hull::Equilibrium equilibrium;  // drafts aft/fwd/amidships, heel θe, trim, GM (fluid, lost buoyancy)
  double gm_added_weight_m =
      0.0;  // GM by the added-weight method (flood water as weight, its free surface in)
  // GM referred to the intact displacement (liquids included): the same righting moment divided by the
  // displacement before damage, Δ_intact·GM = Δ_damaged·GM_lb. Equal to the lost-buoyancy GM unless a
  // breached tank held liquid; a full tank of sea water wholly below the waterline then gives exactly the
  // intact GM.
  double gm_intact_displacement_m = 0.0;
  double flood_water_t = 0.0;  // sea water in the breached compartments at equilibrium
  // GZ from θe in the direction of the heel: heel values are absolute, GZ positive = righting against it.
  double heel_direction = 1.0;
  std::vector<hull::GzPoint> gz;
  double gz_max_m = 0.0, heel_at_gz_max_rad = 0.0;
  double theta_v_rad = 0.0;  // first of GZ < 0 or an unprotected opening immersed (SOLAS II-1/7-2.3.1)
  bool theta_v_by_opening = false;
  std::string theta_v_opening;
  bool vanishing_found = false;  // false: GZ positive to the end of the computed range
  bool stopped_early = false;  // the curve stopped at the FloodingOptions stop criteria (GZmax, range ≥ them)
  double range_rad = 0.0;      // θv - θe
  std::vector<OpeningState> openings;
  // The hull's deck edge at the equilibrium (hull::deck_freeboard: its least height above the waterline and
  // where it is under). The hull counts as watertight up to its deck wherever it is, so an immersed deck
  // edge changes no figure above; openings and immersion limits on the deck are what give s = 0 for it
  // (SOLAS II-1/7-2.5.2, 7-2.5.3).
  hull::DeckFreeboard deck_edge;
};

// A result with a floating position to show: the ship neither sinks nor lacks an equilibrium, and the
// equilibrium converged (a ship found to capsize at a converged heel has one; the report draws no GZ for it).
bool has_floating_position(const DamageResult& r);

// Whether a balance the solver found is one the ship can float at: converged, upright of its side (heel
// within 90°), not standing on end (trim angle within 90°) and stable in heel (GM > 0). assess_stability
// reports the others as capsizes; a flooding simulation stops at the first stage that is not
// (progressive.hpp).
bool holds_floating_position(const hull::Equilibrium& e);

// Where no floating position is found: whether the ship heels over from upright. Held at heel 0, its trim
// settles at the first stable trim from level (hull::trim_lever_at scanned in 1° steps the way it pushes,
// until it turns towards level). If GZ there heels it to one side, and at every heel on that side to 89°
// (1° steps, free trim, each point started from the last ones) heels it further, no balance is reached from
// upright and it capsizes to that side, whatever the other side holds (a balance there lies beyond upright,
// against the moment). `to` is +1 for starboard (heel positive), −1 for port, 0 when it is not so, when a
// point cannot be computed, or when the trim leaves the branch it started on (a jump of more than 5° in one
// step: a fold of the free-trim solution). Like any scan it reads signs at its steps: a balance and its
// unstable twin within one step of each other are not seen. `upright` is the point it starts from.
struct UprightCapsize {
  int to = 0;
  hull::GzPoint upright;
};
UprightCapsize capsizes_from_upright(const hull::FloatingBody& body, const hull::Environment& env,
                                     const hull::EquilibriumOptions& options = {});

// Whether breached room `room` is a tank for SOLAS II-1/7-3.1 (permeability 0 or 0.95, whichever is more
// severe): a liquid or liquid-cargo space, or a room `lc` fills. With
// FloodingOptions::breached_tanks_keep_liquid such a room is taken as intact (μ = 0, its liquid kept);
// otherwise it floods and its liquid is lost.
bool is_tank(const std::vector<Compartment>& compartments, std::size_t room, const LoadingCondition& lc);

// The floating body of a stage: the intact body less the breached tanks' liquid, with the stage's spaces open
// to the sea and its water held inside.
hull::FloatingBody stage_body(const hull::Hull& hull, const std::vector<Compartment>& compartments,
                              const LoadingCondition& lc, const std::vector<StageFilling>& stage,
                              const hull::Environment& env, const FloodingOptions& options);

// What every flooding calculation of one ship needs, in one value: its hull, its compartments (indices of
// damage cases and tanks refer to them), its openings and the physical constants. It refers to the ship's
// parts (which outlive the calculation) instead of copying them.
struct Arrangement {
  const hull::Hull& hull;
  const std::vector<Compartment>& compartments;
  const std::vector<Opening>& openings;
  hull::Environment environment;
};

// Final flooded equilibrium of a damage case and its GZ curve, with θv, range and the openings.
DamageResult flood(const Arrangement& ship, const LoadingCondition& lc, const DamageCase& damage,
                   const FloodingOptions& options = {});

// One stage of flooding with its stability: the floating position of `stage` (its held water as weight with a
// free surface, its open spaces as lost buoyancy), then the openings, the GZ curve from θe (held water moves
// with heel, its amount fixed), θv, GZmax and range, as flood() gives them for the final stage. `damage`
// names the breached spaces (an opening into one of them does not end the range). method = added_weight.
DamageResult flood_stage(const Arrangement& ship, const LoadingCondition& lc, const DamageCase& damage,
                         const std::vector<StageFilling>& stage, const FloodingOptions& options = {});

// The stability part of flood() and flood_stage(): `r` with its equilibrium (converged) of `body` in, the
// same result with the openings, the GZ curve, θv, GZmax, range and the status out.
DamageResult assess_stability(DamageResult r, const hull::FloatingBody& body, const DamageCase& damage,
                              const std::vector<Opening>& openings, const hull::Environment& env,
                              const FloodingOptions& options);

}  // namespace floodline::compartments
