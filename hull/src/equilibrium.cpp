// Floating equilibrium and free-trim GZ by Newton's method with the analytic Jacobian.
// (~620 lines, one file: the equilibrium, the GZ curve and the KN curves share the private System, its
// Jacobian and the loll walk; they are one solver seen three ways.)
//
// Unknowns: the plane offset c, the trim angle t and (for free floating) the heel h, with the upward
// normal n = (sin t, cos t sin h, cos t cos h). With D = ∫p dV - V·G (the buoyancy moment about G):
//   f1 = V - ∇            (Archimedes)
//   f2 = D·e_L            (no trimming moment; e_L = ∂n/∂t = (cos t, -sin t sin h, -sin t cos h))
//   f3 = D·e_T            (no heeling moment;  e_T = (0, cos h, -sin h), and ∂n/∂h = cos t·e_T)
// GZ = -f3/V: positive when B lies to the low side of G, i.e. righting for a positive heel.
// The derivatives follow from moving the plane: dV = ∫cap (dc - dn·p) dA, d∫p dV = ∫cap p (dc - dn·p) dA,
// so the Jacobian needs only the waterplane area, first and second moments (ImmersedIntegrals).
#include <Eigen/Dense>
#include <algorithm>
#include <boost/container/small_vector.hpp>
#include <cmath>
#include <sstream>

#include "floodline/hull/equilibrium.hpp"

#include "floodline/base/constants.hpp"
#include "floodline/base/error.hpp"
#include "floodline/base/interpolation.hpp"

