#pragma once
// Analyses that the command line and library users run on a ship.
#include <string>
#include <vector>

#include "floodline/base/constants.hpp"
#include "floodline/dynamics/floquet.hpp"
#include "floodline/dynamics/gm_table.hpp"
#include "floodline/dynamics/nonlinear.hpp"
#include "floodline/engine/roll.hpp"
#include "floodline/engine/ship.hpp"
#include "floodline/regulations/intermediate.hpp"

namespace floodline::engine {

// The hydrostatic table at the given drafts, one heel and one trim.
std::vector<hull::Hydrostatics> hydrostatic_table(const Ship& ship, const std::vector<double>& drafts_m,
                                                  double heel_deg, double trim_m);

// Intact equilibrium and the free-trim GZ curve of a load case at the given heels (degrees, absolute).
struct IntactStability {
  std::string loadcase;
  hull::Equilibrium equilibrium;
  hull::GzCurve gz;  // its own summary is to starboard (increasing heel)
  // The summaries of the sides the heels asked for, starboard first: heels beyond the equilibrium heel give
  // the starboard one, heels short of it the port one (a ship listed to port, heeled further to port, is
  // summarised on that side, not on the favourable one).
  std::vector<hull::GzSummary> sides;
};
IntactStability intact_stability(const Ship& ship, const LoadCase& lc, const std::vector<double>& heels_deg);

// The intact condition of a load case: displacement, centre of gravity, free-surface moment, equilibrium.
compartments::LoadingSummary loading_summary(const Ship& ship, const LoadCase& lc);
// For the analyses that start from a load case floating intact (waves, criteria, roll): InputError naming the
// load case when its equilibrium did not converge.
void require_intact_equilibrium(const hull::Equilibrium& e, const std::string& loadcase);

// A damage case of the ship file, flooded from a load case.
compartments::DamageResult damage_stability(const Ship& ship, const LoadCase& lc,
                                            const compartments::DamageCase& dc,
                                            const compartments::FloodingOptions& options = {});

// A damage case flooded in time (compartments::flood_progressive) through the ship's `flood_openings`, the
// breached rooms flooding at once (breach.area_m2 = 0) or through a hole of that area each.
compartments::ProgressiveFlooding progressive_flooding(
    const Ship& ship, const LoadCase& lc, const compartments::DamageCase& dc,
    const compartments::ProgressiveFloodingOptions& options, const compartments::Breach& breach = {});

// progressive_flooding with its intermediate stages assessed as SOLAS II-1/7-2.2 does for this ship's type,
// and each stage's own s_intermediate (NaN for the final stage and for stages that do not survive).
struct FloodStudy {
  compartments::ProgressiveFlooding run;
  regulations::IntermediateAssessment assessment;
  std::vector<double> stage_s_intermediate;
};
FloodStudy flood_study(const Ship& ship, const LoadCase& lc, const compartments::DamageCase& dc,
                       const compartments::ProgressiveFloodingOptions& options,
                       const compartments::Breach& breach = {});
// The names of the ship's immersion limits (subdivision.immersion_limits) under the waterline of stage k of
// `run`: the every-stage ones at an intermediate stage (SOLAS II-1/7-2.5.3), all of them at the final one
// (and 7-2.5.2.2). Empty for a stage without a floating position.
std::vector<std::string> immersion_limits_under(const Ship& ship,
                                                const compartments::ProgressiveFlooding& run, std::size_t k);

// Which GM of a damaged condition (flooding.hpp): lost buoyancy on the damaged displacement, lost buoyancy
// on the intact displacement (they differ only when a breached tank held liquid), or by the added-weight
// method.
enum class DamagedGm { lost_buoyancy, intact_displacement, added_weight };
const char* to_string(DamagedGm g);
DamagedGm parse_damaged_gm(const std::string& text, const std::string& where);  // the names of to_string
double damaged_gm(const compartments::DamageResult& r, DamagedGm which);

// Flooding options for a damaged GM alone: the GM comes from the equilibrium, so the GZ curve is one step.
compartments::FloodingOptions gm_only_flooding_options();

// GM of every load case intact and after every damage case of the ship file (lost buoyancy, the breached
// tanks' liquid lost), shaped like the study's Table 5; cells in parallel, the same for any thread count.
// A case that sinks or finds no equilibrium gives NaN in its cell. Load cases: all when `loadcases` is empty.
dynamics::GmTable damage_gm_table(const Ship& ship, DamagedGm which,
                                  const std::vector<std::string>& loadcases = {});

// SOLAS II-1 Part B-1 data of the ship (throws InputError if the ship file has no `subdivision`).
regulations::SubdivisionData subdivision_data(const Ship& ship,
                                              std::optional<regulations::Edition> edition = {});

// The damage cases SOLAS II-1/7-1 generates from the zones (placement at the ds initial condition); one
// side stands for both where regulations::index_asymmetry finds nothing that tells them apart. `warnings`,
// when given, is told (as the index tells it) where the compartments mirror but something else does not.
std::vector<regulations::GeneratedCase> generated_cases(const Ship& ship,
                                                        std::vector<std::string>* warnings = nullptr);

// The attained subdivision index against the required one.
regulations::IndexResult subdivision_index(const Ship& ship, std::optional<regulations::Edition> edition = {},
                                           const regulations::IndexOptions& options = {});

// The damped Mathieu equation of a load case at the encounter frequency ω: GM_m the intact GM (fluid),
// GM_a = GM_damaged − GM_intact for a damage case (the study's δGM; 0 without one), α, γ, μ from the roll
// inertia and damping (engine::ship_roll: the `roll:` section where it gives them, computed from the ship
// where not — with a damage case, the damping of the damaged condition), and its Floquet multipliers.
// Throws InputError when the intact condition has no positive GM.
struct MathieuStudy {
  double gm_m = 0.0, gm_amplitude_m = 0.0;
  ShipRoll roll;  // the intact condition's inertia, period and damping, with where each came from
  std::optional<ShipRoll> damaged_roll;  // with a damage case: the damaged condition's (its damping is used
                                         // when the ship file gives none)
  // The damping the parameters used, and where it came from ("… (damaged condition)" when computed for it).
  double zeta = 0.0, b44_t_m2_per_s = 0.0;
  std::string damping_source;
  dynamics::ShipMathieu mathieu;
  dynamics::FloquetResult floquet;
};
MathieuStudy mathieu_study(const Ship& ship, const LoadCase& lc, const compartments::DamageCase* damage,
                           double omega_rad_s);

// Natural roll frequency ω_m (rad/s) of a load case from its intact GM and roll inertia (engine::ship_roll:
// the `roll:` section's, or computed from the ship), A44(ω) taken at ω = ω_m (a fixed point, iterated to
// 1e-12 rad/s); NaN when the load case has no equilibrium with a positive GM.
double natural_roll_frequency(const Ship& ship, const LoadCase& lc);

// Of the ship file's damage cases that the load case survives, the one whose damaged GM (`which`) differs
// most from the intact GM; nullptr when it survives none.
const compartments::DamageCase* largest_gm_change_case(const Ship& ship, const LoadCase& lc, DamagedGm which);

// A nonlinear roll model of a condition (intact, or after a damage case): its GZ curve from the equilibrium
// in the direction of the heel fitted by an odd quintic keeping the vanishing angle, with the inertia and
// damping of that condition (engine::ship_roll) at the excitation frequency. φ in the model is measured from
// the equilibrium; with the fit it came from. Throws InputError without a positive GM or range to fit.
struct ShipRollModel {
  dynamics::RollModel model;
  dynamics::GzFit fit;
};
ShipRollModel roll_model_from_ship(const Ship& ship, const LoadCase& lc,
                                   const compartments::DamageCase* damage, double omega_rad_s);

using floodline::kDegPerRad;  // floodline/base/constants.hpp
using floodline::kRadPerDeg;

}  // namespace floodline::engine
