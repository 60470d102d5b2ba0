#include "floodline/compartments/progressive.hpp"

#include <Eigen/Sparse>
#include <Eigen/UmfPackSupport>
#include <algorithm>
#include <cmath>

#include "floodline/hull/error.hpp"
#include "floodline/hull/hydrostatics.hpp"

namespace floodline::compartments {

void FloodingNetwork::validate(std::size_t compartment_count) const {
  const int n = static_cast<int>(rooms.size());
  for (std::size_t r : rooms)
    if (r >= compartment_count)
      throw InputError("flooding network", "room " + std::to_string(r) + " is not a compartment",
                       "name rooms among the ship's compartments");
  for (const FloodOpening& o : openings) {
    const std::string where = "opening '" + o.name + "'";
    if (o.from < -1 || o.from >= n || o.to < -1 || o.to >= n)
      throw InputError(where, "names a room that is not in the network",
                       "give rooms of the network, or the sea (-1)");
    if (o.from == o.to)
      throw InputError(where, o.from < 0 ? "joins the sea to the sea" : "joins a room to itself",
                       "give two different sides");
    if (!(o.area_m2 >= 0.0) || !std::isfinite(o.area_m2))
      throw InputError(where, "area must be a non-negative number", "give the opening's area in m²");
    if (!(o.discharge_coefficient > 0.0 && o.discharge_coefficient <= 1.0))
      throw InputError(where, "discharge coefficient outside (0, 1]", "typical values are 0.6 to 0.8");
    if (!(o.z_top_m >= o.z_bottom_m) || !std::isfinite(o.z_bottom_m) || !std::isfinite(o.z_top_m))
      throw InputError(where, "its top lies below its bottom", "give z_bottom_m <= z_top_m");
  }
}

void FixedShipFloodingOptions::validate() const {
  if (!(dt_s > 0.0) || !(duration_s >= 0.0) || !std::isfinite(dt_s) || !std::isfinite(duration_s))
    throw InputError("flooding time", "the step must be positive and the duration non-negative",
                     "give --dt > 0 and --time >= 0");
  if (!(linear_head_m > 0.0))
    throw InputError("linear_head_m", "must be positive", "keep the default 1e-6 m");
  if (record_every < 1) throw InputError("record_every", "must be at least 1", "give 1 or more");
}

namespace {

// √x, linear below ε so that its slope stays finite (continuous at ε).
struct Root {
  double value, slope;
};
Root regular_root(double x, double eps) {
  if (x <= 0.0) return {0.0, 0.0};
  if (x < eps) return {x / std::sqrt(eps), 1.0 / std::sqrt(eps)};
  const double r = std::sqrt(x);
  return {r, 0.5 / r};
}

}  // namespace

OpeningFlow opening_flow(const FloodOpening& o, double h_from, double h_to, double g, double eps) {
  OpeningFlow out;
  if (o.area_m2 <= 0.0) return out;
  const bool forward = h_from >= h_to;
  const double hu = forward ? h_from : h_to, hd = forward ? h_to : h_from;
  const double a = o.z_bottom_m, b = o.z_top_m;
  const double k = o.discharge_coefficient * std::sqrt(2.0 * g);
  double f = 0.0, df_du = 0.0, df_dd = 0.0;
  if (b - a <= 1e-9) {  // a small opening: the head over its height
    if (hu > a) {
      const Root r = regular_root(hu - std::max(a, hd), eps);
      f = o.area_m2 * r.value;
      df_du = o.area_m2 * r.slope;
      df_dd = hd > a ? -o.area_m2 * r.slope : 0.0;
    }
  } else {
    const double w = o.area_m2 / (b - a);
    // Under the downstream level: the full head difference over the submerged height.
    const double l1 = std::clamp(std::min(b, hd) - a, 0.0, b - a);
    if (l1 > 0.0) {
      const Root r = regular_root(hu - hd, eps);
      f += w * l1 * r.value;
      df_du += w * l1 * r.slope;
      df_dd -= w * l1 * r.slope;
    }
    // Between the downstream and upstream levels: the local head hu − z (free outflow), exactly integrated.
    const double lo = std::max(a, hd), hi = std::min(b, hu);
    if (hi > lo) {
      const double top = hu - lo, bottom = hu - hi;  // heads at the ends
      f += w * (2.0 / 3.0) * (top * std::sqrt(top) - bottom * std::sqrt(bottom));
      df_du += w * (std::sqrt(top) - std::sqrt(bottom));
      // d/dhd through lo = hd (when hd > a) is −w√top, cancelled by the submerged part's growth w·r(hu − hd).
    }
  }
  const double sign = forward ? 1.0 : -1.0;
  out.q_m3_per_s = sign * k * f;
  out.dq_dh_from = k * (forward ? df_du : df_dd);
  out.dq_dh_to = k * (forward ? df_dd : df_du);
  return out;
}

namespace {

// A room's water volume against level, tabulated once: W(h) = μ·(volume below h) and its slope μ·(waterplane
// area) at kNodes + 1 levels from floor to top, interpolated by cubic Hermite (exact for prismatic rooms; for
// others the error is O(Δh⁴) between exact nodes). Levels then cost no kernel calls inside Newton.
constexpr int kNodes = 256;

struct Room {
  double mu = 0.0, z_min = 0.0, z_max = 0.0, full_m3 = 0.0, area_ref_m2 = 0.0;
  std::vector<double> w, dw;  // at z_min + k·(z_max − z_min)/kNodes