namespace floodline::hull {

void EquilibriumOptions::validate() const {
  if (max_iterations <= 0) throw InputError("max_iterations", "must be positive", "use the default 60");
  if (!(volume_tolerance > 0) || !(lever_tolerance_m > 0))
    throw InputError("tolerances", "must be positive", "use the defaults 1e-12 and 1e-10");
}

const char* to_string(EquilibriumStatus s) {
  switch (s) {
    case EquilibriumStatus::converged:
      return "converged";
    case EquilibriumStatus::no_equilibrium:
      return "no_equilibrium";
    case EquilibriumStatus::sinks:
      return "sinks";
  }
  return "unknown";
}

namespace {

constexpr double kMaxAngleStep_rad = 0.15;

// The value at `at` of the polynomial of degree 2m − 1 with the values f[i] and slopes df[i] at the m
// distinct nodes x[i] (Hermite interpolation, Newton's divided differences with each node taken twice).
double hermite_at(const double* x, const double* f, const double* df, std::size_t m, double at) {
  constexpr std::size_t kMax = 6;
  double z[kMax], q[kMax][kMax];
  const std::size_t n = 2 * m;
  for (std::size_t i = 0; i < m; ++i) {
    z[2 * i] = z[2 * i + 1] = x[i];
    q[2 * i][0] = q[2 * i + 1][0] = f[i];
    q[2 * i + 1][1] = df[i];
    if (i > 0) q[2 * i][1] = (f[i] - f[i - 1]) / (x[i] - x[i - 1]);
  }
  for (std::size_t k = 2; k < n; ++k)
    for (std::size_t r = k; r < n; ++r) q[r][k] = (q[r][k - 1] - q[r - 1][k - 1]) / (z[r] - z[r - k]);
  double value = q[n - 1][n - 1];
  for (std::size_t r = n - 1; r-- > 0;) value = q[r][r] + (at - z[r]) * value;
  return value;
}

// The last points of a curve (up to `max`, the latest first) that `usable` accepts, lying within 0.2 rad of
// `heel` on one side of it and in order: the nodes a polynomial may extrapolate from to `heel`.
template <class Point, class Usable>
std::size_t nodes_before(const std::vector<Point>& curve, double heel, Usable usable, const Point** out,
                         std::size_t max) {
  std::size_t m = 0;
  for (std::size_t k = curve.size(); k-- > 0 && m < max;) {
    const Point& q = curve[k];
    if (!usable(q) || std::abs(heel - q.heel_rad) > 0.2) break;
    const double last = m == 0 ? heel : out[m - 1]->heel_rad;
    if (!((q.heel_rad < last && heel > curve.back().heel_rad) ||
          (q.heel_rad > last && heel < curve.back().heel_rad)))
      break;  // not on one side, in order
    out[m++] = &q;
  }
  return m;
}

// The plane's upward normal at trim angle t and heel h (attitude_normal) with the axes its derivatives
// follow: ∂n/∂t = e_L, the trimmed ship's longitudinal axis, and ∂n/∂h = cos t · e_T, e_T the heeled
// transverse axis; and the sines and cosines they are made of.
struct PlaneFrame {
  double st, ct, sh, ch;
  Eigen::Vector3d n, el, et;
};
PlaneFrame plane_frame(double t, double h) {
  const double st = std::sin(t), ct = std::cos(t), sh = std::sin(h), ch = std::cos(h);
  return {st, ct, sh, ch, {st, ct * sh, ct * ch}, {ct, -st * sh, -st * ch}, {0.0, ch, -sh}};
}

// The per-liquid state of one solve, held inline up to kInlineLiquids liquids (a condition's partly filled
// tanks: 14 on the Ro-Ro), so that a GZ point or an equilibrium allocates nothing on the heap; a body with
// more liquids spills to the heap and works the same.
constexpr std::size_t kInlineLiquids = 16;
template <class T>
using SmallVector = boost::container::small_vector<T, kInlineLiquids>;

struct System {
  const FloatingBody& body;
  double target_volume_m3;       // ∇ = Δ/ρ
  double displacement_t;         // Δ, liquids included
  Eigen::Vector3d fixed_moment;  // Δ_fixed · G_fixed
  double length_m;
  // The centre of each liquid's free surface at its last level (NaN before the first): the plane through it
  // with the new normal is the next level to second order in the change of normal, which is where the
  // level's Newton search starts (one or two integrations instead of three or more from the old offset).
  mutable SmallVector<Eigen::Vector3d> surface_centres;
  // Each liquid's state at the last evaluation, at (c, t, h) = `states_at` (its offset the warm start of the
  // next level where there is no surface centre yet), and whether it was levelled to its tolerance there:
  // the exact re-level of a linearised evaluation at that point keeps those.
  struct LiquidTrack {
    LiquidState state{std::numeric_limits<double>::quiet_NaN(), {}};
    bool exact = false;
    double step_fraction = 1.0;  // |δV| / tank volume its level's last (linearised) step made; 0 if converged
  };
  mutable SmallVector<LiquidTrack> liquids = SmallVector<LiquidTrack>(body.liquids.size());
  mutable double states_at[3] = {std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0};
};

struct Evaluation {
  double volume = 0;
  Eigen::Vector3d f = Eigen::Vector3d::Zero();          // f1, f2, f3
  Eigen::Matrix3d jac = Eigen::Matrix3d::Zero();        // columns: d/dc, d/dt, d/dh (liquids moving)
  Eigen::Matrix3d jac_solid = Eigen::Matrix3d::Zero();  // same with the liquids frozen
  double waterplane_area = 0;
  Eigen::Vector3d waterplane_centroid = Eigen::Vector3d::Zero();
  Eigen::Vector3d g = Eigen::Vector3d::Zero();      // centre of gravity at this attitude
  Eigen::Vector3d dg_dt = Eigen::Vector3d::Zero();  // its derivative in trim (the liquids moving)
  double free_surface_moment_tm = 0;
  bool exact = true;  // every liquid levelled to its volume tolerance (not one linearised step)
  // Σ ρ·|δM·e_T| over the liquids moved to first order here (a linearised level's dc·∫p dA, a turned
  // level's −Cc·δn): the size of those corrections to the heeling moment, t·m (a screened point's bound).
  double level_corrections_tm = 0;
  ImmersedIntegrals buoyancy;  // of the hull less its flooded spaces at this plane
};

// A liquid's level from one integration where the starting plane is close (see evaluate): within this
// fraction of the tank's volume of the liquid's, the plane is moved by δV/A and the moment corrected to
// first order, ∂M/∂c = ∫cap p dA.
constexpr double kLinearisedLevelFraction = 1e-2;
constexpr double kExactStepFraction = 1e-9;
// A screened GZ point (evaluate's `turn`) turns a liquid's level from the guess's evaluation instead of
// integrating it again where that level's one step was within this fraction of the tank's volume: its
// error, second order in the step, is then below 10⁻¹² of the tank's volume.
constexpr double kTurnedLevelFraction = 1e-6;

// Buoyancy of the body: the hull less the flooded spaces (each times its permeability).
ImmersedIntegrals buoyancy(const FloatingBody& b, const Eigen::Vector3d& n, double c) {
  ImmersedIntegrals in = integrate_immersed(*b.hull, n, c);
  for (const FloodedSpace& f : b.flooded) {
    if (f.permeability == 0.0) continue;
    const ImmersedIntegrals sp = integrate_immersed(*f.space, n, c);
    in.volume_m3 -= f.permeability * sp.volume_m3;
    in.volume_moment_m4 -= f.permeability * sp.volume_moment_m4;
    in.waterplane_area_m2 -= f.permeability * sp.waterplane_area_m2;
    in.waterplane_moment_m3 -= f.permeability * sp.waterplane_moment_m3;
    in.waterplane_second_m4 -= f.permeability * sp.waterplane_second_m4;
  }
  return in;
}

// A levelled liquid's share of the mass moment and of Σ ρ_l Cc_l (the free-surface tensor).
void accumulate_liquid(const LiquidLoad& l, const LiquidState& ls, Eigen::Vector3d& mass_moment,
                       Eigen::Matrix3d& free_surface) {
  mass_moment += l.density_t_per_m3 * ls.integrals.volume_moment_m4;
  const double al = ls.integrals.waterplane_area_m2;
  if (al > 0) {
    const Eigen::Vector3d ml = ls.integrals.waterplane_moment_m3;
    free_surface += l.density_t_per_m3 * (ls.integrals.waterplane_second_m4 - ml * ml.transpose() / al);
  }
}

// `linearise`: a liquid whose starting plane (the hint) misses its volume by a little is not levelled to
// convergence but moved by one Newton step with its moment corrected to first order (one integration instead
// of two or three), and the evaluation is marked inexact. Newton does that in its intermediate steps only:
// the evaluation it converges on is always exact (newton()). `same_point`: an evaluation at this very (c, t,
// h) whose buoyancy integrals are reused (only the liquids are levelled again). `turn`: with `same_point`
// the buoyancy at a nearby plane (a screened GZ point's first-order step), and each liquid whose last
// level's step was within kTurnedLevelFraction of its volume is not integrated again but turned to the new
// normal about its free surface's centre (moment −Cc·δn, the volume kept: both right to second order in δn,
// 10⁻⁵ here); the others are levelled as with `linearise`.
Evaluation evaluate(const System& s, double c, double t, double h, bool linearise = false,
                    const Evaluation* same_point = nullptr, bool turn = false) {
  const PlaneFrame frame = plane_frame(t, h);
  const double st = frame.st, ct = frame.ct, sh = frame.sh, ch = frame.ch;
  const Eigen::Vector3d &n = frame.n, &el = frame.el, &et = frame.et;
  const Eigen::Vector3d et_h(0.0, -sh, -ch);
  const ImmersedIntegrals in = same_point ? same_point->buoyancy : buoyancy(s.body, n, c);
  const double v = in.volume_m3;
  const Eigen::Vector3d& m = in.waterplane_moment_m3;
  const Eigen::Matrix3d& cap = in.waterplane_second_m4;
  const double a = in.waterplane_area_m2;

  Evaluation e;
  // Moving liquids: G depends on the attitude. Keeping each liquid's volume, its first moment changes by
  // -Cc·dn with Cc the central second moment of its free surface (the free-surface effect).
  Eigen::Vector3d mass_moment = s.fixed_moment;
  Eigen::Matrix3d free_surface = Eigen::Matrix3d::Zero();  // Σ ρ_l Cc_l
  // Re-levelling at the point of the last evaluation: the liquids levelled exactly there keep their state.
  const bool keep_exact =
      same_point && !linearise && s.states_at[0] == c && s.states_at[1] == t && s.states_at[2] == h;
  const Eigen::Vector3d n_before =
      turn ? plane_frame(s.states_at[1], s.states_at[2]).n : Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < s.body.liquids.size(); ++i) {
    const LiquidLoad& l = s.body.liquids[i];
    if (keep_exact && s.liquids[i].exact) {
      accumulate_liquid(l, s.liquids[i].state, mass_moment, free_surface);
      continue;
    }
    if (turn && s.liquids[i].step_fraction <= kTurnedLevelFraction &&
        s.liquids[i].state.integrals.waterplane_area_m2 > 0 && s.surface_centres[i].allFinite()) {
      LiquidState& ls = s.liquids[i].state;
      const ImmersedIntegrals& fs = ls.integrals;
      const Eigen::Vector3d ml = fs.waterplane_moment_m3;
      const Eigen::Matrix3d cc = fs.waterplane_second_m4 - ml * ml.transpose() / fs.waterplane_area_m2;
      const Eigen::Vector3d turned = cc * (n - n_before);
      ls.integrals.volume_moment_m4 -= turned;
      e.level_corrections_tm += l.density_t_per_m3 * std::abs(turned.dot(et));
      ls.offset_m = n.dot(s.surface_centres[i]);
      s.liquids[i].exact = false;
      e.exact = false;
      accumulate_liquid(l, ls, mass_moment, free_surface);
      continue;
    }
    const Eigen::Vector3d& centre = s.surface_centres[i];
    const double guess = std::isfinite(centre[0]) ? n.dot(centre) : s.liquids[i].state.offset_m;
    LiquidState ls;
    const double full = l.tank->total_volume_m3();
    bool levelled = false, liquid_exact = true;
    double shifted_by = 0.0, step_fraction = 0.0;
    if (linearise && std::isfinite(guess) && l.volume_m3 > 0.0 && l.volume_m3 < full * (1.0 - 1e-12)) {
      const ImmersedIntegrals at = integrate_immersed(*l.tank, n, guess);
      const double dv = l.volume_m3 - at.volume_m3, area = at.waterplane_area_m2;
      if (std::abs(dv) <= 1e-13 * full) {  // within level_liquid's tolerance: its answer, exactly
        ls = {guess, at};
        levelled = true;
      } else if (area > 0 && std::abs(dv) <= kLinearisedLevelFraction * full) {
        const double dc = dv / area;
        ls = {guess + dc, at};
        ls.integrals.volume_m3 = l.volume_m3;
        ls.integrals.volume_moment_m4 += dc * at.waterplane_moment_m3;
        shifted_by = dc;  // the next start is the moved plane: its centre shifted along n by the step
        step_fraction = std::abs(dv) / full;
        e.level_corrections_tm += l.density_t_per_m3 * std::abs(dc * at.waterplane_moment_m3.dot(et));
        // Within kExactStepFraction the corrected moment is as good as a converged level's (its error is
        // second order in the step, below the 10⁻¹³ volume tolerance's first-order one).
        if (std::abs(dv) > kExactStepFraction * full) e.exact = liquid_exact = false;
        levelled = true;
      } else if (area > 0) {
        ls = level_liquid(l, n, guess + dv / area);  // the step already taken
        levelled = true;
      }
    }
    if (!levelled) ls = level_liquid(l, n, guess);
    if (ls.integrals.waterplane_area_m2 > 0)
      s.surface_centres[i] =
          ls.integrals.waterplane_moment_m3 / ls.integrals.waterplane_area_m2 + shifted_by * n;
    s.liquids[i] = {ls, liquid_exact, step_fraction};
    accumulate_liquid(l, ls, mass_moment, free_surface);
  }
  s.states_at[0] = c;
  s.states_at[1] = t;
  s.states_at[2] = h;
  const Eigen::Vector3d g = mass_moment / s.displacement_t;
  const Eigen::Vector3d dg_dt = -(free_surface * el) / s.displacement_t;
  const Eigen::Vector3d dg_dh = -ct * (free_surface * et) / s.displacement_t;
  const Eigen::Vector3d d = in.volume_moment_m4 - v * g;

