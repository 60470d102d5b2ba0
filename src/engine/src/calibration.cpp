#include "floodline/engine/calibration.hpp"

#include <nlopt.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "floodline/base/error.hpp"
#include "floodline/base/parallel.hpp"
#include "floodline/engine/analysis.hpp"

namespace floodline::engine {

const char* to_string(BoxFace f) {
  switch (f) {
    case BoxFace::x_min:
      return "x_min";
    case BoxFace::x_max:
      return "x_max";
    case BoxFace::y_min:
      return "y_min";
    case BoxFace::y_max:
      return "y_max";
    case BoxFace::z_min:
      return "z_min";
    case BoxFace::z_max:
      return "z_max";
  }
  return "?";
}

const char* to_string(CalibrationStatus s) {
  switch (s) {
    case CalibrationStatus::converged:
      return "converged";
    case CalibrationStatus::max_evaluations:
      return "max_evaluations";
    case CalibrationStatus::failed:
      return "failed";
  }
  return "?";
}

namespace {

std::size_t compartment_index(const Ship& ship, const std::string& name, const std::string& what) {
  for (std::size_t i = 0; i < ship.compartments.size(); ++i)
    if (ship.compartments[i].name == name) return i;
  throw InputError(what, "no compartment named '" + name + "'", "name a compartment of the ship file");
}

std::size_t loadcase_index(const Ship& ship, const std::string& name) {
  for (std::size_t i = 0; i < ship.loadcases.size(); ++i)
    if (ship.loadcases[i].name == name) return i;
  ship.loadcase(name);  // throws, listing the known names
  return 0;
}

}  // namespace

double& box_face(compartments::Box& b, BoxFace f) {
  switch (f) {
    case BoxFace::x_min:
      return b.x_m[0];
    case BoxFace::x_max:
      return b.x_m[1];
    case BoxFace::y_min:
      return b.y_m[0];
    case BoxFace::y_max:
      return b.y_m[1];
    case BoxFace::z_min:
      return b.z_m[0];
    case BoxFace::z_max:
      return b.z_m[1];
  }
  return b.x_m[0];
}

CalibrationParameter compartment_face(const Ship& ship, const std::string& compartment, BoxFace face,
                                      double lower, double upper) {
  const std::size_t i = compartment_index(ship, compartment, "calibration parameter");
  CalibrationParameter p;
  p.name = compartment + "." + to_string(face);
  p.lower = lower;
  p.upper = upper;
  compartments::Box region = ship.compartments[i].region;
  p.start = box_face(region, face);
  p.compartment = compartment;
  p.apply = [i, face](Ship& s, double v) { box_face(s.compartments[i].region, face) = v; };
  return p;
}

CalibrationParameter tank_fill(const Ship& ship, const std::string& loadcase, const std::string& tank,
                               double lower, double upper, double density_t_per_m3) {
  const std::size_t t = compartment_index(ship, tank, "calibration parameter");
  const std::size_t l = loadcase_index(ship, loadcase);
  CalibrationParameter p;
  p.name = loadcase + "." + tank + ".fill";
  p.lower = lower;
  p.upper = upper;
  p.start = 0.0;
  for (const auto& f : ship.loadcases[l].condition.tanks)
    if (f.tank == t) p.start = f.volume_m3 / ship.compartments[t].volume_m3;
  p.start = std::clamp(p.start, lower, upper);
  p.apply = [t, l, density_t_per_m3](Ship& s, double v) {
    auto& tanks = s.loadcases[l].condition.tanks;
    auto it = std::find_if(tanks.begin(), tanks.end(), [t](const auto& f) { return f.tank == t; });
    if (it == tanks.end()) {
      tanks.push_back({t, 0.0, density_t_per_m3});
      it = tanks.end() - 1;
    }
    it->volume_m3 = v * s.compartments[t].volume_m3;
  };
  return p;
}

CalibrationTarget intact_gm_target(const std::string& loadcase, double value, double weight) {
  CalibrationTarget t;
  t.name = loadcase + ".intact.gm";
  t.value = value;
  t.weight = weight;
  t.compute = [loadcase](const Ship& s) {
    const hull::Equilibrium e = loading_summary(s, s.loadcase(loadcase)).equilibrium;
    return e.status == hull::EquilibriumStatus::converged ? e.gm_m : std::numeric_limits<double>::quiet_NaN();
  };
  return t;
}

CalibrationTarget damage_gm_target(const std::string& loadcase, const std::string& damage_case, double value,
                                   DamagedGm which, double weight) {
  CalibrationTarget t;
  t.name = loadcase + "." + damage_case + ".gm";
  t.value = value;
  t.weight = weight;
  t.compute = [loadcase, damage_case, which](const Ship& s) {
    const compartments::DamageResult r =
        damage_stability(s, s.loadcase(loadcase), s.damage_case(damage_case), gm_only_flooding_options());
    const bool ok = r.status != compartments::DamageStatus::sinks &&
                    r.status != compartments::DamageStatus::no_equilibrium;
    return ok ? damaged_gm(r, which) : std::numeric_limits<double>::quiet_NaN();
  };
  return t;
}

Ship apply_parameters(const Ship& base, const std::vector<CalibrationParameter>& parameters,
                      const std::vector<double>& values) {
  if (values.size() != parameters.size())
    throw InputError("calibration", "expected " + std::to_string(parameters.size()) + " values",
                     "give one value per parameter");
  Ship s = base;
  std::set<std::string> reshaped;
  for (std::size_t k = 0; k < parameters.size(); ++k) {
    parameters[k].apply(s, values[k]);
    if (!parameters[k].compartment.empty()) reshaped.insert(parameters[k].compartment);
  }
  for (const std::string& name : reshaped) {
    const std::size_t i = compartment_index(s, name, "calibration");
    compartments::Compartment& old = s.compartments[i];
    compartments::CompartmentDefinition d;
    d.name = old.name;
    d.region = old.region;
    d.type = old.type;
    d.where = "calibration of " + old.name;
    compartments::Compartment fresh = compartments::carve_compartment(s.hull, d);
    fresh.permeability = old.permeability;  // as the ship file resolved it
    const double scale = fresh.volume_m3 / old.volume_m3;
    for (LoadCase& lc : s.loadcases)
      for (auto& f : lc.condition.tanks)
        if (f.tank == i) f.volume_m3 = std::min(f.volume_m3 * scale, fresh.volume_m3);
    old = std::move(fresh);
  }
  for (LoadCase& lc : s.loadcases) resolve_totals(s, lc);
  return s;
}

std::vector<double> evaluate_targets(const Ship& ship, const std::vector<CalibrationTarget>& targets) {
  std::vector<double> out(targets.size(), std::numeric_limits<double>::quiet_NaN());
  parallel_for(targets.size(), 0, [&](std::size_t k) {
    try {
      out[k] = targets[k].compute(ship);
    } catch (const InputError&) {
      out[k] = std::numeric_limits<double>::quiet_NaN();
    }
  });
  return out;  // each slot written by exactly one thread: the same for any thread count
}

namespace {

struct Problem {
  const Ship* base;
  const std::vector<CalibrationParameter>* parameters;
  const std::vector<CalibrationTarget>* targets;
  int evaluations = 0;
  double best = std::numeric_limits<double>::infinity();
  std::vector<double> best_x;
};

// Residual of a target that could not be computed: large against any GM or draft, finite for BOBYQA.
constexpr double kFailedResidual = 1e3;

double objective(unsigned n, const double* x, double*, void* data) {
  Problem& p = *static_cast<Problem*>(data);
  ++p.evaluations;
  const std::vector<double> values(x, x + n);
  double sum = 0.0;
  try {
    const Ship s = apply_parameters(*p.base, *p.parameters, values);
    const std::vector<double> c = evaluate_targets(s, *p.targets);
    for (std::size_t k = 0; k < c.size(); ++k) {
      const double r = std::isfinite(c[k]) ? c[k] - (*p.targets)[k].value : kFailedResidual;
      sum += (*p.targets)[k].weight * r * r;
    }
  } catch (const InputError&) {
    sum = kFailedResidual * kFailedResidual * static_cast<double>(p.targets->size());
  }
  if (sum < p.best) {
    p.best = sum;
    p.best_x = values;
  }
  return sum;
}

}  // namespace

void CalibrationOptions::validate() const {
  if (max_evaluations < 1 || max_evaluations > 1000000)
    throw InputError("calibration max_evaluations", "must lie in 1..1 000 000", "the default is 2000");
  if (!(x_tolerance_abs > 0) || !std::isfinite(x_tolerance_abs) || !(f_tolerance_abs > 0) ||
      !std::isfinite(f_tolerance_abs))
    throw InputError("calibration tolerances", "must be positive and finite",
                     "the defaults are 1e-5 and 1e-12");
  if (!(initial_step_fraction > 0 && initial_step_fraction <= 1))
    throw InputError("calibration initial_step_fraction", "must lie in (0, 1]", "the default is 0.1");
}

CalibrationResult calibrate(const Ship& base, const std::vector<CalibrationParameter>& parameters,
                            const std::vector<CalibrationTarget>& targets,
                            const CalibrationOptions& options) {
  options.validate();
  if (parameters.empty()) throw InputError("calibration", "no parameters", "give at least one parameter");
  if (targets.empty()) throw InputError("calibration", "no targets", "give at least one target");
  std::vector<double> lo, hi, x, step;
  for (const auto& p : parameters) {
    if (!(p.lower < p.upper) || !std::isfinite(p.lower) || !std::isfinite(p.upper))
      throw InputError("calibration parameter " + p.name, "empty or non-finite bounds", "give lower < upper");
    if (!(p.start >= p.lower && p.start <= p.upper))
      throw InputError("calibration parameter " + p.name,
                       "start " + std::to_string(p.start) + " lies outside [" + std::to_string(p.lower) +
                           ", " + std::to_string(p.upper) + "]",
                       "move the start or widen the bounds");
    lo.push_back(p.lower);
    hi.push_back(p.upper);
    x.push_back(p.start);
    step.push_back(options.initial_step_fraction * (p.upper - p.lower));
  }
  const unsigned n = static_cast<unsigned>(parameters.size());
  Problem prob{&base, &parameters, &targets, 0, std::numeric_limits<double>::infinity(), {}};
  nlopt_opt opt = nlopt_create(NLOPT_LN_BOBYQA, n);
  nlopt_set_lower_bounds(opt, lo.data());
  nlopt_set_upper_bounds(opt, hi.data());
  nlopt_set_min_objective(opt, objective, &prob);
  nlopt_set_xtol_abs1(opt, options.x_tolerance_abs);
  nlopt_set_ftol_abs(opt, options.f_tolerance_abs);
  nlopt_set_maxeval(opt, options.max_evaluations);
  nlopt_set_initial_step(opt, step.data());
  double f = 0.0;
  const nlopt_result res = nlopt_optimize(opt, x.data(), &f);
  nlopt_destroy(opt);

  CalibrationResult r;
  r.evaluations = prob.evaluations;
  if (res == NLOPT_MAXEVAL_REACHED) {
    r.status = CalibrationStatus::max_evaluations;
    r.message = "stopped after " + std::to_string(options.max_evaluations) + " evaluations";
  } else if (res > 0) {
    r.status = CalibrationStatus::converged;
  } else {
    r.status = CalibrationStatus::failed;
    r.message = "NLopt returned " + std::to_string(static_cast<int>(res));
  }
  r.values = prob.best_x.empty() ? x : prob.best_x;
  r.ship = apply_parameters(base, parameters, r.values);
  r.computed = evaluate_targets(*r.ship, targets);
  for (std::size_t k = 0; k < targets.size(); ++k) {
    r.residual.push_back(r.computed[k] - targets[k].value);
    const double e = std::isfinite(r.residual[k]) ? r.residual[k] : kFailedResidual;
    r.weighted_sum_of_squares += targets[k].weight * e * e;
  }
  return r;
}

}  // namespace floodline::engine

