// Flooding in time: the network of rooms and openings (Bernoulli flows, partly submerged openings integrated
// over their height, doors, trapped air), its implicit steps by a sparse Newton (UMFPACK), and the ship free
// to float between steps with its stages. Why one file of ~850 lines: the fixed-ship run and the floating run
// share the private Room and Level solvers, opening_flow with its Jacobian and the Stepper (the implicit
// step); splitting them would put those in a header for two users. The next split, when either grows, is
// stepper.cpp (Room, Level, opening_flow, Stepper) beside the two runs.
#include "floodline/compartments/progressive.hpp"

#include <Eigen/Sparse>
#include <Eigen/UmfPackSupport>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

#include "floodline/base/error.hpp"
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
    if (!std::isfinite(o.x_m) || !std::isfinite(o.y_m))
      throw InputError(where, "its position must be finite", "give x_m and y_m in ship axes");
    if (o.kind == FloodOpeningKind::door && !(o.collapse_head_m > 0.0 && std::isfinite(o.collapse_head_m)))
      throw InputError(where, "a door needs a positive collapse head",
                       "give collapse_head_m, the head difference in m of sea water at which it gives way");
  }
  std::vector<std::size_t> seen = rooms;
  seen.insert(seen.end(), open_to_sea.begin(), open_to_sea.end());
  std::sort(seen.begin(), seen.end());
  for (std::size_t k = 1; k < seen.size(); ++k)
    if (seen[k] == seen[k - 1])
      throw InputError("flooding network", "compartment " + std::to_string(seen[k]) + " is named twice",
                       "list each compartment once, as a room or as open to the sea");
  for (std::size_t r : unvented)
    if (std::find(rooms.begin(), rooms.end(), r) == rooms.end())
      throw InputError("flooding network", "unvented compartment " + std::to_string(r) + " is not a room",
                       "name rooms of the network");
  for (std::size_t r : open_to_sea)
    if (r >= compartment_count)
      throw InputError("flooding network", "open room " + std::to_string(r) + " is not a compartment",
                       "name compartments of the ship");
}

const char* to_string(FloodOpeningKind k) {
  switch (k) {
    case FloodOpeningKind::open:
      return "open";
    case FloodOpeningKind::door:
      return "door";
    case FloodOpeningKind::cross_flooding:
      return "cross_flooding";
  }
  return "unknown";
}

const char* to_string(ProgressiveStatus s) {
  switch (s) {
    case ProgressiveStatus::settled:
      return "settled";
    case ProgressiveStatus::flooding:
      return "flooding";
    case ProgressiveStatus::sinks:
      return "sinks";
    case ProgressiveStatus::capsizes:
      return "capsizes";
    case ProgressiveStatus::not_converged:
      return "not_converged";
  }
  return "unknown";
}

void FixedShipFloodingOptions::validate() const {
  if (!(dt_s > 0.0) || !(duration_s >= 0.0) || !std::isfinite(dt_s) || !std::isfinite(duration_s))
    throw InputError("flooding time", "the step must be positive and the duration non-negative",
                     "give a time step > 0 and a duration >= 0");
  if (!(linear_head_m > 0.0))
    throw InputError("linear_head_m", "must be positive", "keep the default 1e-6 m");
  if (record_every < 1) throw InputError("record_every", "must be at least 1", "give 1 or more");
  if (air.compressible && !(air.atmospheric_pressure_kpa > 0.0 && air.water_density_t_per_m3 > 0.0))
    throw InputError("air model", "pressure and density must be positive", "keep 101.325 kPa and 1.025 t/m³");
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
  out.dq_dh_from = sign * k * (forward ? df_du : df_dd);
  out.dq_dh_to = sign * k * (forward ? df_dd : df_du);
  return out;
}

namespace {

// A room's water volume against level, tabulated once for the upright ship: W(h) = μ·(volume below h) and its
// slope μ·(waterplane area) at kNodes + 1 levels from floor to top, interpolated by cubic Hermite (exact for
// prismatic rooms; for others the error is O(Δh⁴) between exact nodes). Levels then cost no kernel calls
// inside Newton. A floating ship's rooms skip the table: their levels lie square to a moving normal.
constexpr int kNodes = 256;
constexpr double kReservoir = 1e-4;  // a full room's reservoir area, relative to its mean waterplane

struct Room {
  const Compartment* compartment = nullptr;
  double mu = 0.0, z_min = 0.0, z_max = 0.0, full_m3 = 0.0, area_ref_m2 = 0.0;
  std::vector<double> w, dw;  // at z_min + k·(z_max − z_min)/kNodes (tabulated rooms only)
  // The current frame: the upward normal and the room's lowest and highest points along it.
  bool upright = true;
  Eigen::Vector3d normal{0.0, 0.0, 1.0};
  double bottom = 0.0, top = 0.0;

