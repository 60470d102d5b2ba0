// Floating equilibrium and free-trim GZ by Newton's method with the analytic Jacobian.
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
#include <cmath>
#include <sstream>

#include "floodline/hull/equilibrium.hpp"
#include "floodline/hull/error.hpp"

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

constexpr double kPi = 3.14159265358979323846;
constexpr double kMaxAngleStep_rad = 0.15;

struct System {
  const Hull& hull;
  double target_volume_m3;
  Eigen::Vector3d g;  // centre of gravity
  double length_m;
};

struct Evaluation {
  double volume = 0;
  Eigen::Vector3d f = Eigen::Vector3d::Zero();    // f1, f2, f3
  Eigen::Matrix3d jac = Eigen::Matrix3d::Zero();  // columns: d/dc, d/dt, d/dh
  double waterplane_area = 0;
  Eigen::Vector3d waterplane_centroid = Eigen::Vector3d::Zero();
};

Evaluation evaluate(const System& s, double c, double t, double h) {
  const double st = std::sin(t), ct = std::cos(t), sh = std::sin(h), ch = std::cos(h);
  const Eigen::Vector3d n(st, ct * sh, ct * ch);
  const Eigen::Vector3d el(ct, -st * sh, -st * ch);
  const Eigen::Vector3d et(0.0, ch, -sh);
  const Eigen::Vector3d et_h(0.0, -sh, -ch);
  const ImmersedIntegrals in = integrate_immersed(s.hull, n, c);
  const double v = in.volume_m3;
  const Eigen::Vector3d d = in.volume_moment_m4 - v * s.g;
  const Eigen::Vector3d& m = in.waterplane_moment_m3;
  const Eigen::Matrix3d& cap = in.waterplane_second_m4;
  const double a = in.waterplane_area_m2;

  const double dv_dc = a, dv_dt = -el.dot(m), dv_dh = -ct * et.dot(m);
  const Eigen::Vector3d dd_dc = m - dv_dc * s.g;
  const Eigen::Vector3d dd_dt = -(cap * el) - dv_dt * s.g;
  const Eigen::Vector3d dd_dh = -ct * (cap * et) - dv_dh * s.g;

  Evaluation e;
  e.volume = v;
  e.waterplane_area = a;
  if (a > 0) e.waterplane_centroid = m / a;
  e.f << v - s.target_volume_m3, d.dot(el), d.dot(et);
  e.jac << dv_dc, dv_dt, dv_dh,                                                 //
      dd_dc.dot(el), dd_dt.dot(el) - d.dot(n), dd_dh.dot(el) - st * d.dot(et),  //
      dd_dc.dot(et), dd_dt.dot(et), dd_dh.dot(et) + d.dot(et_h);
  return e;
}

// Range of plane offsets over which the immersed volume goes from 0 to the whole hull.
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