  const double dv_dc = a, dv_dt = -el.dot(m), dv_dh = -ct * et.dot(m);
  const Eigen::Vector3d dd_dc = m - dv_dc * g;
  const Eigen::Vector3d dd_dt_solid = -(cap * el) - dv_dt * g;
  const Eigen::Vector3d dd_dh_solid = -ct * (cap * et) - dv_dh * g;
  const Eigen::Vector3d dd_dt = dd_dt_solid - v * dg_dt;
  const Eigen::Vector3d dd_dh = dd_dh_solid - v * dg_dh;

  e.buoyancy = in;
  e.volume = v;
  e.waterplane_area = a;
  if (a > 0) e.waterplane_centroid = m / a;
  e.g = g;
  e.dg_dt = dg_dt;
  e.free_surface_moment_tm = et.dot(free_surface * et);
  e.f << v - s.target_volume_m3, d.dot(el), d.dot(et);
  auto fill = [&](Eigen::Matrix3d& j, const Eigen::Vector3d& ddt, const Eigen::Vector3d& ddh) {
    j << dv_dc, dv_dt, dv_dh,                                                 //
        dd_dc.dot(el), ddt.dot(el) - d.dot(n), ddh.dot(el) - st * d.dot(et),  //
        dd_dc.dot(et), ddt.dot(et), ddh.dot(et) + d.dot(et_h);
  };
  fill(e.jac, dd_dt, dd_dh);
  fill(e.jac_solid, dd_dt_solid, dd_dh_solid);
  return e;
}

// Range of plane offsets over which the immersed volume goes from 0 to the whole closed volume.
void offset_bracket(const Hull& hull, const Eigen::Vector3d& n, double* lo, double* hi) {
  *lo = std::numeric_limits<double>::infinity();
  *hi = -*lo;
  for (int k = 0; k < 8; ++k) {
    const Eigen::Vector3d p((k & 1) ? hull.box_max()[0] : hull.box_min()[0],
                            (k & 2) ? hull.box_max()[1] : hull.box_min()[1],
                            (k & 4) ? hull.box_max()[2] : hull.box_min()[2]);
    *lo = std::min(*lo, n.dot(p));
    *hi = std::max(*hi, n.dot(p));
  }
}

// The plane offset at which `volume_of(c)` (immersed volume and waterplane area at offset c) reaches
// `target`: Newton on c (dV/dc = waterplane area) safeguarded by bisection inside the bracket [lo, hi] where
// the volume goes from 0 to its maximum.
// `at_root`, when given, receives the integrals at the returned offset if they were the last ones computed
// (true returned through `*have_root`), so a caller that needs them does not integrate again.
template <class VolumeAt>
double bracketed_offset(double lo, double hi, double target, double tol, double scale, double guess,
                        VolumeAt volume_of, ImmersedIntegrals* at_root = nullptr, bool* have_root = nullptr) {
  if (have_root) *have_root = false;
  double c = std::isfinite(guess) && guess > lo && guess < hi ? guess : 0.5 * (lo + hi);
  for (int it = 0; it < 200; ++it) {
    const ImmersedIntegrals in = volume_of(c);
    const double f = in.volume_m3 - target;
    if (std::abs(f) <= tol) {
      if (at_root) {
        *at_root = in;
        *have_root = true;
      }
      return c;
    }
    if (f < 0)
      lo = c;
    else
      hi = c;
    double next = in.waterplane_area_m2 > 0 ? c - f / in.waterplane_area_m2 : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (hi - lo <= 1e-15 * (std::abs(hi) + std::abs(lo) + scale)) return next;
    c = next;
  }
  return c;
}

// The offset giving the body's target buoyancy at fixed angles.
// `at_root`, `have_root`: as bracketed_offset's (the buoyancy at the returned offset, where it was the last
// computed), so the Newton that starts there need not integrate that plane again.
double solve_offset(const System& s, double t, double h, double guess, int* evaluations,
                    ImmersedIntegrals* at_root = nullptr, bool* have_root = nullptr) {
  const Eigen::Vector3d n = attitude_normal(h, t);
  double lo, hi;
  offset_bracket(*s.body.hull, n, &lo, &hi);
  return bracketed_offset(
      lo, hi, s.target_volume_m3, 1e-13 * s.target_volume_m3, s.length_m, guess,
      [&](double c) {
        ++*evaluations;
        return buoyancy(s.body, n, c);
      },
      at_root, have_root);
}

double merit(const System& s, const Eigen::Vector3d& f, bool with_heel) {
  const double sv = 1.0 / s.target_volume_m3, sl = 1.0 / (s.target_volume_m3 * s.length_m);
  double r = (f[0] * sv) * (f[0] * sv) + (f[1] * sl) * (f[1] * sl);
  if (with_heel) r += (f[2] * sl) * (f[2] * sl);
  return r;
}

bool converged(const System& s, const EquilibriumOptions& o, const Eigen::Vector3d& f, bool with_heel) {
  const double lever_tol = o.lever_tolerance_m * s.length_m * s.target_volume_m3;
  return std::abs(f[0]) <= o.volume_tolerance * s.target_volume_m3 && std::abs(f[1]) <= lever_tol &&
         (!with_heel || std::abs(f[2]) <= lever_tol);
}

// The last Newton step of a fixed-heel solve, when it is this small (in trim angle, and in offset per metre
// of the hull's length), is taken to first order from the evaluation it starts at instead of by a new
// evaluation: the same rule as a liquid's level within kExactStepFraction of its volume. The neglected
// terms are second order in the step: ½ (dA/dc) δc² for the volume, with δc ≤ 10⁻⁹·L (1.7·10⁻⁷ m on the
// Ro-Ro) and dA/dc the waterline's length over the slopes of the faces it crosses. A face at an angle α to
// the waterplane adds its width over tan α to dA/dc, so the rule holds where no face is nearly parallel to
// the plane: the heel is kept kMinTilt_rad away from upright and from the beam ends, where decks, tank tops,
// bottoms and sides are (a 20 m wide deck at 10⁻³ rad adds 2·10⁴ m: 3·10⁻¹⁰ m³, against the 10⁻¹² volume
// tolerance's 2·10⁻⁸ m³ on the Ro-Ro; a shell of 10² m gives 10⁻¹²). The moments alike, with one more length.
constexpr double kFirstOrderStep = 1e-9;
constexpr double kMinTilt_rad = 1e-3;

// The evaluation at (c + dc, t + dt, h) to first order from `e` at (c, t, h), whose liquids are levelled
// exactly: the residual f + J·(dc, dt); the volume and its moment by their exact derivatives (waterplane
// area and moments, −cap·e_L for the moment in trim); G by the liquids' −F·e_L/Δ (F the free-surface
// tensor). The waterplane's own integrals and the Jacobian stay those of `e` (their change is first order
// in the step, 10⁻⁹ of their size: the next point's guess and the curve's slopes take them).
Evaluation first_order_step(const Evaluation& e, double dc, double dt, double t, double h) {
  Evaluation x = e;
  const Eigen::Vector3d el = plane_frame(t, h).el;
  x.f += e.jac.col(0) * dc + e.jac.col(1) * dt;
  const double dv = e.jac(0, 0) * dc + e.jac(0, 1) * dt;
  x.volume += dv;
  x.buoyancy.volume_m3 += dv;
  x.buoyancy.volume_moment_m4 +=
      e.buoyancy.waterplane_moment_m3 * dc - (e.buoyancy.waterplane_second_m4 * el) * dt;
  x.g += e.dg_dt * dt;
  return x;
}

struct Solution {
  bool ok = false;
  double c = 0, t = 0, h = 0;
  Evaluation eval;
  int iterations = 0;
  bool screened = false;  // GzAccuracy::screened: the first step from the guess taken to first order
  double screen_gz_m = 0, screen_offset_m = 0, screen_trim_rad = 0;  // the corrections it made (GzPoint)
};

// GzAccuracy::screened takes the first Newton step from the guess to first order when it is within this (in
// trim angle, and in offset per metre of the hull's length): a GZ curve's guesses are 10⁻⁶–10⁻⁵ off.
constexpr double kScreenStep = 1e-4;

// Newton on (c, t) or (c, t, h) with step limits and backtracking; returns ok = false when it stalls.
// `start_buoyancy`: the buoyancy integrals at (c, t, h) when the caller has them (solve_offset's last plane).
Solution newton(const System& s, const EquilibriumOptions& o, double c, double t, double h, bool free_heel,
                bool screen = false, const ImmersedIntegrals* start_buoyancy = nullptr) {
  Solution sol;
  // Intermediate evaluations may linearise the liquids' levels; the one converged on is exact: a converged
  // but inexact evaluation is repeated at the same point with every liquid levelled, and checked again. At a
  // fixed heel, a last step within kFirstOrderStep is taken to first order from an exact evaluation.
  Evaluation e;
  if (start_buoyancy) {
    Evaluation at;
    at.buoyancy = *start_buoyancy;
    e = evaluate(s, c, t, h, true, &at);
  } else {
    e = evaluate(s, c, t, h, true);
  }
  const bool first_order = !free_heel && std::abs(std::sin(2.0 * h)) >= std::sin(2.0 * kMinTilt_rad);
  auto newton_step = [&](const Evaluation& ev) {
    Eigen::Vector3d d = Eigen::Vector3d::Zero();
    if (free_heel) {
      d = ev.jac.fullPivLu().solve(-ev.f);
    } else {
      const Eigen::Matrix2d j2 = ev.jac.topLeftCorner<2, 2>();
      d.head<2>() = j2.fullPivLu().solve(-ev.f.head<2>());
    }
    return d;
  };
  auto small = [&](const Eigen::Vector3d& d) {
    return std::abs(d[0]) <= kFirstOrderStep * s.length_m && std::abs(d[1]) <= kFirstOrderStep;
  };
  if (screen && first_order && !converged(s, o, e.f, free_heel)) {
    // Screened: the buoyancy at the Newton step from the guess to first order (the guess's evaluation and
    // its derivatives), the liquids turned or levelled at the step's attitude itself (evaluate's `turn`).
    // What the step changed in GZ bounds what the first-order buoyancy leaves: GzPoint::screened.
    const Eigen::Vector3d step = newton_step(e);
    if (step.allFinite() && std::abs(step[0]) <= kScreenStep * s.length_m &&
        std::abs(step[1]) <= kScreenStep) {
      const double c1 = c + step[0], t1 = t + step[1];
      const Evaluation x = first_order_step(e, step[0], step[1], t, h);
      const Evaluation y = evaluate(s, c1, t1, h, true, &x, true);
      sol = {true, c1, t1, h, y, 1};
      sol.screened = true;
      sol.screen_gz_m = std::abs(y.f[2] / y.volume - e.f[2] / e.volume) +
                        (std::abs(e.jac(2, 0) * step[0]) + std::abs(e.jac(2, 1) * step[1])) / e.volume +
                        y.level_corrections_tm / s.displacement_t;
      sol.screen_offset_m = std::abs(step[0]);
      sol.screen_trim_rad = std::abs(step[1]);
      return sol;
    }
  }
  for (int it = 0; it < o.max_iterations; ++it) {
    sol.iterations = it + 1;
    if (converged(s, o, e.f, free_heel) && !e.exact) e = evaluate(s, c, t, h, false, &e);
    if (converged(s, o, e.f, free_heel)) {
      sol = {true, c, t, h, e, it + 1};
      return sol;
    }
    Eigen::Vector3d step = newton_step(e);
    if (!step.allFinite()) break;
    if (first_order && small(step)) {
      if (!e.exact) {  // the first-order step starts from liquids levelled exactly
        e = evaluate(s, c, t, h, false, &e);
        if (converged(s, o, e.f, free_heel)) return {true, c, t, h, e, it + 1};
        step = newton_step(e);
        if (!step.allFinite()) break;
      }
      if (small(step)) {
        const Evaluation x = first_order_step(e, step[0], step[1], t, h);
        if (converged(s, o, x.f, free_heel)) return {true, c + step[0], t + step[1], h, x, it + 1};
      }
    }
    const double angle = std::max(std::abs(step[1]), std::abs(step[2]));
    if (angle > kMaxAngleStep_rad) step *= kMaxAngleStep_rad / angle;
    const double m0 = merit(s, e.f, free_heel);
    bool accepted = false;
    for (double lambda = 1.0; lambda > 1e-4; lambda *= 0.5) {
      const double c1 = c + lambda * step[0], t1 = t + lambda * step[1], h1 = h + lambda * step[2];
      Evaluation e1 = evaluate(s, c1, t1, h1, true);
      if (merit(s, e1.f, free_heel) < (1.0 - 1e-4 * lambda) * m0 || converged(s, o, e1.f, free_heel)) {
        c = c1;
        t = t1;
        h = h1;
        e = e1;
        accepted = true;
        break;
      }
    }
    if (!accepted) break;
  }
  if (!e.exact) e = evaluate(s, c, t, h, false, &e);  // what is returned is levelled exactly
  sol.c = c;
  sol.t = t;
  sol.h = h;
  sol.eval = e;
  sol.ok = converged(s, o, e.f, free_heel);
  return sol;
}

// Fallback: the volume is satisfied exactly at every trial (bracketed solve for c), and Newton works on the
// angles alone with the reduced (Schur-complement) Jacobian, halving steps until the moments decrease.
Solution reduced_newton(const System& s, const EquilibriumOptions& o, double c, double t, double h,
                        bool free_heel) {
  Solution sol;
  int evals = 0;
  c = solve_offset(s, t, h, c, &evals);
  Evaluation e = evaluate(s, c, t, h);
  for (int it = 0; it < 4 * o.max_iterations; ++it) {
    sol.iterations = it + 1;
    if (converged(s, o, e.f, free_heel)) return {true, c, t, h, e, it + 1};
    // Eliminate dc: dc = -(J12 dt + J13 dh)/J11.
    const Eigen::Matrix3d& j = e.jac;
    Eigen::Vector2d step = Eigen::Vector2d::Zero();
    if (j(0, 0) <= 0) break;
    if (free_heel) {
      Eigen::Matrix2d r;
      r << j(1, 1) - j(1, 0) * j(0, 1) / j(0, 0), j(1, 2) - j(1, 0) * j(0, 2) / j(0, 0),
          j(2, 1) - j(2, 0) * j(0, 1) / j(0, 0), j(2, 2) - j(2, 0) * j(0, 2) / j(0, 0);
      step = r.fullPivLu().solve(-Eigen::Vector2d(e.f[1], e.f[2]));
    } else {
      const double r = j(1, 1) - j(1, 0) * j(0, 1) / j(0, 0);
      if (r == 0) break;
      step[0] = -e.f[1] / r;
    }
    if (!step.allFinite()) break;
    const double angle = step.cwiseAbs().maxCoeff();
    if (angle > kMaxAngleStep_rad) step *= kMaxAngleStep_rad / angle;
    const double m0 = merit(s, Eigen::Vector3d(0, e.f[1], e.f[2]), free_heel);
    bool accepted = false;
    for (double lambda = 1.0; lambda > 1e-6; lambda *= 0.5) {
      const double t1 = t + lambda * step[0], h1 = h + lambda * step[1];
      const double c1 = solve_offset(s, t1, h1, c, &evals);
      Evaluation e1 = evaluate(s, c1, t1, h1);
      if (merit(s, Eigen::Vector3d(0, e1.f[1], e1.f[2]), free_heel) < m0 ||
          converged(s, o, e1.f, free_heel)) {
        c = c1;
        t = t1;
        h = h1;
        e = e1;
        accepted = true;
        break;
      }
    }
    if (!accepted) break;
  }
  return {converged(s, o, e.f, free_heel), c, t, h, e, sol.iterations};
}

Solution solve(const System& s, const EquilibriumOptions& o, double c, double t, double h, bool free_heel,
               bool screen = false, const ImmersedIntegrals* start_buoyancy = nullptr) {
  Solution sol = newton(s, o, c, t, h, free_heel, screen, start_buoyancy);
  if (sol.ok) return sol;
  Solution fb = reduced_newton(s, o, c, t, h, free_heel);
  fb.iterations += sol.iterations;
  return fb;
}

double wrap_angle(double a) {
  a = std::remainder(a, 2.0 * kPi);
  return a;
}

// Free-trim dGZ/dh at a point where f1 = f2 = 0: GZ = -f3/V, with c and t following h.
double gz_slope(const Eigen::Matrix3d& j, double volume) {
  const Eigen::Matrix2d a = j.topLeftCorner<2, 2>();
  const Eigen::Vector2d b = j.block<2, 1>(0, 2);
  const Eigen::RowVector2d cr = j.block<1, 2>(2, 0);
  const Eigen::Vector2d dx = a.fullPivLu().solve(-b);
  const double df3 = j(2, 2) + cr.dot(dx);
  return dx.allFinite() ? -df3 / volume : 0.0;
}

// Each liquid's start for its first level: the point its load gives (LiquidLoad::surface_hint_m), or NaN.
SmallVector<Eigen::Vector3d> surface_hints(const FloatingBody& body) {
  SmallVector<Eigen::Vector3d> centres;
  centres.reserve(body.liquids.size());
  for (const LiquidLoad& l : body.liquids)
    centres.push_back(l.surface_hint_m.allFinite()
                          ? l.surface_hint_m
                          : Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN()));
  return centres;
}

