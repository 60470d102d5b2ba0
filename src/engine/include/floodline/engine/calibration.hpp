#pragma once
// Calibration: fit unpublished parts of a ship (compartment bounds, tank fills, anything a function can set)
// so that computed quantities (any function of the ship) match given values. Bounded least squares,
//   minimise Σ_i w_i (f_i(p) − v_i)²  subject to  lower ≤ p ≤ upper,
// by NLopt's BOBYQA (derivative-free: the quantities come from equilibria that are smooth but costly to
// differentiate). Deterministic: same problem, same result.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "floodline/engine/analysis.hpp"
#include "floodline/engine/ship.hpp"

namespace floodline::engine {

// A parameter: a value within bounds that `apply` writes into a copy of the ship. `compartment` names the
// compartment whose geometry it changes (empty for anything else): after all parameters are applied, each
// such compartment is carved again once, its tank fills keeping their fractions, and every simple-form load
// case is resolved again (resolve_totals) so its displacement, centre and targets still hold.
struct CalibrationParameter {
  std::string name;
  double lower = 0.0, upper = 0.0, start = 0.0;
  std::function<void(Ship&, double)> apply;
  std::string compartment;
};

// A target: a computed quantity of the ship and the value it should have.
struct CalibrationTarget {
  std::string name;
  double value = 0.0;
  double weight = 1.0;
  std::function<double(const Ship&)> compute;
};

enum class BoxFace { x_min, x_max, y_min, y_max, z_min, z_max };
const char* to_string(BoxFace f);
double& box_face(compartments::Box& b, BoxFace f);  // the coordinate of that face

// One face of a box compartment's region, between lower and upper (m); starts where it is.
CalibrationParameter compartment_face(const Ship& ship, const std::string& compartment, BoxFace face,
                                      double lower, double upper);
// The fill fraction of a tank in a load case (the tank is added to the load case if it is not in it);
// starts at its present fill. `density_t_per_m3` is used when the tank is added.
CalibrationParameter tank_fill(const Ship& ship, const std::string& loadcase, const std::string& tank,
                               double lower, double upper, double density_t_per_m3 = 1.025);

CalibrationTarget intact_gm_target(const std::string& loadcase, double value, double weight = 1.0);
CalibrationTarget damage_gm_target(const std::string& loadcase, const std::string& damage_case, double value,
                                   DamagedGm which, double weight = 1.0);

struct CalibrationOptions {
  int max_evaluations = 2000;
  double x_tolerance_abs = 1e-5;       // on each parameter
  double f_tolerance_abs = 1e-12;      // on the weighted sum of squares
  double initial_step_fraction = 0.1;  // BOBYQA's first trust radius, as a fraction of each parameter's range
  void validate()
      const;  // throws InputError: evaluations outside 1..1e6, tolerances not positive, step not in (0, 1]
};

enum class CalibrationStatus { converged, max_evaluations, failed };
const char* to_string(CalibrationStatus s);

struct CalibrationResult {
  CalibrationStatus status = CalibrationStatus::failed;
  std::string message;
  std::vector<double> values;    // fitted parameters, in the problem's order
  std::vector<double> computed;  // targets at the fitted parameters
  std::vector<double> residual;  // computed − value
  double weighted_sum_of_squares = 0.0;
  int evaluations = 0;
  std::optional<Ship> ship;  // the ship with the fitted parameters applied
};

// Applies `values` to a copy of `base` (then re-carves and re-resolves as described above).
Ship apply_parameters(const Ship& base, const std::vector<CalibrationParameter>& parameters,
                      const std::vector<double>& values);

// Fits the parameters. Throws InputError for bounds that are empty or a start outside them; a target that
// cannot be computed at some trial point (the ship sinks, a tank is overfilled) counts as a large residual.
CalibrationResult calibrate(const Ship& base, const std::vector<CalibrationParameter>& parameters,
                            const std::vector<CalibrationTarget>& targets,
                            const CalibrationOptions& options = {});

// Evaluates the targets on a ship without fitting anything.
std::vector<double> evaluate_targets(const Ship& ship, const std::vector<CalibrationTarget>& targets);

// A calibration plan (the file `floodline calibrate` reads): groups of parameters and targets fitted one
// group after another, the whole sequence repeated `sweeps` times (block coordinate descent: each group sees
// the others' latest values). Parameters are described, not built, so that each sweep starts them where the
// previous one left them.
struct ParameterSpec {
  std::string compartment;  // a face of this compartment's box ...
  BoxFace face = BoxFace::x_min;
  std::string loadcase, tank;  // ... or the fill fraction of this tank in this load case
  double lower = 0.0, upper = 0.0;
  std::string where;  // file:line for messages
};
struct TargetSpec {
  std::string loadcase;
  std::string damage_case;  // empty: the intact GM
  double gm_m = 0.0;
  double weight = 1.0;
  std::string where;
};
struct CalibrationGroup {
  std::string name;
  std::vector<ParameterSpec> parameters;
  std::vector<TargetSpec> targets;
};
struct CalibrationPlan {
  DamagedGm damaged_gm = DamagedGm::lost_buoyancy;
  int sweeps = 1;
  CalibrationOptions options;
  std::vector<CalibrationGroup> groups;
};
CalibrationParameter make_parameter(const Ship& ship, const ParameterSpec& spec);
CalibrationTarget make_target(const TargetSpec& spec, DamagedGm which);

struct GroupOutcome {
  std::string name;
  int sweep = 0;
  CalibrationStatus status = CalibrationStatus::failed;
  int evaluations = 0;
  double weighted_sum_of_squares = 0.0;
};
struct TargetOutcome {
  std::string group, name;
  double value = 0.0, computed = 0.0;
};
struct PlanOutcome {
  std::vector<GroupOutcome> groups;                        // in the order they ran
  std::vector<std::pair<std::string, double>> parameters;  // final values, in the plan's order
  std::vector<TargetOutcome> targets;                      // at the final values
  std::optional<Ship> ship;
};
// Runs the plan; `evaluate_only` computes the targets on the ship as it is. `progress` (optional) is told
// each group as it finishes.
PlanOutcome run_calibration_plan(const Ship& ship, const CalibrationPlan& plan, bool evaluate_only,
                                 const std::function<void(const GroupOutcome&)>& progress = {});

}  // namespace floodline::engine