  double step() const { return (z_max - z_min) / kNodes; }
  // W and dW/dh at h inside [z_min, z_max].
  void at(double h, double* value, double* slope) const {
    const double d = step();
    int k = std::clamp(static_cast<int>((h - z_min) / d), 0, kNodes - 1);
    const double t = (h - (z_min + k * d)) / d;
    const double t2 = t * t, t3 = t2 * t;
    const double h00 = 2 * t3 - 3 * t2 + 1, h10 = t3 - 2 * t2 + t, h01 = -2 * t3 + 3 * t2, h11 = t3 - t2;
    *value = h00 * w[k] + h10 * d * dw[k] + h01 * w[k + 1] + h11 * d * dw[k + 1];
    const double g00 = (6 * t2 - 6 * t) / d, g10 = 3 * t2 - 4 * t + 1, g01 = (-6 * t2 + 6 * t) / d,
                 g11 = 3 * t2 - 2 * t;
    *slope = g00 * w[k] + g10 * dw[k] + g01 * w[k + 1] + g11 * dw[k + 1];
  }
};

Room make_room(const Compartment& c, double mu) {
  Room r;
  r.mu = mu;
  r.z_min = c.bounds.z_m[0];
  r.z_max = c.bounds.z_m[1];
  r.full_m3 = mu * c.volume_m3;
  r.area_ref_m2 = c.volume_m3 / std::max(1e-9, r.z_max - r.z_min);
  const Eigen::Vector3d up(0, 0, 1);
  for (int k = 0; k <= kNodes; ++k) {
    // The end nodes sit on the floor and the top, where a horizontal face makes the waterplane ambiguous:
    // their slope is taken just inside.
    const double inset = k == 0 ? 1e-7 * r.step() : k == kNodes ? -1e-7 * r.step() : 0.0;
    const double h = r.z_min + k * r.step() + inset;
    const hull::ImmersedIntegrals in = hull::integrate_immersed(c.geometry, up, h);
    r.w.push_back(k == 0 ? 0.0 : k == kNodes ? r.full_m3 : mu * in.volume_m3);
    r.dw.push_back(mu * in.waterplane_area_m2);
  }
  return r;
}

// Level of water W in a room (and dh/dW): inside the room by safeguarded Newton on the table; above the top a
// stiff reservoir (area 1e-6 of the mean waterplane), below the floor a continuation at the mean area.
struct Level {
  double h, dh_dw;
};
Level level_of(const Room& r, double w, double guess) {
  if (r.mu <= 0.0 || r.full_m3 <= 0.0) return {r.z_min, 0.0};
  const double a_min = 1e-6 * r.mu * r.area_ref_m2;
  if (w >= r.full_m3) {
    const double a = 1e-6 * r.area_ref_m2;
    return {r.z_max + (w - r.full_m3) / a, 1.0 / a};
  }
  if (w <= 0.0) return {r.z_min + w / (r.mu * r.area_ref_m2), 1.0 / (r.mu * r.area_ref_m2)};
  // The bracketing interval by bisection on the tabulated volumes, then Newton inside it.
  const auto it = std::upper_bound(r.w.begin(), r.w.end(), w);
  const int k = std::clamp(static_cast<int>(it - r.w.begin()) - 1, 0, kNodes - 1);
  double lo = r.z_min + k * r.step(), hi = lo + r.step();
  double h = std::clamp(guess, lo, hi);
  double v = 0.0, slope = 0.0;
  for (int n = 0; n < 60; ++n) {
    r.at(h, &v, &slope);
    const double f = v - w;
    if (std::abs(f) <= 1e-14 * std::max(1.0, r.full_m3) || hi - lo < 1e-14) break;
    if (f > 0)
      hi = h;
    else
      lo = h;
    double next = slope > 0 ? h - f / slope : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    h = next;
  }
  return {h, 1.0 / std::max(slope, a_min)};
}

}  // namespace

FloodingHistory flood_fixed_ship(const std::vector<Compartment>& compartments, const FloodingNetwork& net,
                                 const FixedShipFloodingOptions& opt, const std::vector<double>& initial) {
  net.validate(compartments.size());
  opt.validate();
  const std::size_t n = net.rooms.size();
  if (!initial.empty() && initial.size() != n)
    throw InputError("initial water", "expected one value per room", "give " + std::to_string(n) + " values");
  std::vector<Room> rooms;
  rooms.reserve(n);
  for (std::size_t i : net.rooms)
    rooms.push_back(make_room(compartments[i], compartments[i].permeability.at(opt.draught)));
  Eigen::VectorXd w = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(n));
  for (std::size_t i = 0; i < initial.size(); ++i) w[static_cast<Eigen::Index>(i)] = initial[i];
  std::vector<Level> lv(n);
  for (std::size_t i = 0; i < n; ++i)
    lv[i] = level_of(rooms[i], w[static_cast<Eigen::Index>(i)], rooms[i].z_min);