System make_system(const FloatingBody& body, const Environment& env) {
  env.validate();
  if (!body.hull) throw InputError("floating body", "has no hull", "set FloatingBody::hull");
  const MassProperties& mass = body.fixed;
  if (!(mass.displacement_t >= 0) || !std::isfinite(mass.displacement_t))
    throw InputError("displacement_t", "must be a positive number", "give the displacement in tonnes");
  if (!mass.centre_of_gravity_m.allFinite())
    throw InputError("centre of gravity", "LCG, TCG and VCG must be finite numbers", "give them in metres");
  for (const LiquidLoad& l : body.liquids)
    if (!l.tank || !(l.density_t_per_m3 > 0) || !(l.volume_m3 >= 0) ||
        l.volume_m3 > l.tank->total_volume_m3() * (1 + 1e-9))
      throw InputError("liquid load", "needs a tank, a positive density and a volume within the tank's",
                       "check the tank fill and density");
  for (const FloodedSpace& f : body.flooded)
    if (!f.space || !(f.permeability >= 0 && f.permeability <= 1))
      throw InputError("flooded space", "needs a geometry and a permeability in [0, 1]",
                       "check the damage case");
  const double displacement = body.displacement_t();
  if (!(displacement > 0))
    throw InputError("displacement_t", "must be a positive number", "give the displacement in tonnes");
  return {body,
          displacement / env.water_density_t_per_m3,
          displacement,
          mass.displacement_t * mass.centre_of_gravity_m,
          body.hull->particulars().length_m,
          surface_hints(body)};
}