  double step() const { return (z_max - z_min) / kNodes; }
  // W and dW/dh at h inside [z_min, z_max] (the table).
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

  void set_frame(const Eigen::Vector3d& n, bool is_upright) {
    upright = is_upright && !w.empty();
    normal = n;
    if (upright) {
      bottom = z_min;
      top = z_max;
      return;
    }
    bottom = std::numeric_limits<double>::infinity();
    top = -bottom;
    for (const Eigen::Vector3d& v : compartment->geometry.mesh().vertices) {
      bottom = std::min(bottom, n.dot(v));
      top = std::max(top, n.dot(v));
    }
  }
};

Room make_room(const Compartment& c, double mu, bool tabulate) {
  Room r;
  r.compartment = &c;
  r.mu = mu;
  r.z_min = c.bounds.z_m[0];
  r.z_max = c.bounds.z_m[1];
  r.full_m3 = mu * c.volume_m3;
  r.area_ref_m2 = c.volume_m3 / std::max(1e-9, r.z_max - r.z_min);
  r.bottom = r.z_min;
  r.top = r.z_max;
  if (!tabulate) return r;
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

// Level of water W in a room (and dh/dW), along the room's normal: inside the room by safeguarded Newton on
// the table (upright) or on the exact geometry (any other normal); above the top a stiff reservoir (area
// kReservoir of the mean waterplane), below the floor a continuation at the mean area. The reservoir's water
// beyond the room's capacity (at most kReservoir × its plan area × the head above its top) is pressure, not
// mass: the floating body counts the room as full. Its area keeps the level's rounding (W's rounding over
// the area) far below the head that would carry settled_flow through an opening.
struct Level {
  double h = 0.0, dh_dw = 0.0;
  // The level the flows see: h, plus the trapped air's gauge head in an unvented room (AirModel).
  double head = h, dhead_dw = dh_dw;
};
Level level_of(const Room& r, double w, double guess) {
  if (r.mu <= 0.0 || r.full_m3 <= 0.0) return {r.bottom, 0.0};
  const double a_min = 1e-6 * r.mu * r.area_ref_m2;
  if (w >= r.full_m3) {
    const double a = kReservoir * r.area_ref_m2;
    return {r.top + (w - r.full_m3) / a, 1.0 / a};
  }
  if (w <= 0.0) return {r.bottom + w / (r.mu * r.area_ref_m2), 1.0 / (r.mu * r.area_ref_m2)};
  if (!r.upright) {
    const hull::Hull& g = r.compartment->geometry;
    const double h = hull::offset_for_volume(g, r.normal, w / r.mu, std::clamp(guess, r.bottom, r.top));
    const double area = r.mu * hull::integrate_immersed(g, r.normal, h).waterplane_area_m2;
    return {h, 1.0 / std::max(area, a_min)};
  }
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

// The implicit step of the network in one frame (the sea's normal and level held during the step).
class Stepper {
 public:
  Stepper(const std::vector<Compartment>& cs, const FloodingNetwork& net, Draught draught, bool tabulate,
          double g, double eps, double tolerance, int max_iterations)
      : net_(net), g_(g), eps_(eps), tol_(tolerance), max_it_(max_iterations) {
    n_ = net.rooms.size();
    unvented_.assign(n_, false);
    double capacity = 0.0;
    for (std::size_t i : net.rooms) {
      rooms_.push_back(make_room(cs[i], cs[i].permeability.at(draught), tabulate));
      capacity = std::max(capacity, rooms_.back().full_m3);
    }
    // Levels on the exact geometry are solved to 1e-13 of the room's volume: the tolerance cannot be finer.
    if (!tabulate) tol_ = std::max(tol_, 1e-12 * capacity);
    open_.resize(net.openings.size());
    for (std::size_t k = 0; k < net.openings.size(); ++k)
      open_[k] = net.openings[k].kind != FloodOpeningKind::door;
    frame_ = net.openings;
    // The Jacobian's pattern: the diagonal and, per opening between rooms, the four couplings.
    for (std::size_t i = 0; i < n_; ++i) pattern_.emplace_back(static_cast<int>(i), static_cast<int>(i), 0.0);
    for (const auto& o : net.openings)
      if (o.from >= 0 && o.to >= 0) {
        pattern_.emplace_back(o.from, o.to, 0.0);
        pattern_.emplace_back(o.to, o.from, 0.0);
      }
    jac_.resize(static_cast<Eigen::Index>(n_), static_cast<Eigen::Index>(n_));
    jac_.setFromTriplets(pattern_.begin(), pattern_.end());
    jac_.makeCompressed();
    if (n_ > 0) lu_.analyzePattern(jac_);
    set_frame(Eigen::Vector3d(0, 0, 1), 0.0, true);
  }

  std::size_t size() const { return n_; }

  // Air compressibility: the air above each unvented room's water `w` is at atmospheric pressure now.
  void trap_air(const AirModel& air, const Eigen::VectorXd& w) {
    if (!air.compressible) return;
    air_head_m_ = air.atmospheric_pressure_kpa / (air.water_density_t_per_m3 * g_);  // p_a/(ρg)
    air0_.assign(n_, 0.0);
    for (std::size_t i = 0; i < n_; ++i) {
      unvented_[i] =
          std::find(net_.unvented.begin(), net_.unvented.end(), net_.rooms[i]) != net_.unvented.end();
      air0_[i] = std::max(0.0, rooms_[i].full_m3 - w[static_cast<Eigen::Index>(i)]);
    }
  }
  const Room& room(std::size_t i) const { return rooms_[i]; }
  bool is_open(std::size_t k) const { return open_[k]; }
  double sea_level() const { return sea_; }
  const FloodOpening& in_frame(std::size_t k) const { return frame_[k]; }

  // The sea's normal (ship axes) and level n·p; the rooms' extents and the openings' heights follow.
  void set_frame(const Eigen::Vector3d& n, double sea_level, bool upright) {
    sea_ = sea_level;
    for (Room& r : rooms_) r.set_frame(n, upright);
    for (std::size_t k = 0; k < frame_.size(); ++k) {
      const FloodOpening& o = net_.openings[k];
      double a = o.z_bottom_m, b = o.z_top_m;
      if (!upright) {
        a = n.dot(Eigen::Vector3d(o.x_m, o.y_m, o.z_bottom_m));
        b = n.dot(Eigen::Vector3d(o.x_m, o.y_m, o.z_top_m));
        if (b < a) std::swap(a, b);
      }
      frame_[k].z_bottom_m = a;
      frame_[k].z_top_m = b;
      frame_[k].area_m2 = open_[k] ? o.area_m2 : 0.0;
    }
  }

  void levels(const Eigen::VectorXd& w, const std::vector<Level>& guess, std::vector<Level>* out) const {
    out->resize(n_);
    for (std::size_t i = 0; i < n_; ++i) {
      const double wi = w[static_cast<Eigen::Index>(i)];
      Level l = level_of(rooms_[i], wi, guess.empty() ? rooms_[i].bottom : guess[i].h);
      if (unvented_[i] && air0_[i] > 0.0) {
        // Boyle: p/p_a = V_air0/V_air, V_air = μV − W (kept above 1e-6 of the start, where the head is huge).
        const double v = std::max(rooms_[i].full_m3 - wi, 1e-6 * air0_[i]);
        l.head = l.h + air_head_m_ * (air0_[i] / v - 1.0);
        l.dhead_dw = l.dh_dw + air_head_m_ * air0_[i] / (v * v);
      }
      (*out)[i] = l;
    }
  }

  void flows(const std::vector<Level>& l, std::vector<OpeningFlow>* out) const {
    out->resize(frame_.size());
    for (std::size_t k = 0; k < frame_.size(); ++k) {
      const auto& o = frame_[k];
      const double hf = o.from < 0 ? sea_ : l[static_cast<std::size_t>(o.from)].head;
      const double ht = o.to < 0 ? sea_ : l[static_cast<std::size_t>(o.to)].head;
      (*out)[k] = opening_flow(o, hf, ht, g_, eps_);
    }
  }

  // One backward-Euler step of dt from w_old, Newton starting from *w (its levels *lv, flows *q); on return
  // they hold the new state. False when Newton did not meet its tolerance.
  bool step(const Eigen::VectorXd& w_old, double dt, Eigen::VectorXd* w, std::vector<Level>* lv,
            std::vector<OpeningFlow>* q, int* iterations) {
    levels(*w, *lv, lv);
    flows(*lv, q);
    if (n_ == 0) return true;
    // Scratch vectors are members: after the first step they are reused without allocating.
    Eigen::VectorXd& r = r_;
    for (int it = 0; it < max_it_; ++it) {
      ++*iterations;
      // R = W − W_old + dt·(outflow − inflow); J = I + dt·∂(outflow − inflow)/∂W.
      residual(*w, w_old, *q, dt, &r);
      if (r.lpNorm<Eigen::Infinity>() <= tol_) {
        balance(r, w);
        return true;
      }
      triplets_.assign(pattern_.begin(), pattern_.end());
      for (std::size_t i = 0; i < n_; ++i)
        triplets_.emplace_back(static_cast<int>(i), static_cast<int>(i), 1.0);
      for (std::size_t k = 0; k < frame_.size(); ++k) {
        const auto& o = frame_[k];
        const double dq_from =
            o.from >= 0 ? (*q)[k].dq_dh_from * (*lv)[static_cast<std::size_t>(o.from)].dhead_dw : 0.0;
        const double dq_to =
            o.to >= 0 ? (*q)[k].dq_dh_to * (*lv)[static_cast<std::size_t>(o.to)].dhead_dw : 0.0;
        if (o.from >= 0) {
          triplets_.emplace_back(o.from, o.from, dt * dq_from);
          if (o.to >= 0) triplets_.emplace_back(o.from, o.to, dt * dq_to);
        }
        if (o.to >= 0) {
          triplets_.emplace_back(o.to, o.to, -dt * dq_to);
          if (o.from >= 0) triplets_.emplace_back(o.to, o.from, -dt * dq_from);
        }
      }
      jac_.setFromTriplets(triplets_.begin(), triplets_.end());
      lu_.factorize(jac_);
      if (lu_.info() != Eigen::Success) return false;
      rhs_ = -r;
      dw_ = lu_.solve(rhs_);
      // A full room is a stiff reservoir (its level moves 1e4 times faster than an open room's): there the
      // residual bottoms out at the rounding of W times the Jacobian. A step at the rounding of W has
      // converged.
      if (dw_.lpNorm<Eigen::Infinity>() <=
          8.0 * std::numeric_limits<double>::epsilon() * std::max(1.0, w->lpNorm<Eigen::Infinity>())) {
        balance(r, w);
        return true;
      }
      // Backtrack until the residual falls (the flow law is only piecewise smooth).
      const double r0 = r.lpNorm<Eigen::Infinity>();
      double lambda = 1.0;
      for (int ls = 0; ls < 30; ++ls) {
        trial_ = *w + lambda * dw_;
        levels(trial_, *lv, &lt_);
        flows(lt_, &qt_);
        residual(trial_, w_old, qt_, dt, &rt_);
        if (rt_.lpNorm<Eigen::Infinity>() < r0 || ls == 29) {
          std::swap(*w, trial_);
          std::swap(*lv, lt_);
          std::swap(*q, qt_);
          if (rt_.lpNorm<Eigen::Infinity>() <= tol_) {
            balance(rt_, w);
            return true;
          }
          break;
        }
        lambda *= 0.5;
      }
    }
    return false;
  }

  // Doors that give way at the levels `l`: opened from the next step on, each reported.
  void collapse_doors(const std::vector<Level>& l, double time_s, std::vector<FloodingEvent>* events) {
    for (std::size_t k = 0; k < frame_.size(); ++k) {
      const auto& o = frame_[k];
      if (open_[k]) continue;
      const double hf = o.from < 0 ? sea_ : l[static_cast<std::size_t>(o.from)].head;
      const double ht = o.to < 0 ? sea_ : l[static_cast<std::size_t>(o.to)].head;
      // The pressure heads on its two faces at its lower edge.
      const double head = std::abs(std::max(hf, o.z_bottom_m) - std::max(ht, o.z_bottom_m));
      if (head >= net_.openings[k].collapse_head_m) {
        open_[k] = true;
        frame_[k].area_m2 = net_.openings[k].area_m2;
        std::ostringstream what;
        what << "door gives way at a head of " << head << " m";
        events->push_back({time_s, o.name, what.str()});
      }
    }
  }

 private:
  // At convergence the water of every room that is not full is set from the converged flows themselves (a
  // change within the tolerance), so that what enters and leaves balances to rounding whatever the
  // tolerance. A full room keeps its Newton value: there a change of W is a large change of level.
  void balance(const Eigen::VectorXd& r, Eigen::VectorXd* w) const {
    for (std::size_t i = 0; i < n_; ++i) {
      const auto k = static_cast<Eigen::Index>(i);
      if ((*w)[k] - r[k] < rooms_[i].full_m3) (*w)[k] -= r[k];
    }
  }

  void residual(const Eigen::VectorXd& w, const Eigen::VectorXd& w_old, const std::vector<OpeningFlow>& q,
                double dt, Eigen::VectorXd* r) const {
    *r = w - w_old;
    for (std::size_t k = 0; k < frame_.size(); ++k) {
      const auto& o = frame_[k];
      if (o.from >= 0) (*r)[o.from] += dt * q[k].q_m3_per_s;
      if (o.to >= 0) (*r)[o.to] -= dt * q[k].q_m3_per_s;
    }
  }

  const FloodingNetwork& net_;
  double g_, eps_, tol_;
  int max_it_;
  std::size_t n_ = 0;
  std::vector<Room> rooms_;
  std::vector<bool> unvented_;
  std::vector<double> air0_;  // each unvented room's air volume at atmospheric pressure (m³)
  double air_head_m_ = 0.0;
  std::vector<bool> open_;
  std::vector<FloodOpening> frame_;  // the openings with their heights along the current normal
  double sea_ = 0.0;
  std::vector<Eigen::Triplet<double>> pattern_, triplets_;
  Eigen::VectorXd r_, rhs_, dw_, trial_, rt_;  // scratch of step()
  std::vector<Level> lt_;
  std::vector<OpeningFlow> qt_;
  Eigen::SparseMatrix<double> jac_;
  Eigen::UmfPackLU<Eigen::SparseMatrix<double>> lu_;
};

std::string seconds(double t) {  // a time as people write it: 2.3, not 2.300000
  std::ostringstream s;
  s << t;
  return s.str();
}

double sea_inflow(const FloodingNetwork& net, const std::vector<OpeningFlow>& q, double dt) {
  double in = 0.0;
  for (std::size_t k = 0; k < net.openings.size(); ++k) {
    if (net.openings[k].from < 0) in += dt * q[k].q_m3_per_s;
    if (net.openings[k].to < 0) in -= dt * q[k].q_m3_per_s;
  }
  return in;
}

FloodingState make_state(double t, const Eigen::VectorXd& w, const std::vector<Level>& lv,
                         const std::vector<OpeningFlow>& q) {
  FloodingState s;
  s.time_s = t;
  for (Eigen::Index i = 0; i < w.size(); ++i) {
    s.water_m3.push_back(w[i]);
    s.level_m.push_back(lv[static_cast<std::size_t>(i)].h);
  }
  for (const auto& f : q) s.flow_m3_per_s.push_back(f.q_m3_per_s);
  return s;
}

// A room flooded through openings must start empty (a breached tank loses its liquid first).
void check_rooms_hold_no_liquid(const std::vector<Compartment>& cs, const LoadingCondition& lc,
                                const DamageCase& damage, const FloodingNetwork& net) {
  for (std::size_t i : net.rooms) {
    const bool breached =
        std::find(damage.compartments.begin(), damage.compartments.end(), i) != damage.compartments.end();
    for (const TankFill& f : lc.tanks)
      if (f.tank == i && f.volume_m3 > 0 && !breached)
        throw InputError(
            "flooding network", "room '" + cs[i].name + "' holds liquid in load case '" + lc.name + "'",
            "a room flooded through openings must be empty; leave it out of the openings or empty it");
  }
}

// The time of the first state after the last one in which a cross-flooding duct still carried water (t = 0
// if none ever did) — of a settled run, whose last state carries no flow.
double equalisation_time_s(const std::vector<FloodingState>& all, const FloodingNetwork& net,
                           double settled_flow) {
  std::size_t after = 0;
  for (std::size_t k = 0; k < all.size(); ++k)
    for (std::size_t o = 0; o < net.openings.size(); ++o)
      if (net.openings[o].kind == FloodOpeningKind::cross_flooding &&
          std::abs(all[k].flow_m3_per_s[o]) > settled_flow)
        after = k + 1;
  return all[after].time_s;
}

// The states shown as stages, by index into `all`, with their labels: t = 0 when the breached rooms flood at
// once (before progressive or cross-flooding), the first states holding the given fractions of the final
// water, the largest heel, then the final state; none for a run that did not converge.
std::vector<std::pair<std::size_t, std::string>> stage_picks(const std::vector<FloodingState>& all,
                                                             const FloodingNetwork& net,
                                                             const ProgressiveFloodingOptions& opt,
                                                             ProgressiveStatus status) {
  std::vector<double> held(all.size());  // the network's water per state
  for (std::size_t k = 0; k < all.size(); ++k)
    held[k] = std::accumulate(all[k].water_m3.begin(), all[k].water_m3.end(), 0.0);
  const double final_water = held.back();
  std::vector<std::pair<std::size_t, std::string>> picks;
  if (!net.open_to_sea.empty() && !net.rooms.empty() && all.size() > 1)
    picks.push_back({0, "before flooding through openings"});
  if (final_water > 0.0)
    for (double f : opt.stage_fractions)
      for (std::size_t k = 0; k + 1 < all.size(); ++k) {
        if (held[k] >= f * final_water) {
          std::ostringstream label;
          label << f * 100 << " % of the final water";
          picks.push_back({k, label.str()});
          break;
        }
      }
  std::size_t worst = 0;
  for (std::size_t k = 0; k + 1 < all.size(); ++k)
    if (std::abs(all[k].attitude.heel_rad) > std::abs(all[worst].attitude.heel_rad)) worst = k;
  if (all.size() > 1 &&
      std::abs(all[worst].attitude.heel_rad) > std::abs(all.back().attitude.heel_rad) + 1e-9)
    picks.push_back({worst, "largest heel"});
  std::stable_sort(picks.begin(), picks.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  picks.erase(std::unique(picks.begin(), picks.end(),
                          [](const auto& a, const auto& b) { return a.first == b.first; }),
              picks.end());
  picks.push_back({all.size() - 1, status == ProgressiveStatus::settled ? "final" : "end of the run"});
  if (status == ProgressiveStatus::not_converged) picks.clear();
  return picks;
}

}  // namespace

FloodingHistory flood_fixed_ship(const std::vector<Compartment>& compartments, const FloodingNetwork& net,
                                 const FixedShipFloodingOptions& opt, const std::vector<double>& initial) {
  net.validate(compartments.size());
  opt.validate();
  const std::size_t n = net.rooms.size();
  if (!initial.empty() && initial.size() != n)
    throw InputError("initial water", "expected one value per room", "give " + std::to_string(n) + " values");
  Stepper st(compartments, net, opt.draught, true, opt.gravity_m_per_s2, opt.linear_head_m,
             opt.newton_tolerance_m3, opt.max_newton_iterations);
  st.set_frame(Eigen::Vector3d(0, 0, 1), opt.sea_level_m, true);
  Eigen::VectorXd w = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(n));
  for (std::size_t i = 0; i < initial.size(); ++i) w[static_cast<Eigen::Index>(i)] = initial[i];
  st.trap_air(opt.air, w);
  std::vector<Level> lv;
  st.levels(w, {}, &lv);
  std::vector<OpeningFlow> q;
  st.flows(lv, &q);

  FloodingHistory hist;
  auto record = [&](double t) {
    hist.states.push_back(make_state(t, w, lv, q));
    hist.states.back().attitude.offset_m = opt.sea_level_m;
    hist.states.back().waterplane.draft_m = opt.sea_level_m;
  };
  record(0.0);
  const int steps = static_cast<int>(std::ceil(opt.duration_s / opt.dt_s - 1e-9));
  for (int step = 1; step <= steps; ++step) {
    const double dt = std::min(opt.dt_s, opt.duration_s - (step - 1) * opt.dt_s);
    const double t = (step - 1) * opt.dt_s + dt;
    const Eigen::VectorXd w_old = w;
    if (!st.step(w_old, dt, &w, &lv, &q, &hist.newton_iterations)) {
      hist.converged = false;
      hist.message = "Newton did not converge at t = " + seconds(t) + " s";
    }
    hist.sea_inflow_m3 += sea_inflow(net, q, dt);
    st.collapse_doors(lv, t, &hist.events);
    if (step % opt.record_every == 0 || step == steps || !hist.converged) record(t);
    if (!hist.converged) break;
  }
  return hist;
}

FloodingNetwork damage_network(const std::vector<Compartment>& cs, const DamageCase& damage,
                               const std::vector<FloodOpening>& ship_openings, const Breach& breach,
                               const std::vector<std::size_t>& unvented) {
  const int count = static_cast<int>(cs.size());
  std::vector<int> slot(cs.size(), -2);  // −2 not reached, −1 open to the sea, ≥ 0 the room's index
  FloodingNetwork net;
  for (std::size_t i : damage.compartments) {
    if (i >= cs.size())
      throw InputError("damage case '" + damage.name + "'", "names a compartment that does not exist",
                       "name the ship's compartments");
    if (breach.area_m2 > 0.0) {
      slot[i] = static_cast<int>(net.rooms.size());
      net.rooms.push_back(i);
    } else {
      slot[i] = -1;
      net.open_to_sea.push_back(i);
    }
  }
  for (const FloodOpening& o : ship_openings)
    if (o.from < -1 || o.from >= count || o.to < -1 || o.to >= count)
      throw InputError("opening '" + o.name + "'", "names a compartment that does not exist",
                       "name the ship's compartments or the sea");
  // Rooms reached from the damage (or from the sea through an opening already counted): grow to a fixed
  // point, in the openings' order (deterministic).
  for (bool grown = true; grown;) {
    grown = false;
    for (const FloodOpening& o : ship_openings) {
      const bool a = o.from < 0 || slot[static_cast<std::size_t>(o.from)] != -2;
      const bool b = o.to < 0 || slot[static_cast<std::size_t>(o.to)] != -2;
      if (a == b) continue;
      const std::size_t other = static_cast<std::size_t>(a ? o.to : o.from);
      if (o.from < 0 && o.to < 0) continue;
      slot[other] = static_cast<int>(net.rooms.size());
      net.rooms.push_back(other);
      grown = true;
    }
  }
  auto side = [&](int c) { return c < 0 ? -1 : slot[static_cast<std::size_t>(c)]; };
  for (const FloodOpening& o : ship_openings) {
    if ((o.from >= 0 && slot[static_cast<std::size_t>(o.from)] == -2) ||
        (o.to >= 0 && slot[static_cast<std::size_t>(o.to)] == -2))
      continue;  // not reached
    FloodOpening m = o;
    m.from = side(o.from);
    m.to = side(o.to);
    if (m.from == -1 && m.to == -1) continue;  // between open rooms or the sea: nothing to model
    net.openings.push_back(m);
  }
  if (breach.area_m2 > 0.0)
    for (std::size_t i : damage.compartments) {
      const Compartment& c = cs[i];
      FloodOpening h;
      h.name = "breach " + c.name;
      h.from = -1;
      h.to = slot[i];
      h.area_m2 = breach.area_m2;
      h.discharge_coefficient = breach.discharge_coefficient;
      h.z_bottom_m = c.bounds.z_m[0];
      h.z_top_m = c.bounds.z_m[1];
      h.x_m = 0.5 * (c.bounds.x_m[0] + c.bounds.x_m[1]);
      // The outboard side: the extent farther from the centreline.
      h.y_m = std::abs(c.bounds.y_m[1]) >= std::abs(c.bounds.y_m[0]) ? c.bounds.y_m[1] : c.bounds.y_m[0];
      net.openings.push_back(h);
    }
  for (std::size_t i : unvented)
    if (std::find(net.rooms.begin(), net.rooms.end(), i) != net.rooms.end()) net.unvented.push_back(i);
  return net;
}

void ProgressiveFloodingOptions::validate() const {
  if (!(dt_s > 0.0) || !(duration_s >= 0.0) || !std::isfinite(dt_s) || !std::isfinite(duration_s))
    throw InputError("flooding time", "the step must be positive and the duration non-negative",
                     "give a time step > 0 and a duration >= 0");
  if (duration_s / dt_s > 1e7)
    throw InputError("flooding time", "more than 10 million steps", "take a longer time step");
  if (!(linear_head_m > 0.0))
    throw InputError("linear_head_m", "must be positive", "keep the default 1e-6 m");
  if (record_every < 1) throw InputError("record_every", "must be at least 1", "give 1 or more");
  for (double f : stage_fractions)
    if (!(f > 0.0 && f < 1.0))
      throw InputError("stage_fractions", "each fraction must lie in (0, 1)", "e.g. 0.25, 0.5, 0.75");
  if (air_compressibility && !(atmospheric_pressure_kpa > 0.0))
    throw InputError("atmospheric_pressure_kpa", "must be positive", "keep the default 101.325 kPa");
  if (!(settled_flow_m3_per_s > 0.0))
    throw InputError("settled_flow_m3_per_s", "must be positive", "keep the default 1e-6 m³/s");
  flooding.validate();
}

ProgressiveFlooding flood_progressive(const Arrangement& ship, const LoadingCondition& lc,
                                      const DamageCase& damage, const FloodingNetwork& net,
                                      const ProgressiveFloodingOptions& opt,
                                      const std::vector<double>& initial) {
  const hull::Hull& hull = ship.hull;
  const std::vector<Compartment>& cs = ship.compartments;
  const hull::Environment& env = ship.environment;
  opt.validate();
  net.validate(cs.size());
  const std::size_t n = net.rooms.size();
  if (!initial.empty() && initial.size() != n)
    throw InputError("initial water", "expected one value per room", "give " + std::to_string(n) + " values");
  check_rooms_hold_no_liquid(cs, lc, damage, net);
  ProgressiveFlooding out;
  out.network = net;
  for (const FloodOpening& o : net.openings)
    out.has_cross_flooding |= o.kind == FloodOpeningKind::cross_flooding;
  const FloodingOptions& fo = opt.flooding;
  Stepper st(cs, net, fo.draught, false, env.gravity_m_per_s2, opt.linear_head_m, opt.newton_tolerance_m3,
             opt.max_newton_iterations);
  const double lpp = hull.particulars().length_m;

  auto stage_of = [&](const Eigen::VectorXd& w) {
    std::vector<StageFilling> s;
    for (std::size_t i : net.open_to_sea) s.push_back({i, true, 0.0});
    for (std::size_t i = 0; i < n; ++i)
      s.push_back({net.rooms[i], false, std::max(0.0, w[static_cast<Eigen::Index>(i)])});
    return s;
  };
  auto solve = [&](const Eigen::VectorXd& w) {
    const hull::FloatingBody body = stage_body(hull, cs, lc, stage_of(w), env, fo);
    return hull::solve_equilibrium(body, env, fo.equilibrium);
  };
  // A stage that has no floating position ends the run with its verdict (sinks, capsizes): no balance found,
  // or one the ship cannot float at (on end, unstable in heel: holds_floating_position), so every state of
  // the history has a waterplane with a draft and a trim.
  auto stop_at = [&](double t, const Eigen::VectorXd& w) {
    ProgressiveStage s;
    s.time_s = t;
    s.water_m3.assign(w.data(), w.data() + w.size());
    s.result = flood_stage(ship, lc, damage, stage_of(w), fo);
    s.label = "t = " + seconds(t) + " s: " + to_string(s.result.status);
    out.status = s.result.status == DamageStatus::sinks      ? ProgressiveStatus::sinks
                 : s.result.status == DamageStatus::capsizes ? ProgressiveStatus::capsizes
                                                             : ProgressiveStatus::not_converged;
    out.message = s.result.message.empty() ? "no floating position" : s.result.message;
    out.end_time_s = t;
    out.stages.push_back(std::move(s));
  };

  Eigen::VectorXd w = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(n));
  for (std::size_t i = 0; i < initial.size(); ++i) w[static_cast<Eigen::Index>(i)] = initial[i];
  hull::Equilibrium e = solve(w);
  if (!holds_floating_position(e)) {
    stop_at(0.0, w);
    return out;
  }
  std::vector<Level> lv;
  std::vector<OpeningFlow> q;
  auto frame = [&](const hull::Attitude& a) {
    st.set_frame(hull::attitude_normal(a.heel_rad, a.trim_angle_rad), a.offset_m, false);
  };
  frame(e.attitude);
  st.trap_air({opt.air_compressibility, opt.atmospheric_pressure_kpa, env.water_density_t_per_m3}, w);
  st.levels(w, {}, &lv);
  st.flows(lv, &q);

  std::vector<FloodingState> all;  // every step, for the stages; the history keeps every record_every-th
  auto state = [&](double t) {
    FloodingState s = make_state(t, w, lv, q);
    s.attitude = e.attitude;
    s.waterplane = e.waterplane;
    return s;
  };
  all.push_back(state(0.0));
  out.history.states.push_back(all.back());
  const int steps = static_cast<int>(std::ceil(opt.duration_s / opt.dt_s - 1e-9));
  Eigen::VectorXd w_eq = w;  // the water of the last equilibrium solved
  bool settled = false;
  for (int step = 1; step <= steps; ++step) {
    const double dt = std::min(opt.dt_s, opt.duration_s - (step - 1) * opt.dt_s);
    const double t = (step - 1) * opt.dt_s + dt;
    const Eigen::VectorXd w_old = w;
    // Flows in the current frame, then the floating position for the new water, until the two agree.
    bool coupled = false, newton = true;
    for (int c = 0; c < opt.max_coupling_iterations && newton; ++c) {
      newton = st.step(w_old, dt, &w, &lv, &q, &out.history.newton_iterations);
      const double total = std::max(1.0, w.lpNorm<1>());
      if ((w - w_eq).lpNorm<Eigen::Infinity>() <= 1e-13 * total) {
        coupled = true;  // the same water: the same floating position
        break;
      }
      const hull::Attitude before = e.attitude;
      e = solve(w);
      w_eq = w;
      if (!holds_floating_position(e)) break;
      frame(e.attitude);
      const double moved = std::abs(e.attitude.offset_m - before.offset_m) +
                           lpp * (std::abs(e.attitude.heel_rad - before.heel_rad) +
                                  std::abs(e.attitude.trim_angle_rad - before.trim_angle_rad));
      if (moved <= opt.coupling_tolerance_m) {
        coupled = true;  // the step's flows and levels stand: the frame moved by less than the tolerance
        break;
      }
    }
    if (!holds_floating_position(e)) {
      stop_at(t, w);
      return out;
    }
    if (!newton || !coupled) {
      out.status = ProgressiveStatus::not_converged;
      out.message =
          std::string(!newton ? "Newton on the room water" : "the coupling of flows and floating position") +
          " did not converge at t = " + seconds(t) + " s";
      out.history.converged = false;
      out.history.message = out.message;
      out.end_time_s = t;
      break;
    }
    out.history.sea_inflow_m3 += sea_inflow(net, q, dt);
    st.collapse_doors(lv, t, &out.history.events);
    double max_flow = 0.0;
    for (const OpeningFlow& f : q) max_flow = std::max(max_flow, std::abs(f.q_m3_per_s));
    all.push_back(state(t));
    settled = max_flow <= opt.settled_flow_m3_per_s;
    const bool last = step == steps || (settled && opt.stop_when_settled);
    if (step % opt.record_every == 0 || last) out.history.states.push_back(all.back());
    if (last) break;
  }
  if (out.history.converged) {
    out.status = settled ? ProgressiveStatus::settled : ProgressiveStatus::flooding;
    out.end_time_s = all.back().time_s;
    out.message = settled ? "the flows died out" : "still flowing at the end of the run";
  }
  if (out.has_cross_flooding && settled) {
    out.equalisation_time_s = equalisation_time_s(all, net, opt.settled_flow_m3_per_s);
  }

  const auto picks = stage_picks(all, net, opt, out.status);
  for (const auto& [k, label] : picks) {
    ProgressiveStage s;
    s.label = label;
    s.time_s = all[k].time_s;
    s.water_m3 = all[k].water_m3;
    Eigen::VectorXd wk = Eigen::Map<const Eigen::VectorXd>(s.water_m3.data(), static_cast<Eigen::Index>(n));
    s.result = flood_stage(ship, lc, damage, stage_of(wk), fo);
    out.stages.push_back(std::move(s));
  }
  return out;
}

}  // namespace floodline::compartments
