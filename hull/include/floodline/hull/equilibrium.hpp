#pragma once
// Floating position for a given displacement and centre of gravity, and the free-trim GZ curve.
#include <Eigen/Core>
#include <limits>
#include <string>
#include <vector>

#include "floodline/hull/hydrostatics.hpp"

namespace floodline::hull {

// What floats: the ship's mass and centre of gravity (LCG, TCG, VCG in ship axes).
struct MassProperties {
  double displacement_t = 0.0;
  Eigen::Vector3d centre_of_gravity_m = Eigen::Vector3d::Zero();
};

// A liquid in a closed tank: its surface stays parallel to the sea, so its centre moves with heel and trim
// (the free-surface effect comes from the actual free surface, not from a constant).
struct LiquidLoad {
  const Hull* tank = nullptr;  // the tank's closed geometry
  double volume_m3 = 0.0;      // liquid volume, 0..tank volume
  double density_t_per_m3 = 1.025;
  // Optional: a point of this liquid's free surface from an earlier level (e.g. the ship upright, which is
  // where a damaged equilibrium's iteration starts). The first level's search starts on the plane through it
  // with the new normal, one integration where it is right instead of a bracketed search from the tank's
  // middle; only a starting point: the level converges to its tolerance wherever it starts. NaN: none.
  Eigen::Vector3d surface_hint_m = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
};

// A space open to the sea (lost buoyancy, SOLAS II-1/7-2.1): sea water fills it up to the outside waterplane
// times its permeability, so it takes `permeability` × its immersed volume away from the buoyancy.
struct FloodedSpace {
  const Hull* space = nullptr;  // the space's closed geometry (inside the hull)
  double permeability = 1.0;
};

// What floats: the hull, the spaces open to the sea, the moving liquids, and every other mass.
struct FloatingBody {
  const Hull* hull = nullptr;
  std::vector<FloodedSpace> flooded;
  std::vector<LiquidLoad> liquids;
  MassProperties fixed;  // lightship, deadweight and solid loads (liquids excluded)