// Largest buoyancy the body can give: the whole hull less its flooded spaces.
double max_buoyancy_m3(const FloatingBody& b) {
  double v = b.hull->total_volume_m3();
  for (const FloodedSpace& f : b.flooded) v -= f.permeability * f.space->total_volume_m3();
  return v;
}

bool sinks(const System& s) {
  return s.target_volume_m3 >= max_buoyancy_m3(s.body) * (1.0 - 1e-12);
}

std::string sinks_message(const System& s) {
  std::ostringstream m;
  m << "displacement " << s.displacement_t << " t needs " << s.target_volume_m3
    << " m³ of buoyancy; the hull (less any flooded spaces) gives at most " << max_buoyancy_m3(s.body)
    << " m³";
  return m.str();
}

// The GZ point at `heel_rad` that a solve ended on (a fixed-heel one, or a free one whose heel it is): GZ
// from its heel residual, the attitude, and the slopes of the free-trim curve there.
GzPoint gz_point_of(const System& s, const Solution& sol, double heel_rad) {
  GzPoint p;
  p.heel_rad = heel_rad;
  p.status = sol.ok ? EquilibriumStatus::converged : EquilibriumStatus::no_equilibrium;
  p.gz_m = -sol.eval.f[2] / sol.eval.volume;
  p.attitude = {heel_rad, sol.t, sol.c};
  const std::optional<Waterplane> wp = to_waterplane(p.attitude, s.body.hull->particulars());
  p.waterplane_defined = wp.has_value();
  p.waterplane = wp.value_or(Waterplane{0.0, heel_rad, 0.0});
  p.waterplane_centroid_m = sol.eval.waterplane_centroid;
  if (sol.ok) {
    // d(c, t)/dh with f1 = f2 = 0 held: J2·(dc, dt) = −(∂f1/∂h, ∂f2/∂h), J2 the (c, t) block.
    const Eigen::Vector2d slope =
        sol.eval.jac.topLeftCorner<2, 2>().fullPivLu().solve(-sol.eval.jac.block<2, 1>(0, 2));
    if (slope.allFinite()) {
      p.offset_slope_m_per_rad = slope[0];
      p.trim_slope = slope[1];
    }
  }
  p.screened = sol.screened;
  p.screen_gz_m = sol.screen_gz_m;
  p.screen_offset_m = sol.screen_offset_m;
  p.screen_trim_rad = sol.screen_trim_rad;
  // Not for a screened point (its caller wants GZ's sign; the search is 4 % of the Ro-Ro's index).
  p.keel_draft_m =
      sol.screened ? std::numeric_limits<double>::quiet_NaN()
                   : deepest_point_depth_m(*s.body.hull,
                                           attitude_normal(p.attitude.heel_rad, p.attitude.trim_angle_rad),
                                           p.attitude.offset_m);
  return p;
}

// How many points of a curve the liquids' starting levels are extrapolated from (as next_gz_guess's).
constexpr std::size_t kCurveLevelPoints = 3;

