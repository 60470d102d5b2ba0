#pragma once
// Intermediate stages of flooding (SOLAS II-1/7-2.2) and cross-flooding (IMO Res. MSC.362(92), "Revised
// recommendation on a standard method for evaluating cross-flooding arrangements"): the equalisation-time
// formula, and s_intermediate taken over the stages of a progressive-flooding run.
#include <optional>
#include <string>

#include "floodline/compartments/progressive.hpp"
#include "floodline/regulations/solas_b1.hpp"

namespace floodline::regulations {

// MSC.362(92) §2.4: F = 1/√Σk, the dimensionless reduction of the speed through a cross-flooding device for
// the sum Σk of its loss coefficients (inlet, friction, bends, valves, outlet k = 1); not more than 1.
// Throws InputError for Σk <= 0.
double cross_flooding_reduction_factor(double sum_k);

// MSC.362(92) §2.1: time (s) from the commencement of cross-flooding to the final equilibrium, W (m³) of
// water crossing a device of section S (m²) and factor F, the head falling from h_i to h_f (m):
//   T_f = 2W / (S·F·√(2g·h_i)) · (1 − √(h_f/h_i)) / (1 − h_f/h_i),
// the closed form of dW/dt = S·F·√(2g·h) with the head falling linearly in the volume crossed; at h_f = 0,
// 2W/(S·F·√(2g·h_i)). Throws InputError for non-positive W, S, F or h_i, or h_f outside [0, h_i).
double cross_flooding_time_s(double water_m3, double area_m2, double reduction_factor, double head_initial_m,
                             double head_final_m, double gravity_m_per_s2 = 9.80665);

// Reg. 7-2.2: the longest equalisation allowed where cross-flooding fittings are required.
inline constexpr double kMaxEqualisationTime_s = 600.0;

struct IntermediateAssessment {
  double s_intermediate = 1.0;                // least over the intermediate stages (1 when there are none)
  int governing_stage = -1;                   // index into the run's stages, −1: none governs
  std::optional<double> equalisation_time_s;  // from the run, when it has cross-flooding devices
  std::string reason;                         // why s_intermediate is below 1, for the report
};

// Reg. 7-2.2 over the stages of `run` (every stage but the last, the final): s_intermediate = [(GZmax/0.05)·
// (Range/7)]^¼ of each, 0 where the heel exceeds 15° (passenger) or 30° (cargo), and the least taken. A run
// that sinks, capsizes or does not converge gives 0. Where the run has cross-flooding openings, an
// equalisation that does not end within 10 minutes (or within the run) gives 0.
IntermediateAssessment assess_intermediate_stages(const compartments::ProgressiveFlooding& run,
                                                  ShipType type);

}  // namespace floodline::regulations