// The offset giving the target volume at fixed angles: Newton on c (dV/dc = waterplane area),
// safeguarded by bisection inside the bracket where V goes from 0 to the hull's volume.
double solve_offset(const System& s, double t, double h, double guess, int* evaluations) {
  const Eigen::Vector3d n = attitude_normal(h, t);
  double lo, hi;
  offset_bracket(s.hull, n, &lo, &hi);
  double c = std::isfinite(guess) && guess > lo && guess < hi ? guess : 0.5 * (lo + hi);
  const double tol = 1e-13 * s.target_volume_m3;
  for (int it = 0; it < 200; ++it) {
    const ImmersedIntegrals in = integrate_immersed(s.hull, n, c);
    ++*evaluations;
    const double f = in.volume_m3 - s.target_volume_m3;
    if (std::abs(f) <= tol) return c;
    if (f < 0)
      lo = c;
    else
      hi = c;
    double next = in.waterplane_area_m2 > 0 ? c - f / in.waterplane_area_m2 : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (hi - lo <= 1e-15 * (std::abs(hi) + std::abs(lo) + s.length_m)) return next;
    c = next;
  }
  return c;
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

struct Solution {
  bool ok = false;
  double c = 0, t = 0, h = 0;
  Evaluation eval;
  int iterations = 0;
};

// Newton on (c, t) or (c, t, h) with step limits and backtracking; returns ok = false when it stalls.
Solution newton(const System& s, const EquilibriumOptions& o, double c, double t, double h, bool free_heel) {
  Solution sol;
  const int dim = free_heel ? 3 : 2;
  Evaluation e = evaluate(s, c, t, h);
  for (int it = 0; it < o.max_iterations; ++it) {
    sol.iterations = it + 1;
    if (converged(s, o, e.f, free_heel)) {
      sol = {true, c, t, h, e, it + 1};
      return sol;
    }
    Eigen::Vector3d step = Eigen::Vector3d::Zero();
    if (free_heel) {
      step = e.jac.fullPivLu().solve(-e.f);
    } else {
      const Eigen::Matrix2d j2 = e.jac.topLeftCorner<2, 2>();
      step.head<2>() = j2.fullPivLu().solve(-e.f.head<2>());
    }
    if (!step.allFinite()) break;
    const double angle = std::max(std::abs(step[1]), std::abs(step[2]));
    if (angle > kMaxAngleStep_rad) step *= kMaxAngleStep_rad / angle;
    const double m0 = merit(s, e.f, free_heel);
    bool accepted = false;
    for (double lambda = 1.0; lambda > 1e-4; lambda *= 0.5) {
      const double c1 = c + lambda * step[0], t1 = t + lambda * step[1], h1 = h + lambda * step[2];
      Evaluation e1 = evaluate(s, c1, t1, h1);
      if (merit(s, e1.f, free_heel) < (1.0 - 1e-4 * lambda) * m0 || converged(s, o, e1.f, free_heel)) {
        c = c1;
        t = t1;
        h = h1;
        e = e1;
        accepted = true;
        break;
      }
    }
    (void)dim;
    if (!accepted) break;
  }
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

Solution solve(const System& s, const EquilibriumOptions& o, double c, double t, double h, bool free_heel) {
  Solution sol = newton(s, o, c, t, h, free_heel);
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
double gz_slope(const Evaluation& e, double volume) {
  const Eigen::Matrix3d& j = e.jac;
  const Eigen::Matrix2d a = j.topLeftCorner<2, 2>();
  const Eigen::Vector2d b = j.block<2, 1>(0, 2);
  const Eigen::RowVector2d cr = j.block<1, 2>(2, 0);
  const Eigen::Vector2d dx = a.fullPivLu().solve(-b);
  const double df3 = j(2, 2) + cr.dot(dx);
  return dx.allFinite() ? -df3 / volume : 0.0;
}

System make_system(const Hull& hull, const MassProperties& mass, const Environment& env) {
  env.validate();
  if (!(mass.displacement_t > 0) || !std::isfinite(mass.displacement_t))
    throw InputError("displacement_t", "must be a positive number", "give the displacement in tonnes");
  if (!mass.centre_of_gravity_m.allFinite())
    throw InputError("centre of gravity", "LCG, TCG and VCG must be finite numbers", "give them in metres");
  return {hull, mass.displacement_t / env.water_density_t_per_m3, mass.centre_of_gravity_m,
          hull.particulars().length_m};
}

Equilibrium make_result(const System& s, const Solution& sol) {
  Equilibrium r;
  r.status = sol.ok ? EquilibriumStatus::converged : EquilibriumStatus::no_equilibrium;
  r.iterations = sol.iterations;
  r.attitude = {wrap_angle(sol.h), sol.t, sol.c};
  to_waterplane(r.attitude, s.hull.particulars(), &r.waterplane);
  const HullParticulars& hp = s.hull.particulars();
  const double slope = r.waterplane.trim_m / hp.length_m;
  r.draft_aft_m = r.waterplane.draft_m + slope * hp.x_reference_m;
  r.draft_fwd_m = r.waterplane.draft_m - slope * (hp.length_m - hp.x_reference_m);
  const Eigen::Vector3d n = attitude_normal(sol.h, sol.t);
  const ImmersedIntegrals in = integrate_immersed(s.hull, n, sol.c);
  r.centre_of_buoyancy_m = in.volume_moment_m4 / in.volume_m3;
  r.gm_m = gz_slope(sol.eval, in.volume_m3);
  // Longitudinal: -d(f2)/dt / V at fixed heel with c following = KB + BMl - KG in the trimmed frame.
  const Eigen::Matrix3d& j = sol.eval.jac;
  r.gml_m = j(0, 0) > 0 ? -(j(1, 1) - j(1, 0) * j(0, 1) / j(0, 0)) / in.volume_m3 : 0.0;
  if (!sol.ok) {
    std::ostringstream m;
    m << "no floating position found: residual volume " << sol.eval.f[0] << " m³, lever "
      << sol.eval.f[1] / s.target_volume_m3 << " / " << sol.eval.f[2] / s.target_volume_m3 << " m";
    r.message = m.str();
  }
  return r;
}

}  // namespace

Equilibrium solve_equilibrium(const Hull& hull, const MassProperties& mass, const Environment& env,
                              const EquilibriumOptions& options) {
  options.validate();
  const System s = make_system(hull, mass, env);
  if (s.target_volume_m3 >= hull.total_volume_m3() * (1.0 - 1e-12)) {
    Equilibrium r;
    r.status = EquilibriumStatus::sinks;
    std::ostringstream m;
    m << "displacement " << mass.displacement_t << " t needs " << s.target_volume_m3
      << " m³ of buoyancy; the whole closed hull gives " << hull.total_volume_m3() << " m³";
    r.message = m.str();
    return r;
  }
  int evals = 0;
  const double c0 = solve_offset(s, 0.0, 0.0, std::numeric_limits<double>::quiet_NaN(), &evals);
  Solution sol = solve(s, options, c0, 0.0, 0.0, true);
  Equilibrium best = make_result(s, sol);
  if (best.status != EquilibriumStatus::converged || best.gm_m >= 0.0) return best;

  // Unstable in heel (negative GM, e.g. upright with loll): walk the GZ curve away from it on both sides and
  // take the nearest stable crossing (GZ from negative to positive with increasing heel on that side).
  Equilibrium stable = best;
  double best_distance = std::numeric_limits<double>::infinity();
  for (const double side : {1.0, -1.0}) {
    double c = sol.c, t = sol.t;
    double prev_heel = sol.h, prev_gz = 0.0;
    for (int k = 1; k <= 90; ++k) {
      const double heel = sol.h + side * k * (kPi / 180.0);
      const Solution p = solve(s, options, c, t, heel, false);
      if (!p.ok) break;
      c = p.c;
      t = p.t;
      const double gz = -p.eval.f[2] / p.eval.volume * side;  // towards upright positive
      if (k > 1 && prev_gz < 0.0 && gz >= 0.0) {
        const double guess = prev_heel + (heel - prev_heel) * prev_gz / (prev_gz - gz);
        const Solution q = solve(s, options, p.c, p.t, guess, true);
        const Equilibrium r = make_result(s, q);
        const double distance = std::abs(q.h - sol.h);
        if (r.status == EquilibriumStatus::converged && r.gm_m > 0 && distance < best_distance - 1e-9) {
          stable = r;
          best_distance = distance;
        }
        break;
      }
      prev_heel = heel;
      prev_gz = gz;
    }
  }
  if (stable.gm_m > 0) stable.message = "upright is unstable (GM < 0); the ship lolls to this angle";
  return stable;
}

GzPoint gz_at_heel(const Hull& hull, const MassProperties& mass, double heel_rad, const Environment& env,
                   const EquilibriumOptions& options, const Attitude* guess) {
  options.validate();
  const System s = make_system(hull, mass, env);
  GzPoint p;
  p.heel_rad = heel_rad;
  if (s.target_volume_m3 >= hull.total_volume_m3() * (1.0 - 1e-12)) {
    p.status = EquilibriumStatus::sinks;
    return p;
  }
  const double t = guess ? guess->trim_angle_rad : 0.0;
  int evals = 0;
  // With a guess (the previous point of a curve, its plane turned about the old waterplane centroid) Newton
  // starts from it directly: the volume there is already right to second order in the heel step.
  const double c = guess ? guess->offset_m
                         : solve_offset(s, t, heel_rad, std::numeric_limits<double>::quiet_NaN(), &evals);
  const Solution sol = solve(s, options, c, t, heel_rad, false);
  p.status = sol.ok ? EquilibriumStatus::converged : EquilibriumStatus::no_equilibrium;
  p.gz_m = -sol.eval.f[2] / sol.eval.volume;
  p.attitude = {heel_rad, sol.t, sol.c};
  p.waterplane_defined = to_waterplane(p.attitude, hull.particulars(), &p.waterplane);
  p.waterplane_centroid_m = sol.eval.waterplane_centroid;
  return p;
}

GzCurve gz_curve(const Hull& hull, const MassProperties& mass, const std::vector<double>& heels_rad,
                 const Environment& env, const EquilibriumOptions& options, double from_heel_rad) {
  GzCurve curve;
  curve.status = EquilibriumStatus::converged;
  curve.points.reserve(heels_rad.size());
  const GzPoint* prev = nullptr;
  for (double heel : heels_rad) {
    Attitude guess;
    const bool warm = prev && prev->status == EquilibriumStatus::converged &&
                      prev->waterplane_centroid_m.allFinite() && std::abs(heel - prev->heel_rad) <= 0.2;
    if (warm) {
      guess.heel_rad = heel;
      guess.trim_angle_rad = prev->attitude.trim_angle_rad;
      guess.offset_m = attitude_normal(heel, guess.trim_angle_rad).dot(prev->waterplane_centroid_m);
    }
    GzPoint p = gz_at_heel(hull, mass, heel, env, options, warm ? &guess : nullptr);
    if (p.status != EquilibriumStatus::converged && curve.status == EquilibriumStatus::converged) {
      curve.status = p.status;
      curve.message = std::string("GZ not found at heel ") + std::to_string(heel * 180.0 / kPi) + "°";
    }
    curve.points.push_back(p);
    prev = &curve.points.back();
  }
  // Summary on the side of increasing heel from the equilibrium, over the points sorted by heel.
  std::vector<const GzPoint*> side;
  for (const auto& p : curve.points)
    if (p.heel_rad >= from_heel_rad - 1e-12 && p.status == EquilibriumStatus::converged) side.push_back(&p);
  std::sort(side.begin(), side.end(),
            [](const GzPoint* a, const GzPoint* b) { return a->heel_rad < b->heel_rad; });
  if (side.empty()) return curve;
  curve.gz_max_m = side.front()->gz_m;
  curve.heel_at_gz_max_rad = side.front()->heel_rad;
  double end = side.back()->heel_rad;
  for (std::size_t k = 0; k < side.size(); ++k) {
    if (k > 0 && side[k]->gz_m < 0.0 && side[k - 1]->gz_m >= 0.0 &&
        side[k - 1]->heel_rad > from_heel_rad - 1e-12 && !curve.vanishing_found) {
      const double g0 = side[k - 1]->gz_m, g1 = side[k]->gz_m;
      end = side[k - 1]->heel_rad + (side[k]->heel_rad - side[k - 1]->heel_rad) * g0 / (g0 - g1);
      curve.vanishing_found = true;
    }
    if (curve.vanishing_found) break;
    if (side[k]->gz_m > curve.gz_max_m) {
      curve.gz_max_m = side[k]->gz_m;
      curve.heel_at_gz_max_rad = side[k]->heel_rad;
    }
  }
  curve.vanishing_angle_rad = end;
  curve.range_rad = std::max(0.0, end - from_heel_rad);
  return curve;
}

std::vector<GzPoint> kn_curve(const Hull& hull, double displacement_t, double lcg_m,
                              const std::vector<double>& heels_rad, const Environment& env,
                              const EquilibriumOptions& options) {
  MassProperties m{displacement_t, Eigen::Vector3d(lcg_m, 0.0, 0.0)};
  return gz_curve(hull, m, heels_rad, env, options).points;
}

}  // namespace floodline::hull