// The first level of each liquid at the GZ point (heel, guessed trim) starts on the offset the Hermite
// polynomial through the last points' offsets and slopes gives (LiquidLevelHints::along_curve), as a
// surface centre moved along the new normal: the plane through it with that normal has that offset. With
// fewer than two usable points, or out of order, the centres stay as they are (the plane through the last
// centre, right to second order in the heel step).
void start_levels_along_curve(const System& s, const LiquidLevelHints& hints, double heel, double trim) {
  const std::size_t nl = s.body.liquids.size();
  const LiquidLevelHints::CurvePoint* p[kCurveLevelPoints];
  const std::size_t m = nodes_before(
      hints.along_curve, heel,
      [&](const LiquidLevelHints::CurvePoint& q) {
        return q.offset_m.size() == nl && q.offset_slope_m_per_rad.size() == nl;
      },
      p, kCurveLevelPoints);
  if (m < 2) return;
  const Eigen::Vector3d n = attitude_normal(heel, trim);
  double x[kCurveLevelPoints], f[kCurveLevelPoints], df[kCurveLevelPoints];
  for (std::size_t i = 0; i < nl; ++i) {
    Eigen::Vector3d& centre = s.surface_centres[i];
    if (!centre.allFinite()) continue;
    bool usable = true;
    for (std::size_t a = 0; a < m; ++a) {
      x[a] = p[a]->heel_rad;
      f[a] = p[a]->offset_m[i];
      df[a] = p[a]->offset_slope_m_per_rad[i];
      usable = usable && std::isfinite(f[a]) && std::isfinite(df[a]);
    }
    if (!usable) continue;
    const double offset = hermite_at(x, f, df, m, heel);
    if (std::isfinite(offset)) centre += (offset - n.dot(centre)) * n;
  }
}

// After a GZ point: each liquid's offset at the point's attitude (the plane through its surface centre with
// the final normal, which a first-order last step moved by 10⁻⁹ at most) and its slope along the curve,
// x̄·dn/dφ with dn/dφ = ∂n/∂h + ∂n/∂t · dt/dφ. A point that did not converge ends the extrapolation.
void record_levels_along_curve(const System& s, const GzPoint& p, LiquidLevelHints& hints) {
  if (p.status != EquilibriumStatus::converged || !std::isfinite(p.trim_slope)) {
    hints.along_curve.clear();
    return;
  }
  const PlaneFrame frame = plane_frame(p.attitude.trim_angle_rad, p.attitude.heel_rad);
  const Eigen::Vector3d& n = frame.n;
  const Eigen::Vector3d dn = frame.ct * frame.et + frame.el * p.trim_slope;
  // The oldest record is reused once there are three (its vectors keep their storage: no allocation along
  // a curve after its third point).
  std::vector<LiquidLevelHints::CurvePoint>& kept = hints.along_curve;
  if (kept.size() >= kCurveLevelPoints)
    std::rotate(kept.begin(), kept.begin() + 1, kept.end());
  else
    kept.emplace_back();
  LiquidLevelHints::CurvePoint& c = kept.back();
  c.heel_rad = p.attitude.heel_rad;
  const std::size_t nl = s.surface_centres.size();
  c.offset_m.assign(nl, std::numeric_limits<double>::quiet_NaN());
  c.offset_slope_m_per_rad.assign(nl, std::numeric_limits<double>::quiet_NaN());
  for (std::size_t i = 0; i < nl; ++i) {
    const Eigen::Vector3d& centre = s.surface_centres[i];
    // Only a liquid with a free surface at this point: an empty or pressed-full one has no level to follow.
    if (!centre.allFinite() || !(s.liquids[i].state.integrals.waterplane_area_m2 > 0.0)) continue;
    c.offset_m[i] = n.dot(centre);
    c.offset_slope_m_per_rad[i] = centre.dot(dn);
  }
}

Equilibrium make_result(const System& s, const Solution& sol) {
  Equilibrium r;
  r.status = sol.ok ? EquilibriumStatus::converged : EquilibriumStatus::no_equilibrium;
  r.iterations = sol.iterations;
  r.attitude = {wrap_angle(sol.h), wrap_angle(sol.t), sol.c};
  const HullParticulars& hp = s.body.hull->particulars();
  // On its side or on end the waterplane has no draft or trim: they read 0 there.
  const std::optional<Waterplane> wp = to_waterplane(r.attitude, hp);
  r.waterplane_defined = wp.has_value();
  r.waterplane = wp.value_or(Waterplane{0.0, r.attitude.heel_rad, 0.0});
  const double slope = r.waterplane.trim_m / hp.length_m;
  r.draft_aft_m = r.waterplane.draft_m + slope * hp.x_reference_m;
  r.draft_fwd_m = r.waterplane.draft_m - slope * (hp.length_m - hp.x_reference_m);
  // A free-heel solve returns the evaluation at its (c, t, h) (never a first-order step, which only
  // fixed-heel solves take), whose normal is attitude_normal(h, t) to the bit: its buoyancy integrals are
  // this attitude's, and integrating them again would give the same numbers.
  const ImmersedIntegrals& in = sol.eval.buoyancy;
  r.centre_of_buoyancy_m = in.volume_moment_m4 / in.volume_m3;
  r.gm_m = gz_slope(sol.eval.jac, in.volume_m3);
  r.gm_solid_m = gz_slope(sol.eval.jac_solid, in.volume_m3);
  r.free_surface_moment_tm = sol.eval.free_surface_moment_tm;
  r.displacement_t = s.displacement_t;
  r.centre_of_gravity_m = sol.eval.g;
  // Longitudinal: -d(f2)/dt / V at fixed heel with c following = KB + BMl - KG in the trimmed frame.
  const Eigen::Matrix3d& j = sol.eval.jac;
  r.gml_m = j(0, 0) > 0 ? -(j(1, 1) - j(1, 0) * j(0, 1) / j(0, 0)) / in.volume_m3 : 0.0;
  // A converged solve ends on its evaluation at the solution (newton() and reduced_newton() return right
  // after it), so the levels it left are this attitude's.
  if (sol.ok) {
    r.liquid_levels.surface_centres_m.assign(s.surface_centres.begin(), s.surface_centres.end());
    r.gz_point = gz_point_of(s, sol, r.attitude.heel_rad);
    record_levels_along_curve(s, r.gz_point, r.liquid_levels);
  }
  if (!sol.ok) {
    std::ostringstream m;
    m << "no floating position found: residual volume " << sol.eval.f[0] << " m³, lever "
      << sol.eval.f[1] / s.target_volume_m3 << " / " << sol.eval.f[2] / s.target_volume_m3 << " m";
    r.message = m.str();
  }
  return r;
}

FloatingBody simple_body(const Hull& hull, const MassProperties& mass) {
  FloatingBody b;
  b.hull = &hull;
  b.fixed = mass;
  return b;
}

}  // namespace

double FloatingBody::displacement_t() const {
  double d = fixed.displacement_t;
  for (const LiquidLoad& l : liquids) d += l.density_t_per_m3 * l.volume_m3;
  return d;
}

Eigen::Vector3d FloatingBody::centre_of_gravity_m(const Eigen::Vector3d& normal) const {
  Eigen::Vector3d moment = fixed.displacement_t * fixed.centre_of_gravity_m;
  for (const LiquidLoad& l : liquids)
    moment += l.density_t_per_m3 *
              level_liquid(l, normal, std::numeric_limits<double>::quiet_NaN()).integrals.volume_moment_m4;
  return moment / displacement_t();
}

