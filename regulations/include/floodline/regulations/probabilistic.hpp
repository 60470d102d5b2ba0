#pragma once
// The probabilistic damage-stability analysis of SOLAS II-1 Part B-1: damage cases generated from the zones
// and the compartments' geometry (Reg. 7-1), each flooded from the three initial conditions (Reg. 7), its s
// weighted over the horizontal boundaries (Reg. 7-2.6), summed into A and compared with R (Reg. 6).
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "floodline/base/progress.hpp"
#include "floodline/compartments/flooding.hpp"
#include "floodline/compartments/progressive.hpp"
#include "floodline/regulations/solas_b1.hpp"

namespace floodline::regulations {

enum class DamageSide { starboard, port, both };  // both: one case standing for a symmetric arrangement
const char* to_string(DamageSide s);

// One damage case of Reg. 7-1: zones j..j+n-1, side, penetration to barrier k.
struct GeneratedCase {
  int first_zone = 1, last_zone = 1;  // 1-based from the aft end
  DamageSide side = DamageSide::both;
  int barrier = 1;  // k, counted from the shell; the last one is the centreline (b = B/2)
  double b_m = 0.0, b_previous_m = 0.0;
  std::vector<std::size_t> compartments;  // breached (all heights), ascending index
  double p = 0.0;                         // p_i including the r bracket (Reg. 7-1.1, 7-1.1.2)
  double r = 0.0;                         // r(b_k) - r(b_{k-1}) over the case's interval
};

enum class SideCombination { mean, worse };

// Points that must stay out of the water: MSC.1/Circ.1226 on Reg. 7-2 calls them immersion limits. Any one
// of them under the waterline makes s = 0, in the final stage only (Reg. 7-2.5.2.2: a part of the bulkhead
// deck that is a horizontal evacuation route, on a passenger ship) or in every stage, intermediate ones
// included (Reg. 7-2.5.3: a vertical escape hatch in the bulkhead deck, the controls of watertight doors,
// equalisation devices and valves worked from above it, piping and ducts through a watertight boundary
// without a watertight closure at each). The index's intermediate stages are those of a set flooded in time
// (SubdivisionData::flood_openings). Unlike an opening, an immersion limit lets no water in and does not end
// the range.
enum class ImmersionStages { final_stage, every_stage };
struct ImmersionLimit {
  std::string name;
  std::vector<Eigen::Vector3d> points_m;  // ship axes (interfaces.md), m
  ImmersionStages stages = ImmersionStages::final_stage;
};
// Whether a point of the limit is under the plane of `a`.
bool is_immersed(const ImmersionLimit& limit, const hull::Attitude& a);
// The first limit with a point under the plane of `a` (among the every-stage ones only, with
// `every_stage_only`), or none.
const ImmersionLimit* immersed_limit(const std::vector<ImmersionLimit>& limits, const hull::Attitude& a,
                                     bool every_stage_only);

struct SubdivisionData {
  ShipType type = ShipType::cargo;
  Edition edition = Edition::solas2009;
  double ls_m = 0.0;              // subdivision length
  double breadth_m = 0.0;         // B
  std::vector<double> zones_x_m;  // zone limits, aft terminal .. forward terminal
  // Passenger ships (Reg. 6.2.3 and 7-2.4):
  std::optional<int> persons_n1, persons_n2, persons_on_board, passengers;
  double lateral_area_m2 = 0.0, lateral_area_lever_m = 0.0;  // wind moment (A above WL, Z to T/2)
  double survival_craft_moment_tm =
      0.0;  // M_survivalcraft of Reg. 7-2.4.1.3 (davit-launched craft swung out)
  // Openings water flows through in time (from/to compartment indices, −1 the sea): cross-flooding ducts,
  // doors, internal openings. A flooding set they lead from is flooded in time (compartments::
  // flood_progressive, the breached rooms at once): its final set takes in the rooms that end with water,
  // and its intermediate stages give s_intermediate (Reg. 7-2.2) for passenger ships, and for cargo ships
  // with cross-flooding devices under SOLAS 2020.
  std::vector<compartments::FloodOpening> flood_openings;
  SideCombination sides = SideCombination::mean;  // Reg. 7.5: mean of port and starboard, or the worse side
  std::vector<ImmersionLimit> immersion_limits;   // Reg. 7-2.5.2.2 and 7-2.5.3 (above)
  void validate() const;  // throws InputError (zones not increasing, Ls <= 0, missing persons...)
};

// Reg. 2: the draught d of an initial condition is taken at mid-length of Ls (the zones' aft terminal +
// Ls/2), from its equilibrium waterplane (drafts perpendicular to the baseline, trim by the stern positive).
double draught_at_mid_ls_m(const hull::Equilibrium& e, const hull::HullParticulars& hp,
                           const SubdivisionData& d);

// Reg. 7-1: every group of 1..Z adjacent zones, each side needed, each barrier up to the centreline.
// `placements` per compartment (compartments::place at ds). Cases with p <= 1e-15 are dropped.
std::vector<GeneratedCase> generate_cases(const std::vector<compartments::Compartment>& compartments,
                                          const std::vector<compartments::Placement>& placements,
                                          const SubdivisionData& data, bool symmetric);

// True when every compartment has a mirror image about the centreline (within 1e-6·B): the same extents
// mirrored, the same type and permeabilities (a compartment across the centreline can be its own).
bool arrangement_is_symmetric(const std::vector<compartments::Compartment>& compartments, double breadth_m);

// Flooding calculations kept across index evaluations of variants of one ship (design studies): each is
// stored under a 128-bit fingerprint of everything it reads — the flooded rooms' geometry, type and
// permeability, the load case's masses and tanks (their geometry too), the hull, the openings, the flood
// openings, the physical constants, the regulation's data that s depends on and the options. A variant that
// changes one bulkhead recomputes only the calculations whose inputs changed; the others are taken as
// stored, so an index through the cache is bit-identical to one without it (the calculation is a pure
// function of what the fingerprint covers). Safe to share between threads; one cache per ship family.
class FloodingCache {
 public:
  explicit FloodingCache(std::size_t max_entries = 1000000);
  ~FloodingCache();
  FloodingCache(const FloodingCache&) = delete;
  FloodingCache& operator=(const FloodingCache&) = delete;
  std::size_t size() const;
  std::uint64_t hits() const;    // calculations taken from the cache, over its life
  std::uint64_t misses() const;  // calculations run and stored
  void clear();
  struct Impl;
  Impl& impl() { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

struct IndexOptions {
  int threads = 0;  // 0: all hardware threads
  double gz_step_deg = 1.0, gz_extent_deg = 60.0;
  double flooding_time_s = 1200.0, flooding_dt_s = 1.0;  // the run of a set with flood openings
  ProgressCallback progress;       // told after each flooding calculation (task "flooding calculations")
  FloodingCache* cache = nullptr;  // reuse flooding calculations of earlier variants (nullptr: none)
  // Final floods with the same body computed once per index (the tanks-kept variants of Reg. 7-3.1, see
  // IndexResult::floods_shared); false computes each as its own, the same results more slowly (for tests).
  bool share_calculations = true;
  // The GZ curves' points screened and converged only where θe, GZmax, θv or the range take their value
  // (compartments::FloodingOptions::screen_gz_points): the same figures to the solver's tolerances, each
  // curve in about half the evaluations. false converges every point (for tests).
  bool screen_gz_points = true;
  // Each GZ curve stopped once s can no longer change: GZ positive over the Range target and up to the GZmax
  // target of Reg. 7-2.3 (0.12 m / 16°, or MSC.421(98)'s 0.20 m / 20°), on a passenger ship also up to the
  // GZmax from which s_mom is 1 (Reg. 7-2.4.1.2). s and A are the same either way; the per-case GZmax and
  // range are then lower bounds (CaseResult::gz_stopped_at_targets). false runs every curve to
  // gz_extent_deg or its vanishing angle, for the figures in full.
  bool stop_gz_curves_at_targets = true;
  void validate() const;
};

// One vertical level of a case (Reg. 7-2.6): damage from the baseline up to H.
struct LevelResult {
  double h_m = 0.0;  // H_m (infinite for the last: reported as the top of the highest compartment)
  double v = 1.0;    // v(H_m, d), 1 for the last
  double s_min = 0.0;
  std::vector<std::size_t> governing;  // the flooding set that gives s_min (the lesser extent, if it governs)
  std::string s_reason;                // why s_min < 1: the status, an opening, K, GZmax, range, s_mom, ...
};

struct CaseResult {
  std::size_t case_index = 0;
  compartments::Draught draught = compartments::Draught::ds;
  std::vector<LevelResult> levels;
  double v = 1.0;             // v of the first level (1 when the case has one level); per level in `levels`
  double s = 0.0;             // Σ (v_m - v_{m-1}) s_min,m: the case's s with its vertical levels
  double contribution = 0.0;  // what enters A_c: w·p·s, w = ½ when port and starboard are averaged, else 1
  // The final-stage figures of the set that governs the first level, figures of a floating position. Where
  // compartments::has_gz_figures(status) is false there is none: θe is then the heel where the failed
  // iteration stopped and GZmax, range are 0, and the outputs show none of the three (null, empty, status).
  double theta_e_deg = 0, gz_max_m = 0, range_deg = 0;
  // Intermediate stages of that set (Reg. 7-2.2): 1 when it has none or the rule does not apply.
  double s_intermediate = 1.0;
  std::optional<double> equalisation_time_s;  // through its cross-flooding devices, if any
  std::vector<std::size_t> final_set;         // the set after flooding in time (with the rooms reached)
  bool gz_stopped_at_targets = false;  // the curve stopped once s was capped: GZmax, range are "at least"
  // That set's deck edge at its final stage (compartments::DamageResult::deck_freeboard_m): its least height
  // above the waterline, negative where the deck is under water (which s does not see: openings and
  // immersion limits on the deck do).
  std::optional<double> deck_freeboard_m;
  compartments::DamageStatus status = compartments::DamageStatus::survives;
};

struct PartialIndex {
  compartments::Draught draught = compartments::Draught::ds;
  std::string loadcase;
  double draft_m = 0.0;
  double index = 0.0;
  double floor = 0.0;  // 0.5 R or 0.9 R
};

// computed: A is known (it may still fail R); no_initial_condition: an initial condition (ds, dp or dl)
// has no intact floating position (it sinks or finds no equilibrium), so there is no index to attain.
enum class IndexStatus { computed, no_initial_condition };
const char* to_string(IndexStatus s);

struct IndexResult {
  IndexStatus status = IndexStatus::computed;
  std::string message;  // why there is no index (status no_initial_condition)
  double required_index = 0.0, attained_index = 0.0;
  bool passes = false;
  std::string reason;  // why it fails
  PartialIndex partial[3];
  std::vector<GeneratedCase> cases;
  std::vector<CaseResult> results;  // per draught and case, draught-major
  int evaluations = 0;              // distinct flooding calculations the index needs
  int evaluations_reused = 0;       // of them, taken from IndexOptions::cache
  // Final floods (flood() calls: each calculation's, and its tanks-kept one where it breaches a tank) that
  // were another calculation's: the same body, so the same result (IndexOptions::share_calculations).
  int floods_shared = 0;
  // What the caller should know but that does not stop the index: dp off the draught SOLAS II-1/2.11
  // defines (dl + 0.6 (ds − dl)) by more than the tolerance of check_initial_draughts.
  std::vector<std::string> warnings;
};

// SOLAS II-1/2.10–2.12: dl ≤ dp ≤ ds, and dp = dl + 0.6 (ds − dl) (Reg. 2.11). Throws InputError (naming
// subdivision.initial_conditions and the three draughts with their load cases) when the order is broken
// beyond 1 mm; returns a warning when dp is off its definition by more than max(0.05 m, 2 % of ds − dl).
std::vector<std::string> check_initial_draughts(const double draft_m[3], const std::string loadcase[3]);

struct InitialConditions {
  const compartments::LoadingCondition* ds = nullptr;
  const compartments::LoadingCondition* dp = nullptr;
  const compartments::LoadingCondition* dl = nullptr;
};

// Whether one side's damage cases stand for both (Reg. 7.5 asks for both sides of an unsymmetrical
// arrangement only): the compartments mirror each other (arrangement_is_symmetric), and so do the openings
// (position, kind, the room they lead to), the immersion limits' points (by stages), the flood openings and
// each initial condition's loading (every tank fill has its mirror: the same volume and density in the
// mirror tank; the other masses' transverse moment is 0), all within 1e-6·B (volumes 1e-6 relative). Empty
// when so; else what breaks the symmetry first, for a message.
std::string index_asymmetry(const compartments::Arrangement& ship, const InitialConditions& ic,
                            const SubdivisionData& d);
// The warning (of the index and of `floodline cases`) where the compartments mirror each other but what
// index_asymmetry found does not.
std::string both_sides_warning(const std::string& asymmetry);

// Reg. 6 for the ship.
double required_index(const SubdivisionData& data);

// The whole analysis. Bit-identical for any thread count: flooding calculations are independent and the
// sums run in case order.
IndexResult attained_subdivision_index(const compartments::Arrangement& ship,
                                       const InitialConditions& conditions, const SubdivisionData& data,
                                       const IndexOptions& options = {});

}  // namespace floodline::regulations