  double displacement_t() const;  // fixed + liquids
  // Centre of gravity with the liquids levelled for the given upward normal (ship axes).
  Eigen::Vector3d centre_of_gravity_m(const Eigen::Vector3d& normal) const;
};

struct EquilibriumOptions {
  int max_iterations = 60;
  double volume_tolerance = 1e-12;   // |V - ∇| / ∇
  double lever_tolerance_m = 1e-10;  // |B - G| across the vertical, per metre of Lpp
  void validate() const;             // throws InputError on non-positive values
};

enum class EquilibriumStatus {
  converged,
  no_equilibrium,  // the iteration did not find a floating position (reported, never NaN)
  sinks,           // the displacement exceeds what the whole closed hull can give
};
const char* to_string(EquilibriumStatus s);

// Where the liquids' free surfaces were at the previous point of a curve (or at the equilibrium it starts
// from): the next point starts each level's search there (the plane through that centre with the new normal
// is right to second order). Only a starting point: the levels converge to the same tolerances whatever it
// holds.
struct LiquidLevelHints {
  std::vector<Eigen::Vector3d> surface_centres_m;  // per liquid of the body; empty: no hint yet
  // Along a GZ curve (gz_at_heel keeps it): each liquid's level offset at the last converged points (up to
  // three, in the order computed) and its slope in heel along the curve, d(offset)/d(heel) = x̄·dn/dφ with
  // x̄ its free surface's centre and dn/dφ the normal's change with the heel and the trim that follows it.
  // From two points on, a point's first level starts where the polynomial through those values and slopes
  // puts it (as next_gz_guess does for the attitude): right to the fourth order in the heel step instead of
  // the second, so the first evaluation's one-integration levels are close enough for Newton's next step.
  struct CurvePoint {
    double heel_rad = 0.0;
    std::vector<double> offset_m, offset_slope_m_per_rad;  // per liquid; NaN where it has no free surface
  };
  std::vector<CurvePoint> along_curve;
};

// One point of a GZ curve: the ship held at `heel_rad`, free to sink and trim at constant displacement.
struct GzPoint {
  EquilibriumStatus status = EquilibriumStatus::no_equilibrium;
  double heel_rad = 0.0;
  double gz_m = 0.0;  // positive = righting (moment back towards upright for a positive heel)
  Attitude attitude;
  Waterplane waterplane;
  bool waterplane_defined = false;  // false at heel ±90° (no draft or trim there)
  // The depth of the hull's lowest point under the waterplane, square to it: the draft that means
  // something at large heel (waterplane.draft_m is the plane's height at the centreline amidships, which
  // goes negative once the centreline leaves the water). NaN for a screened point (not computed).
  double keel_draft_m = 0.0;
  Eigen::Vector3d waterplane_centroid_m = Eigen::Vector3d::Zero();  // pivot for the next point's guess
  // How the free-trim attitude moves with the heel here, d(offset_m)/d(heel) and d(trim angle)/d(heel): from
  // the converged Jacobian by the implicit-function theorem (f1 = f2 = 0 held as the heel changes). NaN
  // where the point did not converge. The next points' guesses extrapolate with them (next_gz_guess).
  double offset_slope_m_per_rad = std::numeric_limits<double>::quiet_NaN();
  double trim_slope = std::numeric_limits<double>::quiet_NaN();  // rad of trim angle per rad of heel
  // A screened point (GzAccuracy::screened): the buoyancy at Newton's first step from the guess taken to
  // first order from the guess's evaluation, not integrated again (the liquids levelled, or turned, at the
  // step's attitude itself), so GZ and the plane carry the error that step leaves, second order in it.
  // screen_gz_m is the size of the first-order corrections that went into its GZ (the change from the
  // guess, each term of the step's, and each liquid level's): over the Ro-Ro's index (214 315 points) the
  // error against the point converged from the same guess was at most 0.094 of it, 2·10⁻⁶ of it typically
  // (docs/performance.md). screen_offset_m, screen_trim_rad: the step. All 0 for a converged point.
  bool screened = false;
  double screen_gz_m = 0.0, screen_offset_m = 0.0, screen_trim_rad = 0.0;
};

// How far gz_at_heel takes a point: to the solver's tolerances, or screened — one evaluation of the buoyancy
// at the guess and the Newton step from it to first order — where only the sign of GZ (or whether it clears
// a threshold) is wanted and the guess is close (the step within 10⁻⁴ in trim angle and 10⁻⁴·L in offset, the
// heel away from upright and the beam ends). A point that does not qualify is converged as usual.
enum class GzAccuracy { converged, screened };

struct Equilibrium {
  EquilibriumStatus status = EquilibriumStatus::no_equilibrium;
  std::string message;
  Attitude attitude;      // the plane itself, valid at any heel
  Waterplane waterplane;  // draft amidships, heel, trim (draft/trim 0 where waterplane_defined is false)
  bool waterplane_defined = false;  // false on its side or on end, or trimmed past it (to_waterplane)
  double draft_aft_m = 0.0, draft_fwd_m = 0.0;
  double gm_m = 0.0;        // transverse GM: slope of the free-trim GZ curve at the equilibrium heel (fluid)
  double gm_solid_m = 0.0;  // the same with the liquids frozen (no free-surface effect)
  double free_surface_moment_tm = 0.0;  // Σ ρ·i of the liquids' free surfaces about their transverse axes
  double displacement_t = 0.0;          // liquids included
  Eigen::Vector3d centre_of_gravity_m = Eigen::Vector3d::Zero();  // liquids levelled at this attitude
  double gml_m = 0.0;  // longitudinal GM: KB + BMl - KG at the equilibrium
  Eigen::Vector3d centre_of_buoyancy_m = Eigen::Vector3d::Zero();
  int iterations = 0;
  // Where the liquids' free surfaces are at this equilibrium (converged only; else empty): the start of the
  // levels at the first point of a GZ curve from here, which is this very attitude.
  LiquidLevelHints liquid_levels;
  // The GZ curve's point at this heel (converged only; else status no_equilibrium): the evaluation the solve
  // ended on, at this very attitude, so a curve from θe need not solve its first point again. Its GZ is the
  // heel balance's residual (within the lever tolerance of 0), its slopes those of the free-trim curve.
  GzPoint gz_point;
};

// Free floating: draft, heel and trim such that the volume is Δ/ρ and B lies on the vertical through G.
// Newton with the analytic Jacobian (waterplane area, moments and inertia); a safeguarded fallback
// (bracketed sinkage plus damped angle steps) when Newton stalls.
Equilibrium solve_equilibrium(const Hull& hull, const MassProperties& mass, const Environment& env,
                              const EquilibriumOptions& options = {});
Equilibrium solve_equilibrium(const FloatingBody& body, const Environment& env,
                              const EquilibriumOptions& options = {});

// GZ at one heel. `guess` (offset and trim angle; e.g. the previous point's plane turned to this heel about
// its waterplane centroid) is where Newton starts; nullptr starts from the level plane of the right volume.
GzPoint gz_at_heel(const Hull& hull, const MassProperties& mass, double heel_rad, const Environment& env,
                   const EquilibriumOptions& options = {}, const Attitude* guess = nullptr);
GzPoint gz_at_heel(const FloatingBody& body, double heel_rad, const Environment& env,
                   const EquilibriumOptions& options = {}, const Attitude* guess = nullptr,
                   LiquidLevelHints* hints = nullptr,  // read and updated when given
                   GzAccuracy accuracy = GzAccuracy::converged);

// The trimming lever at a fixed trim angle, the heel held at 0 and the plane's offset giving the body's
// buoyancy: −(trimming moment about G)/∇, positive towards level (a moment that brings a positive trim back),
// so that its slope at a balance is GMl, as GZ's is GM. What tells a ship unstable in trim (one flooded at an
// end: compartments' pitchpole scan). converged: the offset was found (at any trim angle, past standing on
// end as well); `offset_guess_m` (NaN: none) starts its search.
struct TrimLeverPoint {
  EquilibriumStatus status = EquilibriumStatus::no_equilibrium;  // converged, or sinks (too little volume)
  double trim_angle_rad = 0.0, offset_m = 0.0, lever_m = 0.0;
};
TrimLeverPoint trim_lever_at(const FloatingBody& body, double trim_angle_rad, const Environment& env,
                             double offset_guess_m = std::numeric_limits<double>::quiet_NaN());

struct GzCurve {
  EquilibriumStatus status = EquilibriumStatus::no_equilibrium;  // worst status over the points
  std::string message;
  std::vector<GzPoint> points;  // in the order of the requested heels
  double gz_max_m = 0.0;        // largest GZ on the requested heels (interpolated maximum not assumed)
  double heel_at_gz_max_rad = 0.0;
  double vanishing_angle_rad = 0.0;  // first heel past `from_heel_rad` where GZ turns negative
  bool vanishing_found = false;      // false: GZ stays positive to the last computed heel
  double range_rad = 0.0;            // positive range from `from_heel_rad` (to the last heel if no vanishing)
};

// GZmax, range and vanishing angle of a GZ curve on one side of the equilibrium heel: side +1 to starboard
// (increasing heel, GZ positive righting), side −1 to port (decreasing heel, righting GZ negative; the
// summary's GZ values are then the righting lever, positive, and its heels negative). `computed` is false
// when no converged point lies on that side.
struct GzSummary {
  int side = 1;
  bool computed = false;
  double gz_max_m = 0.0, heel_at_gz_max_rad = 0.0;
  double vanishing_angle_rad = 0.0, range_rad = 0.0;
  bool vanishing_found = false;
};
GzSummary summarize_gz(const std::vector<GzPoint>& points, double from_heel_rad, int side);

// GZ at each heel (any order, both sides), warm-started from point to point. The summary (GZmax, range,
// vanishing angle) is taken on the side of increasing heel starting at `from_heel_rad` (the equilibrium).
GzCurve gz_curve(const Hull& hull, const MassProperties& mass, const std::vector<double>& heels_rad,
                 const Environment& env, const EquilibriumOptions& options = {}, double from_heel_rad = 0.0);

// The starting plane for the GZ point at `heel_rad` after `previous`: its plane turned about its waterplane
// centroid. Nothing (no useful guess) when the previous point did not converge or the step exceeds 0.2 rad.
std::optional<Attitude> next_gz_guess(const GzPoint& previous, double heel_rad);
// The same from the curve so far (in the order computed): from the last converged points (up to three) on
// one side of the new heel and within 0.2 rad, the offset and trim angle extrapolated by the polynomial
// that matches their values and slopes (Hermite: cubic through two points, quintic through three); with one
// point, its plane turned about its waterplane centroid.
std::optional<Attitude> next_gz_guess(const std::vector<GzPoint>& curve, double heel_rad);
GzCurve gz_curve(const FloatingBody& body, const std::vector<double>& heels_rad, const Environment& env,
                 const EquilibriumOptions& options = {}, double from_heel_rad = 0.0);

// The liquid's levelled state in its tank for an upward normal: the surface offset and its integrals.
struct LiquidState {
  double offset_m = 0.0;
  ImmersedIntegrals integrals;  // of the liquid body; the "waterplane" is its free surface
};
LiquidState level_liquid(const LiquidLoad& liquid, const Eigen::Vector3d& normal, double guess_offset_m);

// The offset at which `hull` has `volume_m3` below a plane of the given normal (bracketed Newton).
double offset_for_volume(const Hull& hull, const Eigen::Vector3d& normal, double volume_m3,
                         double guess_offset_m);

// The hydrostatics of the level ship (no heel, no trim) at a displacement: the waterplane of that volume
// square to z. Its lcb_m is "the level LCB" that KN curves conventionally float G at.
Hydrostatics level_hydrostatics(const Hull& hull, double displacement_t, const Environment& env);

// KN cross curve at one displacement: GZ with G on the baseline at the centreline, at `lcg_m` (free trim).
std::vector<GzPoint> kn_curve(const Hull& hull, double displacement_t, double lcg_m,
                              const std::vector<double>& heels_rad, const Environment& env,
                              const EquilibriumOptions& options = {});

}  // namespace floodline::hull