namespace floodline::engine {

CalibrationParameter make_parameter(const Ship& ship, const ParameterSpec& spec) {
  CalibrationParameter p = spec.compartment.empty()
                               ? tank_fill(ship, spec.loadcase, spec.tank, spec.lower, spec.upper)
                               : compartment_face(ship, spec.compartment, spec.face, spec.lower, spec.upper);
  const double slack = 1e-9 * (p.upper - p.lower);  // a fitted face sits on its bound up to round-off
  if (p.start >= p.lower - slack && p.start <= p.upper + slack)
    p.start = std::clamp(p.start, p.lower, p.upper);
  if (!(p.start >= p.lower && p.start <= p.upper)) {
    if (!spec.compartment.empty())
      throw InputError(spec.where,
                       "the face " + p.name + " is at " + std::to_string(p.start) + ", outside its bounds [" +
                           std::to_string(p.lower) + ", " + std::to_string(p.upper) + "]",
                       "move the face in the ship file or widen the bounds");
    p.start = std::clamp(p.start, p.lower, p.upper);
  }
  return p;
}

CalibrationTarget make_target(const TargetSpec& spec, DamagedGm which) {
  return spec.damage_case.empty()
             ? intact_gm_target(spec.loadcase, spec.gm_m, spec.weight)
             : damage_gm_target(spec.loadcase, spec.damage_case, spec.gm_m, which, spec.weight);
}

PlanOutcome run_calibration_plan(const Ship& ship, const CalibrationPlan& plan, bool evaluate_only,
                                 const std::function<void(const GroupOutcome&)>& progress) {
  PlanOutcome out;
  Ship current = ship;
  if (!evaluate_only) {
    for (int sweep = 1; sweep <= plan.sweeps; ++sweep) {
      for (const CalibrationGroup& g : plan.groups) {
        std::vector<CalibrationParameter> params;
        for (const auto& ps : g.parameters) params.push_back(make_parameter(current, ps));
        std::vector<CalibrationTarget> targets;
        for (const auto& ts : g.targets) targets.push_back(make_target(ts, plan.damaged_gm));
        CalibrationResult r = calibrate(current, params, targets, plan.options);
        current = std::move(*r.ship);
        GroupOutcome o{g.name, sweep, r.status, r.evaluations, r.weighted_sum_of_squares};
        out.groups.push_back(o);
        if (progress) progress(o);
      }
    }
  }
  for (const CalibrationGroup& g : plan.groups) {
    for (const auto& ps : g.parameters) {
      ParameterSpec loose = ps;  // report where the value is, even if a ship file moved it off its bounds
      loose.lower = -std::numeric_limits<double>::max();
      loose.upper = std::numeric_limits<double>::max();
      const CalibrationParameter p =
          ps.compartment.empty()
              ? tank_fill(current, ps.loadcase, ps.tank, 0.0, 1.0)
              : compartment_face(current, ps.compartment, ps.face, loose.lower, loose.upper);
      out.parameters.emplace_back(p.name, p.start);
    }
    std::vector<CalibrationTarget> targets;
    for (const auto& ts : g.targets) targets.push_back(make_target(ts, plan.damaged_gm));
    const std::vector<double> c = evaluate_targets(current, targets);
    for (std::size_t k = 0; k < targets.size(); ++k)
      out.targets.push_back({g.name, targets[k].name, targets[k].value, c[k]});
  }
  out.ship = std::move(current);
  return out;
}

}  // namespace floodline::engine