  // The Jacobian's pattern: the diagonal and, per opening between rooms, the four couplings.
  std::vector<Eigen::Triplet<double>> pattern;
  for (std::size_t i = 0; i < n; ++i) pattern.emplace_back(static_cast<int>(i), static_cast<int>(i), 0.0);
  for (const auto& o : net.openings)
    if (o.from >= 0 && o.to >= 0) {
      pattern.emplace_back(o.from, o.to, 0.0);
      pattern.emplace_back(o.to, o.from, 0.0);
    }
  Eigen::SparseMatrix<double> jac(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
  jac.setFromTriplets(pattern.begin(), pattern.end());
  jac.makeCompressed();
  Eigen::UmfPackLU<Eigen::SparseMatrix<double>> lu;
  if (n > 0) lu.analyzePattern(jac);

  FloodingHistory hist;
  auto flows = [&](const std::vector<Level>& l, std::vector<OpeningFlow>* out) {
    out->resize(net.openings.size());
    for (std::size_t k = 0; k < net.openings.size(); ++k) {
      const auto& o = net.openings[k];
      const double hf = o.from < 0 ? opt.sea_level_m : l[static_cast<std::size_t>(o.from)].h;
      const double ht = o.to < 0 ? opt.sea_level_m : l[static_cast<std::size_t>(o.to)].h;
      (*out)[k] = opening_flow(o, hf, ht, opt.gravity_m_per_s2, opt.linear_head_m);
    }
  };
  auto record = [&](double t, const std::vector<OpeningFlow>& q) {
    FloodingState s;
    s.time_s = t;
    for (std::size_t i = 0; i < n; ++i) {
      s.water_m3.push_back(w[static_cast<Eigen::Index>(i)]);
      s.level_m.push_back(lv[i].h);
    }
    for (const auto& f : q) s.flow_m3_per_s.push_back(f.q_m3_per_s);
    hist.states.push_back(std::move(s));
  };
  std::vector<OpeningFlow> q;
  flows(lv, &q);
  record(0.0, q);
  const int steps = static_cast<int>(std::ceil(opt.duration_s / opt.dt_s - 1e-9));
  Eigen::VectorXd r(static_cast<Eigen::Index>(n)), dw(static_cast<Eigen::Index>(n));
  for (int step = 1; step <= steps; ++step) {
    const double dt = std::min(opt.dt_s, opt.duration_s - (step - 1) * opt.dt_s);
    const Eigen::VectorXd w_old = w;
    bool done = n == 0;
    for (int it = 0; it < opt.max_newton_iterations && !done; ++it) {
      ++hist.newton_iterations;
      // R = W − W_old + dt·(outflow − inflow); J = I + dt·∂(outflow − inflow)/∂W.
      r = w - w_old;
      std::vector<Eigen::Triplet<double>> t = pattern;
      for (std::size_t i = 0; i < n; ++i) t.emplace_back(static_cast<int>(i), static_cast<int>(i), 1.0);
      for (std::size_t k = 0; k < net.openings.size(); ++k) {
        const auto& o = net.openings[k];
        const double dq_from =
            o.from >= 0 ? q[k].dq_dh_from * lv[static_cast<std::size_t>(o.from)].dh_dw : 0.0;
        const double dq_to = o.to >= 0 ? q[k].dq_dh_to * lv[static_cast<std::size_t>(o.to)].dh_dw : 0.0;
        if (o.from >= 0) {
          r[o.from] += dt * q[k].q_m3_per_s;
          t.emplace_back(o.from, o.from, dt * dq_from);
          if (o.to >= 0) t.emplace_back(o.from, o.to, dt * dq_to);
        }
        if (o.to >= 0) {
          r[o.to] -= dt * q[k].q_m3_per_s;
          t.emplace_back(o.to, o.to, -dt * dq_to);
          if (o.from >= 0) t.emplace_back(o.to, o.from, -dt * dq_from);
        }
      }
      if (r.lpNorm<Eigen::Infinity>() <= opt.newton_tolerance_m3) {
        done = true;
        break;
      }
      jac.setFromTriplets(t.begin(), t.end());
      lu.factorize(jac);
      if (lu.info() != Eigen::Success) break;
      const Eigen::VectorXd rhs = -r;
      dw = lu.solve(rhs);
      // Backtrack until the residual falls (the flow law is only piecewise smooth).
      const double r0 = r.lpNorm<Eigen::Infinity>();
      double lambda = 1.0;
      for (int ls = 0; ls < 30; ++ls) {
        const Eigen::VectorXd trial = w + lambda * dw;
        std::vector<Level> lt(n);
        for (std::size_t i = 0; i < n; ++i)
          lt[i] = level_of(rooms[i], trial[static_cast<Eigen::Index>(i)], lv[i].h);
        std::vector<OpeningFlow> qt;
        flows(lt, &qt);
        Eigen::VectorXd rt = trial - w_old;
        for (std::size_t k = 0; k < net.openings.size(); ++k) {
          const auto& o = net.openings[k];
          if (o.from >= 0) rt[o.from] += dt * qt[k].q_m3_per_s;
          if (o.to >= 0) rt[o.to] -= dt * qt[k].q_m3_per_s;
        }
        if (rt.lpNorm<Eigen::Infinity>() < r0 || ls == 29) {
          w = trial;
          lv = lt;
          q = qt;
          if (rt.lpNorm<Eigen::Infinity>() <= opt.newton_tolerance_m3) done = true;
          break;
        }
        lambda *= 0.5;
      }
    }
    if (!done) {
      hist.converged = false;
      hist.message = "Newton did not converge at t = " + std::to_string(step * opt.dt_s) + " s";
    }
    flows(lv, &q);
    for (std::size_t k = 0; k < net.openings.size(); ++k) {
      const auto& o = net.openings[k];
      if (o.from < 0) hist.sea_inflow_m3 += dt * q[k].q_m3_per_s;
      if (o.to < 0) hist.sea_inflow_m3 -= dt * q[k].q_m3_per_s;
    }
    if (step % opt.record_every == 0 || step == steps) record(step * opt.dt_s, q);
    if (!hist.converged) break;
  }
  return hist;
}

}  // namespace floodline::compartments