double offset_for_volume(const Hull& hull, const Eigen::Vector3d& n, double volume_m3, double guess) {
  double lo, hi;
  offset_bracket(hull, n, &lo, &hi);
  return bracketed_offset(lo, hi, volume_m3, 1e-13 * hull.total_volume_m3(), 1.0, guess,
                          [&](double c) { return integrate_immersed(hull, n, c); });
}

LiquidState level_liquid(const LiquidLoad& l, const Eigen::Vector3d& n, double guess) {
  LiquidState st;
  const double full = l.tank->total_volume_m3();
  if (l.volume_m3 <= 0.0) return st;
  double lo, hi;
  offset_bracket(*l.tank, n, &lo, &hi);
  if (l.volume_m3 >= full * (1.0 - 1e-12)) {  // pressed full: no free surface, moves with the ship
    st.offset_m = hi + 1.0;
    st.integrals = integrate_immersed(*l.tank, n, st.offset_m);
    return st;
  }
  // The root's integrals come with it when the search ended on a converged evaluation (almost always):
  // the same numbers a second integration at that offset would give, without the second integration.
  bool have = false;
  st.offset_m = bracketed_offset(
      lo, hi, l.volume_m3, 1e-13 * full, 1.0, guess,
      [&](double c) { return integrate_immersed(*l.tank, n, c); }, &st.integrals, &have);
  if (!have) st.integrals = integrate_immersed(*l.tank, n, st.offset_m);
  return st;
}

Equilibrium solve_equilibrium(const Hull& hull, const MassProperties& mass, const Environment& env,
                              const EquilibriumOptions& options) {
  return solve_equilibrium(simple_body(hull, mass), env, options);
}

Equilibrium solve_equilibrium(const FloatingBody& body, const Environment& env,
                              const EquilibriumOptions& options) {
  options.validate();
  const System s = make_system(body, env);
  if (sinks(s)) {
    Equilibrium r;
    r.status = EquilibriumStatus::sinks;
    r.message = sinks_message(s);
    r.displacement_t = s.displacement_t;
    return r;
  }
  int evals = 0;
  ImmersedIntegrals upright;
  bool have_upright = false;
  const double c0 =
      solve_offset(s, 0.0, 0.0, std::numeric_limits<double>::quiet_NaN(), &evals, &upright, &have_upright);
  // Newton alone from upright: where it fails (a heeling moment too large for it, e.g. a flooded wing with
  // the deck edge in) the walk below finds the floating position, and the reduced fallback of solve() would
  // only delay it — on the cargo ship's index it ran 2 236 iterations for the 14 damage cases that need the
  // walk and converged in none of them (a quarter of the index's time).
  Solution sol = newton(s, options, c0, 0.0, 0.0, true, false, have_upright ? &upright : nullptr);
  Equilibrium best = make_result(s, sol);
  const bool failed = best.status != EquilibriumStatus::converged;
  if (!failed && best.gm_m >= 0.0) return best;

  // Unstable in heel (negative GM, e.g. upright with loll), or the free iteration failed (a heeling moment
  // too large for Newton from upright, e.g. a flooded wing with the deck edge in): walk the GZ curve away
  // from the start on both sides and take the nearest stable crossing (GZ from negative to positive with
  // increasing heel on that side). From a loll the start is the unstable equilibrium (GZ = 0); after a
  // failure it is upright, where GZ is whatever the moment gives. The walk starts finely: a loll angle can be
  // a fraction of a degree (a nearly pressed-full tank).
  static const double kWalk_deg[] = {0.05, 0.1, 0.2, 0.5, 1,  2,  3,  4,  5,  6,  8,  10, 12, 15, 18, 21,
                                     24,   27,  30,  35,  40, 45, 50, 55, 60, 65, 70, 75, 80, 85, 90};
  const double h0 = failed ? 0.0 : sol.h, c_start = failed ? c0 : sol.c, t_start = failed ? 0.0 : sol.t;
  double gz0 = 0.0;  // GZ at the start, towards upright positive for a positive heel
  if (failed) {
    const Solution p = solve(s, options, c0, 0.0, 0.0, false, false, have_upright ? &upright : nullptr);
    if (!p.ok) return best;
    gz0 = -p.eval.f[2] / p.eval.volume;
  }
  Equilibrium stable = best;
  double best_distance = std::numeric_limits<double>::infinity();
  for (const double side : {1.0, -1.0}) {
    double c = c_start, t = t_start;
    double prev_heel = h0, prev_gz = gz0 * side;
    bool have_prev = failed;
    if (failed && prev_gz >= 0.0) continue;  // righting towards upright on this side: no crossing beyond
    for (const double step_deg : kWalk_deg) {
      const double heel = h0 + side * step_deg * (kPi / 180.0);
      const Solution p = solve(s, options, c, t, heel, false);
      if (!p.ok) break;
      c = p.c;
      t = p.t;
      const double gz = -p.eval.f[2] / p.eval.volume * side;  // towards upright positive
      if (have_prev && prev_gz < 0.0 && gz >= 0.0) {
        const double guess = prev_heel + (heel - prev_heel) * prev_gz / (prev_gz - gz);
        const Solution q = solve(s, options, p.c, p.t, guess, true);
        const Equilibrium r = make_result(s, q);
        const double distance = std::abs(q.h - h0);
        if (r.status == EquilibriumStatus::converged && r.gm_m > 0 && distance < best_distance - 1e-9) {
          stable = r;
          best_distance = distance;
        }
        break;
      }
      if (!have_prev && gz >= 0.0) break;  // not unstable on this side after all
      prev_heel = heel;
      prev_gz = gz;
      have_prev = true;
    }
  }
  if (stable.status == EquilibriumStatus::converged && stable.gm_m > 0)
    stable.message = failed
                         ? "found by walking the GZ curve from upright (the free iteration did not converge)"
                         : "upright is unstable (GM < 0); the ship lolls to this angle";
  return stable;
}

TrimLeverPoint trim_lever_at(const FloatingBody& body, double trim_angle_rad, const Environment& env,
                             double offset_guess_m) {
  const System s = make_system(body, env);
  TrimLeverPoint p;
  p.trim_angle_rad = trim_angle_rad;
  if (sinks(s)) {
    p.status = EquilibriumStatus::sinks;
    return p;
  }
  int evals = 0;
  p.offset_m = solve_offset(s, trim_angle_rad, 0.0, offset_guess_m, &evals);
  p.lever_m = -evaluate(s, p.offset_m, trim_angle_rad, 0.0).f[1] / s.target_volume_m3;  // −f2/V
  p.status = EquilibriumStatus::converged;
  return p;
}

GzPoint gz_at_heel(const Hull& hull, const MassProperties& mass, double heel_rad, const Environment& env,
                   const EquilibriumOptions& options, const Attitude* guess) {
  return gz_at_heel(simple_body(hull, mass), heel_rad, env, options, guess);
}

GzPoint gz_at_heel(const FloatingBody& body, double heel_rad, const Environment& env,
                   const EquilibriumOptions& options, const Attitude* guess, LiquidLevelHints* hints,
                   GzAccuracy accuracy) {
  options.validate();
  const System s = make_system(body, env);
  if (hints && hints->surface_centres_m.size() == s.surface_centres.size())
    s.surface_centres.assign(hints->surface_centres_m.begin(), hints->surface_centres_m.end());
  struct Keep {  // the levels found here are the next point's hints, however this point ends
    const System& s;
    LiquidLevelHints* h;
    ~Keep() {
      if (h) h->surface_centres_m.assign(s.surface_centres.begin(), s.surface_centres.end());
    }
  } keep{s, hints};
  GzPoint p;
  p.heel_rad = heel_rad;
  if (sinks(s)) {
    p.status = EquilibriumStatus::sinks;
    return p;
  }
  const double t = guess ? guess->trim_angle_rad : 0.0;
  if (hints && guess) start_levels_along_curve(s, *hints, heel_rad, t);
  int evals = 0;
  // With a guess (the previous point of a curve, its plane turned about the old waterplane centroid) Newton
  // starts from it directly: the volume there is already right to second order in the heel step.
  ImmersedIntegrals level;  // without a guess: the level plane's buoyancy, where Newton starts
  bool have_level = false;
  const double c = guess ? guess->offset_m
                         : solve_offset(s, t, heel_rad, std::numeric_limits<double>::quiet_NaN(), &evals,
                                        &level, &have_level);
  const Solution sol = solve(s, options, c, t, heel_rad, false, guess && accuracy == GzAccuracy::screened,
                             have_level ? &level : nullptr);
  p = gz_point_of(s, sol, heel_rad);
  if (hints) record_levels_along_curve(s, p, *hints);
  return p;
}

