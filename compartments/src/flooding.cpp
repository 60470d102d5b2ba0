#include "floodline/compartments/flooding.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "floodline/base/constants.hpp"
#include "floodline/base/error.hpp"
#include "floodline/base/interpolation.hpp"

namespace floodline::compartments {

const char* to_string(OpeningKind k) {
  switch (k) {
    case OpeningKind::unprotected:
      return "unprotected";
    case OpeningKind::weathertight:
      return "weathertight";
    case OpeningKind::watertight:
      return "watertight";
  }
  return "unknown";
}

bool has_floating_position(const DamageResult& r) {
  return r.status != DamageStatus::sinks && r.status != DamageStatus::no_equilibrium &&
         r.equilibrium.status == hull::EquilibriumStatus::converged;
}

namespace {
bool stands_on_end(const hull::Equilibrium& e) {
  return std::abs(e.attitude.trim_angle_rad) >= 90 * kRadPerDeg - 1e-9;
}
bool unstable_in_heel(const hull::Equilibrium& e) {
  return e.gm_m <= 0.0 || std::abs(e.attitude.heel_rad) >= 90 * kRadPerDeg;
}
}  // namespace

bool holds_floating_position(const hull::Equilibrium& e) {
  return e.status == hull::EquilibriumStatus::converged && !stands_on_end(e) && !unstable_in_heel(e);
}

const char* to_string(DamageStatus s) {
  switch (s) {
    case DamageStatus::survives:
      return "survives";
    case DamageStatus::no_positive_stability:
      return "no_positive_stability";
    case DamageStatus::capsizes:
      return "capsizes";
    case DamageStatus::sinks:
      return "sinks";
    case DamageStatus::no_equilibrium:
      return "no_equilibrium";
  }
  return "unknown";
}

void FloodingOptions::validate() const {
  if (!(gz_step_deg > 0) || !(gz_extent_deg > 0) || gz_extent_deg / gz_step_deg > 10000)
    throw InputError("GZ heels", "step and extent must be positive (at most 10 000 points)",
                     "e.g. 1° to 60°");
  equilibrium.validate();
}

namespace {

constexpr double kDeg = kRadPerDeg;
// FloodingOptions::screen_gz_points: a screened point's lever is taken as within this many times the
// corrections its first-order step made (hull::GzPoint::screen_gz_m). On the Ro-Ro's index the error was at
// most 0.094 of those corrections over 214 315 points, typically 2·10⁻⁶ of them (docs/performance.md): the
// factor leaves a hundredfold over the worst seen, for a step whose remainder Newton's rate does not bound.
constexpr double kScreenMargin = 10.0;

bool breached(const DamageCase& d, std::size_t i) {
  return std::find(d.compartments.begin(), d.compartments.end(), i) != d.compartments.end();
}

// Immersed volume of a compartment below the sea plane (geometry, before permeability).
double immersed_m3(const Compartment& c, const hull::Attitude& a) {
  return hull::integrate_immersed(c.geometry, hull::attitude_normal(a.heel_rad, a.trim_angle_rad), a.offset_m)
      .volume_m3;
}

double height_above(const hull::Attitude& a, const Eigen::Vector3d& p) {
  return hull::attitude_normal(a.heel_rad, a.trim_angle_rad).dot(p) - a.offset_m;
}

// Why a converged balance is no floating position, with where it is: a balance far from upright (a ship
// flooded forward beyond what its trim can carry balances only standing almost on end) is told apart from a
// small negative GM by its numbers.
std::string unstable_balance_message(const hull::Equilibrium& e) {
  const double heel_deg = e.attitude.heel_rad / kDeg, trim_deg = e.attitude.trim_angle_rad / kDeg;
  std::ostringstream m;
  m.setf(std::ios::fixed);
  m.precision(1);
  m << "no stable floating position after flooding: the balance found, at " << std::abs(heel_deg) << "° heel"
    << (heel_deg > 0.05    ? " to starboard"
        : heel_deg < -0.05 ? " to port"
                           : "")
    << " and " << std::abs(trim_deg) << "° trim"
    << (trim_deg > 0.05    ? " by the stern"
        : trim_deg < -0.05 ? " by the head"
                           : "");
  m.precision(3);
  m << ", has GM " << e.gm_m << " m";
  if (std::abs(heel_deg) >= 90.0) m << ": the ship has turned past its side";
  return m.str();
}

}  // namespace

bool is_tank(const std::vector<Compartment>& compartments, std::size_t room, const LoadingCondition& lc) {
  const Compartment& c = compartments.at(room);
  if (c.type == SpaceType::liquid || c.type == SpaceType::cargo_liquid) return true;
  for (const TankFill& f : lc.tanks)
    if (f.tank == room && f.volume_m3 > 0) return true;
  return false;
}

hull::FloatingBody stage_body(const hull::Hull& hull, const std::vector<Compartment>& compartments,
                              const LoadingCondition& lc, const std::vector<StageFilling>& stage,
                              const hull::Environment& env, const FloodingOptions& options) {
  hull::FloatingBody b;
  b.hull = &hull;
  b.fixed = fixed_mass(lc);
  auto in_stage = [&](std::size_t i) {
    for (const auto& s : stage)
      if (s.compartment == i) return true;
    return false;
  };
  const std::vector<Eigen::Vector3d>* hints = options.liquid_surface_hints;
  const bool have_hints = hints && hints->size() == lc.tanks.size();
  for (std::size_t k = 0; k < lc.tanks.size(); ++k) {
    const TankFill& f = lc.tanks[k];
    const bool lose = in_stage(f.tank) && !options.breached_tanks_keep_liquid;
    if (f.volume_m3 > 0 && !lose) {
      b.liquids.push_back({&compartments.at(f.tank).geometry, f.volume_m3, f.density_t_per_m3});
      if (have_hints) b.liquids.back().surface_hint_m = (*hints)[k];
    }
  }
  for (std::size_t k = 0; k < stage.size(); ++k) {
    const Compartment& c = compartments.at(stage[k].compartment);
    if (options.breached_tanks_keep_liquid && is_tank(compartments, stage[k].compartment, lc))
      continue;  // the tank is taken as intact (μ = 0)
    const double mu = c.permeability.at(options.draught);
    if (mu <= 0.0) continue;
    if (stage[k].open_to_sea) {
      b.flooded.push_back({&c.geometry, mu});
    } else if (stage[k].water_m3 > 0.0) {
      // Water held inside: geometry volume V/μ of a "liquid" of density ρμ has mass ρV and μ × the moments.
      b.liquids.push_back(
          {&c.geometry, std::min(stage[k].water_m3 / mu, c.volume_m3), env.water_density_t_per_m3 * mu});
    }
  }
  return b;
}

namespace {

// The trimming lever held upright (heel 0; hull::trim_lever_at, positive towards level), scanned from level
// in 1° steps the way it pushes there, to the first trim where it turns back towards level: the first stable
// trim from level. `complete`: every point was computed (else nothing is decided). `side`: +1 where the lever
// at level takes the trim by the stern, −1 by the head. `stable`: the attitude at that crossing (trim and
// offset interpolated between the two points around it); none when it pushes further at every trim to 89°.
struct UprightTrimScan {
  bool complete = false;
  int side = 0;
  std::optional<hull::Attitude> stable;
};
UprightTrimScan scan_upright_trim(const hull::FloatingBody& body, const hull::Environment& env) {
  UprightTrimScan scan;
  hull::TrimLeverPoint last = hull::trim_lever_at(body, 0.0, env);
  if (last.status != hull::EquilibriumStatus::converged || !std::isfinite(last.lever_m)) return scan;
  scan.side = last.lever_m < 0.0 ? 1 : -1;
  if (last.lever_m == 0.0) {  // balanced at level
    scan.complete = true;
    scan.stable = hull::Attitude{0.0, 0.0, last.offset_m};
    return scan;
  }
  for (int deg = 1; deg <= 89; ++deg) {
    const hull::TrimLeverPoint p = hull::trim_lever_at(body, scan.side * deg * kDeg, env, last.offset_m);
    if (p.status != hull::EquilibriumStatus::converged || !std::isfinite(p.lever_m)) return scan;
    if (p.lever_m * scan.side >= 0.0) {  // turned towards level between the last trim and this one
      const double f = last.lever_m / (last.lever_m - p.lever_m);
      scan.stable = hull::Attitude{0.0, last.trim_angle_rad + f * (p.trim_angle_rad - last.trim_angle_rad),
                                   last.offset_m + f * (p.offset_m - last.offset_m)};
      break;
    }
    last = p;
  }
  scan.complete = true;
  return scan;
}

// A ship with no floating position found that is unstable in trim at every trim on one side: held upright,
// its trimming lever pushes it away from level at level and at every trim angle to 89° on that side. Then no
// balance short of standing on end exists there, and none on the other side is reached from level: it
// founders (pitchpoles) by the head (−1, trim angle negative) or the stern (+1). 0 when it is not so, or a
// point cannot be computed.
int pitchpoles(const hull::FloatingBody& body, const hull::Environment& env) {
  const UprightTrimScan scan = scan_upright_trim(body, env);
  return scan.complete && !scan.stable ? scan.side : 0;
}

}  // namespace

UprightCapsize capsizes_from_upright(const hull::FloatingBody& body, const hull::Environment& env,
                                     const hull::EquilibriumOptions& options) {
  constexpr double kBranchJump_rad = 5.0 * kDeg;  // a trim jump in one step: another branch (flooding.hpp)
  const UprightTrimScan scan = scan_upright_trim(body, env);
  if (!scan.stable) return {};  // not computed, or no stable trim upright: pitchpoles' case
  std::vector<hull::GzPoint> walk;
  walk.push_back(hull::gz_at_heel(body, 0.0, env, options, &*scan.stable));
  const hull::GzPoint p0 = walk.back();
  if (p0.status != hull::EquilibriumStatus::converged || p0.gz_m == 0.0 ||
      std::abs(p0.attitude.trim_angle_rad - scan.stable->trim_angle_rad) > kBranchJump_rad)
    return {};
  const double to = p0.gz_m < 0.0 ? 1.0 : -1.0;  // GZ < 0: a moment towards positive heel (starboard)
  for (int deg = 1; deg <= 89; ++deg) {
    const double heel = to * deg * kDeg;
    const std::optional<hull::Attitude> guess = hull::next_gz_guess(walk, heel);
    const hull::GzPoint p = hull::gz_at_heel(body, heel, env, options, guess ? &*guess : nullptr);
    if (p.status != hull::EquilibriumStatus::converged || !(to * p.gz_m < 0.0) ||
        std::abs(p.attitude.trim_angle_rad - walk.back().attitude.trim_angle_rad) > kBranchJump_rad)
      return {};
    walk.push_back(p);
  }
  return {static_cast<int>(to), walk.front()};
}

namespace {

// Solves the stage's floating position; when there is none, tells a capsize (no stable heel anywhere) from a
// solver failure. True when the equilibrium converged and the stage goes on to its GZ curve.
bool solve_stage(const hull::FloatingBody& body, const hull::Environment& env, const FloodingOptions& options,
                 DamageResult* out) {
  DamageResult& r = *out;
  r.equilibrium = hull::solve_equilibrium(body, env, options.equilibrium);
  const hull::Equilibrium& e = r.equilibrium;
  if (e.status == hull::EquilibriumStatus::sinks) {
    r.status = DamageStatus::sinks;
    r.message = e.message;
    return false;
  }
  if (e.status != hull::EquilibriumStatus::converged) {
    // No floating position found. A stable one is where GZ (positive = a moment towards smaller heel) crosses
    // zero upwards as the heel increases. If, held at every heel from −89° to 89°, the ship has no such
    // crossing, there is none to find: it capsizes. A scan that cannot be completed leaves no_equilibrium.
    bool righting_somewhere = false, every_point_solved = true;
    hull::GzPoint prev;
    bool have_prev = false;
    for (int deg = -89; deg <= 89 && !righting_somewhere; deg += 2) {
      const std::optional<hull::Attitude> guess =
          have_prev ? hull::next_gz_guess(prev, deg * kDeg) : std::nullopt;
      const hull::GzPoint p =
          hull::gz_at_heel(body, deg * kDeg, env, options.equilibrium, guess ? &*guess : nullptr);
      if (p.status != hull::EquilibriumStatus::converged) {
        every_point_solved = false;
        break;
      }
      if (have_prev && prev.gz_m <= 0.0 && p.gz_m > 0.0) righting_somewhere = true;
      prev = p;
      have_prev = true;
    }
    if (!righting_somewhere && every_point_solved) {
      r.status = DamageStatus::capsizes;
      r.message =
          "no stable heel between −90° and 90° after flooding (GZ heels it further everywhere): it capsizes";
    } else if (const int by = pitchpoles(body, env); by != 0) {
      r.status = DamageStatus::capsizes;
      r.message = std::string("no stable trim between level and 90° by the ") + (by < 0 ? "head" : "stern") +
                  " after flooding (the trimming moment takes it further everywhere): it founders by the " +
                  (by < 0 ? "head" : "stern");
    } else if (const UprightCapsize c = capsizes_from_upright(body, env, options.equilibrium); c.to != 0) {
      const char* side = c.to > 0 ? "starboard" : "port";
      const double trim_deg = c.upright.attitude.trim_angle_rad / kDeg;
      std::ostringstream m;
      m.setf(std::ios::fixed);
      m.precision(1);
      m << "no stable heel from upright to 90° to " << side
        << " after flooding: upright, at its first stable trim (" << std::abs(trim_deg) << "° by the "
        << (trim_deg < 0.0 ? "head" : "stern") << "), GZ " << std::setprecision(3) << c.upright.gz_m
        << " m heels it to " << side << ", and further at every heel on that side: it capsizes to " << side;
      r.status = DamageStatus::capsizes;
      r.message = m.str();
    } else {
      r.status = DamageStatus::no_equilibrium;
      r.message = e.message;
    }
    return false;
  }
  return true;
}

}  // namespace

DamageResult flood_stage(const Arrangement& ship, const LoadingCondition& lc, const DamageCase& damage,
                         const std::vector<StageFilling>& stage, const FloodingOptions& options) {
  const hull::Hull& hull = ship.hull;
  const std::vector<Compartment>& compartments = ship.compartments;
  const std::vector<Opening>& openings = ship.openings;
  const hull::Environment& env = ship.environment;
  options.validate();
  DamageResult r;
  r.name = damage.name;
  r.method = FloodingMethod::added_weight;
  for (std::size_t i : damage.compartments) r.compartments.push_back(compartments.at(i).name);
  const hull::FloatingBody body = stage_body(hull, compartments, lc, stage, env, options);
  for (const StageFilling& f : stage)
    if (!f.open_to_sea) r.flood_water_t += f.water_m3 * env.water_density_t_per_m3;
  if (!solve_stage(body, env, options, &r)) return r;
  for (const StageFilling& f : stage)  // the water of the spaces open to the sea, at the stage's waterplane
    if (f.open_to_sea) {
      const Compartment& c = compartments.at(f.compartment);
      for (const auto& fs : body.flooded)
        if (fs.space == &c.geometry)
          r.flood_water_t +=
              fs.permeability * immersed_m3(c, r.equilibrium.attitude) * env.water_density_t_per_m3;
    }
  const double intact = intact_body(hull, compartments, lc).displacement_t();
  r.gm_added_weight_m = r.equilibrium.gm_m;
  r.gm_intact_displacement_m = r.equilibrium.gm_m * body.displacement_t() / intact;
  return assess_stability(std::move(r), body, damage, openings, env, options);
}

DamageResult flood(const Arrangement& ship, const LoadingCondition& lc, const DamageCase& damage,
                   const FloodingOptions& options) {
  const hull::Hull& hull = ship.hull;
  const std::vector<Compartment>& compartments = ship.compartments;
  const std::vector<Opening>& openings = ship.openings;
  const hull::Environment& env = ship.environment;
  options.validate();
  DamageResult r;
  r.name = damage.name;
  r.method = options.method;
  for (std::size_t i : damage.compartments) r.compartments.push_back(compartments.at(i).name);

  std::vector<StageFilling> final_stage;
  for (std::size_t i : damage.compartments) final_stage.push_back({i, true, 0.0});
  const hull::FloatingBody body = stage_body(hull, compartments, lc, final_stage, env, options);
  if (!solve_stage(body, env, options, &r)) return r;
  const hull::Equilibrium& e = r.equilibrium;

  // Flood water at the final equilibrium, and the GM of the added-weight method.
  std::vector<double> water(damage.compartments.size(), 0.0);
  for (std::size_t k = 0; k < body.flooded.size(); ++k) {
    for (std::size_t j = 0; j < damage.compartments.size(); ++j)
      if (&compartments[damage.compartments[j]].geometry == body.flooded[k].space)
        water[j] =
            body.flooded[k].permeability * immersed_m3(compartments[damage.compartments[j]], e.attitude);
  }
  double water_m3 = 0.0;
  for (double w : water) water_m3 += w;
  r.flood_water_t = water_m3 * env.water_density_t_per_m3;
  const double displacement = body.displacement_t();
  if (options.method == FloodingMethod::added_weight) {
    // Independent formulation: the flood water is a weight held inside with its own free surface; its amount
    // follows the sea level by fixed-point iteration until the inside and outside levels agree.
    std::vector<double> w = water;
    hull::Equilibrium aw;
    for (int it = 0; it < 200; ++it) {
      std::vector<StageFilling> inside;
      for (std::size_t j = 0; j < damage.compartments.size(); ++j)
        inside.push_back({damage.compartments[j], false, w[j]});
      const hull::FloatingBody awb = stage_body(hull, compartments, lc, inside, env, options);
      aw = hull::solve_equilibrium(awb, env, options.equilibrium);
      if (aw.status != hull::EquilibriumStatus::converged) break;
      double change = 0.0;
      for (std::size_t j = 0; j < damage.compartments.size(); ++j) {
        const Compartment& c = compartments[damage.compartments[j]];
        const double next = c.permeability.at(options.draught) * immersed_m3(c, aw.attitude);
        change = std::max(change, std::abs(next - w[j]));
        w[j] = next;
      }
      if (change <= 1e-11 * std::max(1.0, water_m3)) break;
    }
    r.gm_added_weight_m = aw.gm_m;
  } else {
    // Same righting moment by both methods: Δ·GM_lb = (Δ + w)·GM_aw (verification.md §1).
    r.gm_added_weight_m = e.gm_m * displacement / (displacement + r.flood_water_t);
  }
  r.gm_intact_displacement_m = e.gm_m * displacement / intact_body(hull, compartments, lc).displacement_t();

  return assess_stability(std::move(r), body, damage, openings, env, options);
}

DamageResult assess_stability(DamageResult r, const hull::FloatingBody& body, const DamageCase& damage,
                              const std::vector<Opening>& openings, const hull::Environment& env,
                              const FloodingOptions& options) {
  const hull::Equilibrium& e = r.equilibrium;
  // Openings at the equilibrium.
  for (const Opening& o : openings) {
    OpeningState s;
    s.name = o.name;
    s.kind = o.kind;
    s.height_above_waterline_m = height_above(e.attitude, o.position_m);
    s.immersed = s.height_above_waterline_m < 0.0;
    r.openings.push_back(s);
  }
  r.deck_edge = hull::deck_freeboard(*body.hull, e.attitude);

  if (stands_on_end(e)) {
    // The only balance left is the ship standing on its end: it has pitchpoled. Told first, since such a
    // balance usually has GM < 0 as well and that would hide what happened.
    r.status = DamageStatus::capsizes;
    r.message = std::string("the ship floats only standing on end (trim beyond 90°): it founders by the ") +
                (e.attitude.trim_angle_rad < 0.0 ? "head" : "stern");
    return r;
  }
  if (unstable_in_heel(e)) {
    r.status = DamageStatus::capsizes;
    r.message = unstable_balance_message(e);
    return r;
  }

  // GZ from θe in the direction of the heel (SOLAS II-1/7-2.3).
  const double theta_e = e.attitude.heel_rad;
  r.heel_direction = theta_e < -1e-12 ? -1.0 : 1.0;
  const int steps = static_cast<int>(std::floor(options.gz_extent_deg / options.gz_step_deg + 1e-9));
  std::vector<double> heels;
  for (int k = 0; k <= steps; ++k)
    heels.push_back(theta_e + r.heel_direction * k * options.gz_step_deg * kDeg);
  const double d = r.heel_direction;
  r.gz.reserve(heels.size());
  // Each point's liquid levels start from the previous point's, the first from the equilibrium's own.
  hull::LiquidLevelHints hints = e.liquid_levels;
  const hull::GzAccuracy accuracy =
      options.screen_gz_points ? hull::GzAccuracy::screened : hull::GzAccuracy::converged;
  auto lever = [&](std::size_t k) { return d * r.gz[k].gz_m; };
  // How far a screened point's lever may be from its converged value: kScreenMargin times the corrections
  // its first-order step made (hull::GzPoint::screened); 0 for a converged point.
  auto lever_margin = [&](std::size_t k) { return kScreenMargin * r.gz[k].screen_gz_m; };
  auto height_margin = [&](std::size_t k, const Eigen::Vector3d& at) {
    return kScreenMargin * (r.gz[k].screen_offset_m + r.gz[k].screen_trim_rad * at.norm());
  };
  // A screened point converged after all: from its own plane (one evaluation away), its levels from the
  // last point's. Where that fails, from the level plane of the right volume, as a point without a guess.
  auto converge = [&](std::size_t k) {
    if (!r.gz[k].screened) return;
    hull::LiquidLevelHints h;
    h.surface_centres_m = hints.surface_centres_m;
    const hull::Attitude at = r.gz[k].attitude;
    hull::GzPoint q = hull::gz_at_heel(body, heels[k], env, options.equilibrium, &at, &h);
    if (q.status != hull::EquilibriumStatus::converged)
      q = hull::gz_at_heel(body, heels[k], env, options.equilibrium, nullptr, &h);
    r.gz[k] = q;
    if (k + 1 == r.gz.size()) hints.surface_centres_m = h.surface_centres_m;
  };
  // Whether the curve up to point k has reached `target`, decided as on converged points: where the screened
  // points leave it open, the ones that could decide it are converged.
  auto reached = [&](std::size_t upto, double target) {
    double lo = -std::numeric_limits<double>::infinity(), hi = lo;
    for (std::size_t j = 0; j <= upto; ++j) {
      if (r.gz[j].status != hull::EquilibriumStatus::converged || lever(j) < 0.0) continue;
      lo = std::max(lo, lever(j) - lever_margin(j));
      hi = std::max(hi, lever(j) + lever_margin(j));
    }
    if (lo < target && hi >= target)
      for (std::size_t j = 0; j <= upto; ++j)
        if (r.gz[j].status == hull::EquilibriumStatus::converged && lever(j) >= 0.0 &&
            lever(j) + lever_margin(j) >= target)
          converge(j);
    for (std::size_t j = 0; j <= upto; ++j)
      if (r.gz[j].status == hull::EquilibriumStatus::converged && lever(j) >= target) return true;
    return false;
  };
  for (std::size_t k = 0; k < heels.size(); ++k) {
    // The first point is the equilibrium itself (heel θe): the point its solve ended on (converged, at this
    // very attitude), or where that is not at hand, Newton from its plane, where the volume and the trimming
    // moment already meet the tolerances.
    if (k == 0 && e.gz_point.status == hull::EquilibriumStatus::converged &&
        e.gz_point.heel_rad == heels[0]) {
      r.gz.push_back(e.gz_point);
    } else {
      const std::optional<hull::Attitude> guess =
          k > 0 ? hull::next_gz_guess(r.gz, heels[k]) : std::optional<hull::Attitude>(e.attitude);
      r.gz.push_back(hull::gz_at_heel(body, heels[k], env, options.equilibrium, guess ? &*guess : nullptr,
                                      &hints, k > 0 ? accuracy : hull::GzAccuracy::converged));
    }
    if (r.gz.back().status != hull::EquilibriumStatus::converged) break;
    if (std::abs(lever(k)) <= lever_margin(k)) converge(k);  // its sign is not certain
    const hull::GzPoint& p = r.gz.back();
    const bool stopping = options.stop_range_deg > 0;
    if (p.status != hull::EquilibriumStatus::converged) break;
    if (d * p.gz_m < 0.0) {
      if (k > 0 && stopping) break;  // vanished: nothing further counts for θv, and s no longer changes
      continue;
    }
    if (options.stop_range_deg > 0 &&
        static_cast<double>(k) * options.gz_step_deg >= options.stop_range_deg - 1e-9 &&
        k + 1 < heels.size() && reached(k, options.stop_gz_m)) {
      r.stopped_early = true;
      break;
    }
  }

  // The angle from θe of point k, from its index as the heels were laid out: (θe + k·step) − θe would lose
  // the last bits, so a curve stopped at exactly 16° would count 15.999…° and give s = 0.9999999999999999,
  // and which flooding set governs a level would then hang on round-off.
  auto along = [&](std::size_t k) { return static_cast<double>(k) * options.gz_step_deg * kDeg; };

  // The figures from the curve. Where a screened point's value enters them (an end of an interpolation, a
  // candidate for GZmax) or its margin leaves a sign open, that point is converged and the figures are taken
  // again, until every value they use is a converged one: they are then the curve's own.
  std::vector<std::size_t> needed;
  auto need = [&](std::size_t k) {
    if (r.gz[k].screened) needed.push_back(k);
  };
  double theta_v = 0.0;
  for (;;) {
    needed.clear();
    r.vanishing_found = false;
    r.theta_v_by_opening = false;
    r.theta_v_opening.clear();
    for (OpeningState& st : r.openings) {
      st.immerses_in_range = false;
      st.immersion_heel_rad = 0.0;
    }
    double end = along(r.gz.size() - 1);
    for (std::size_t k = 1; k < r.gz.size(); ++k) {
      if (r.gz[k].status != hull::EquilibriumStatus::converged) {
        end = along(k - 1);
        break;
      }
      if (lever(k) < 0.0 && lever(k - 1) >= 0.0) {
        end = zero_crossing(along(k - 1), lever(k - 1), along(k), lever(k));
        r.vanishing_found = true;
        need(k - 1);
        need(k);
        break;
      }
    }
    // Openings along the curve; an unprotected one leading into a space already flooded does not count.
    theta_v = end;
    for (std::size_t j = 0; j < openings.size(); ++j) {
      const Opening& o = openings[j];
      if (o.kind == OpeningKind::watertight) continue;
      for (std::size_t k = 0; k < r.gz.size(); ++k) {
        const double h = height_above(r.gz[k].attitude, o.position_m);
        if (std::abs(h) <= height_margin(k, o.position_m)) need(k);
        if (h >= 0.0) continue;
        double at = along(k);
        if (k > 0) {
          const double h0 = height_above(r.gz[k - 1].attitude, o.position_m);
          at = zero_crossing(along(k - 1), h0, along(k), h);
          need(k - 1);
          need(k);
        }
        if (at <= end) {
          r.openings[j].immerses_in_range = true;
          r.openings[j].immersion_heel_rad = theta_e + d * at;
          const bool counts = o.kind == OpeningKind::unprotected &&
                              !(o.leads_to >= 0 && breached(damage, static_cast<std::size_t>(o.leads_to)));
          if (counts && at < theta_v) {
            theta_v = at;
            r.theta_v_by_opening = true;
            r.theta_v_opening = o.name;
          }
        }
        break;
      }
    }
    // GZmax on [θe, θv], including the interpolated lever at θv when an opening cuts the curve short.
    r.gz_max_m = 0.0;
    r.heel_at_gz_max_rad = theta_e;
    double max_lo = 0.0;
    for (std::size_t k = 0; k < r.gz.size() && along(k) <= theta_v + 1e-12; ++k)
      if (r.gz[k].status == hull::EquilibriumStatus::converged) {
        max_lo = std::max(max_lo, lever(k) - lever_margin(k));
        if (lever(k) > r.gz_max_m) {
          r.gz_max_m = lever(k);
          r.heel_at_gz_max_rad = r.gz[k].heel_rad;
        }
      }
    for (std::size_t k = 0; k < r.gz.size() && along(k) <= theta_v + 1e-12; ++k)
      if (r.gz[k].status == hull::EquilibriumStatus::converged && lever(k) + lever_margin(k) >= max_lo &&
          lever(k) + lever_margin(k) > 0.0)
        need(k);
    if (r.theta_v_by_opening) {
      for (std::size_t k = 1; k < r.gz.size(); ++k)
        if (along(k) >= theta_v) {
          const double f = (theta_v - along(k - 1)) / (along(k) - along(k - 1));
          const double g = lever(k - 1) + f * (lever(k) - lever(k - 1));
          if (g > r.gz_max_m) {
            r.gz_max_m = g;
            r.heel_at_gz_max_rad = theta_e + d * theta_v;
          }
          break;
        }
    }
    if (needed.empty()) break;
    for (std::size_t k : needed) converge(k);
  }
  r.theta_v_rad = theta_e + d * theta_v;
  r.range_rad = theta_v;
  r.status =
      (r.range_rad > 0.0 && r.gz_max_m > 0.0) ? DamageStatus::survives : DamageStatus::no_positive_stability;
  if (r.status == DamageStatus::no_positive_stability) r.message = "GZ does not rise above zero beyond θe";
  return r;
}

}  // namespace floodline::compartments