GzCurve gz_curve(const Hull& hull, const MassProperties& mass, const std::vector<double>& heels_rad,
                 const Environment& env, const EquilibriumOptions& options, double from_heel_rad) {
  return gz_curve(simple_body(hull, mass), heels_rad, env, options, from_heel_rad);
}

GzCurve gz_curve(const FloatingBody& body, const std::vector<double>& heels_rad, const Environment& env,
                 const EquilibriumOptions& options, double from_heel_rad) {
  GzCurve curve;
  curve.status = EquilibriumStatus::converged;
  curve.points.reserve(heels_rad.size());
  const GzPoint* prev = nullptr;
  LiquidLevelHints hints;  // each point's levels start from the last points'
  for (double heel : heels_rad) {
    const std::optional<Attitude> guess = prev ? next_gz_guess(curve.points, heel) : std::nullopt;
    GzPoint p = gz_at_heel(body, heel, env, options, guess ? &*guess : nullptr, &hints);
    if (p.status != EquilibriumStatus::converged && curve.status == EquilibriumStatus::converged) {
      curve.status = p.status;
      curve.message = std::string("GZ not found at heel ") + std::to_string(heel * 180.0 / kPi) + "°";
    }
    curve.points.push_back(p);
    prev = &curve.points.back();
  }
  const GzSummary sum = summarize_gz(curve.points, from_heel_rad, 1);
  if (!sum.computed) return curve;
  curve.gz_max_m = sum.gz_max_m;
  curve.heel_at_gz_max_rad = sum.heel_at_gz_max_rad;
  curve.vanishing_angle_rad = sum.vanishing_angle_rad;
  curve.vanishing_found = sum.vanishing_found;
  curve.range_rad = sum.range_rad;
  return curve;
}

GzSummary summarize_gz(const std::vector<GzPoint>& points, double from_heel_rad, int side) {
  // To port the curve is mirrored (heel → −heel, GZ → −GZ) and summarised as to starboard.
  const double k = side < 0 ? -1.0 : 1.0;
  const double from = k * from_heel_rad;
  struct Pt {
    double heel, gz;
  };
  std::vector<Pt> pts;
  for (const auto& p : points)
    if (k * p.heel_rad >= from - 1e-12 && p.status == EquilibriumStatus::converged)
      pts.push_back({k * p.heel_rad, k * p.gz_m});
  std::sort(pts.begin(), pts.end(), [](const Pt& a, const Pt& b) { return a.heel < b.heel; });
  GzSummary s;
  s.side = side < 0 ? -1 : 1;
  if (pts.empty()) return s;
  s.computed = true;
  s.gz_max_m = pts.front().gz;
  double at_max = pts.front().heel, end = pts.back().heel;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (i > 0 && pts[i].gz < 0.0 && pts[i - 1].gz >= 0.0 && pts[i - 1].heel > from - 1e-12 &&
        !s.vanishing_found) {
      end = zero_crossing(pts[i - 1].heel, pts[i - 1].gz, pts[i].heel, pts[i].gz);
      s.vanishing_found = true;
    }
    if (s.vanishing_found) break;
    if (pts[i].gz > s.gz_max_m) {
      s.gz_max_m = pts[i].gz;
      at_max = pts[i].heel;
    }
  }
  s.heel_at_gz_max_rad = k * at_max;
  s.vanishing_angle_rad = k * end;
  s.range_rad = std::max(0.0, end - from);
  return s;
}

std::optional<Attitude> next_gz_guess(const GzPoint& prev, double heel) {
  if (prev.status != EquilibriumStatus::converged || !prev.waterplane_centroid_m.allFinite() ||
      std::abs(heel - prev.heel_rad) > 0.2)
    return std::nullopt;
  Attitude guess;
  guess.heel_rad = heel;
  guess.trim_angle_rad = prev.attitude.trim_angle_rad;
  guess.offset_m = attitude_normal(heel, guess.trim_angle_rad).dot(prev.waterplane_centroid_m);
  return guess;
}

std::optional<Attitude> next_gz_guess(const std::vector<GzPoint>& curve, double heel) {
  if (curve.empty()) return std::nullopt;
  std::optional<Attitude> guess = next_gz_guess(curve.back(), heel);
  // With two or three converged points before it, on one side and close, the plane's offset and trim angle
  // are extrapolated by the polynomial that matches their values and their slopes in heel (each point's
  // Jacobian gives those exactly): the error of the cubic through two points is a sixth of that of the
  // cubic through four points' values, and the quintic through three is two orders in the step better. What
  // limits it on a real ship is the mesh: the waterline crossing vertices puts kinks in the second
  // derivative that no polynomial follows (the Ro-Ro's first residuals stay near 10⁻⁶ of the volume), so
  // its GZ points after the first take 2.74 evaluations on average instead of 2.90 with the cubic through
  // four values.
  constexpr std::size_t kMaxPoints = 3;
  const GzPoint* p[kMaxPoints];
  const std::size_t m = nodes_before(
      curve, heel,
      [](const GzPoint& q) {
        return q.status == EquilibriumStatus::converged && std::isfinite(q.offset_slope_m_per_rad) &&
               std::isfinite(q.trim_slope);
      },
      p, kMaxPoints);
  if (!guess || m < 2) return guess;
  double x[kMaxPoints], trim[kMaxPoints], dtrim[kMaxPoints], offset[kMaxPoints], doffset[kMaxPoints];
  for (std::size_t a = 0; a < m; ++a) {
    x[a] = p[a]->heel_rad;
    trim[a] = p[a]->attitude.trim_angle_rad;
    dtrim[a] = p[a]->trim_slope;
    offset[a] = p[a]->attitude.offset_m;
    doffset[a] = p[a]->offset_slope_m_per_rad;
  }
  guess->trim_angle_rad = hermite_at(x, trim, dtrim, m, heel);
  guess->offset_m = hermite_at(x, offset, doffset, m, heel);
  return guess;
}

Hydrostatics level_hydrostatics(const Hull& hull, double displacement_t, const Environment& env) {
  const Eigen::Vector3d up(0.0, 0.0, 1.0);
  const double guess = 0.5 * (hull.box_min()[2] + hull.box_max()[2]);
  const double z = offset_for_volume(hull, up, displacement_t / env.water_density_t_per_m3, guess);
  return hydrostatics(hull, {z, 0.0, 0.0}, env);
}

std::vector<GzPoint> kn_curve(const Hull& hull, double displacement_t, double lcg_m,
                              const std::vector<double>& heels_rad, const Environment& env,
                              const EquilibriumOptions& options) {
  const MassProperties m{displacement_t, Eigen::Vector3d(lcg_m, 0.0, 0.0)};
  return gz_curve(hull, m, heels_rad, env, options).points;
}

}  // namespace floodline::hull
