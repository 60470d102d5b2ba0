#include "floodline/regulations/intermediate.hpp"

#include <cmath>
#include <sstream>

#include "floodline/base/constants.hpp"
#include "floodline/base/error.hpp"

namespace floodline::regulations {

namespace fc = compartments;

// MSC.362(92) §2.4.
double cross_flooding_reduction_factor(double sum_k) {
  if (!(sum_k > 0.0) || !std::isfinite(sum_k))
    throw InputError("cross-flooding loss coefficients", "their sum must be positive",
                     "add the inlet, friction, bend, valve and outlet (k = 1) losses");
  return std::min(1.0, 1.0 / std::sqrt(sum_k));
}

// MSC.362(92) §2.1.
double cross_flooding_time_s(double w, double s, double f, double hi, double hf, double g) {
  if (!(w > 0.0) || !(s > 0.0) || !(f > 0.0) || !(hi > 0.0))
    throw InputError("cross-flooding time", "water, section, factor and initial head must be positive",
                     "give W, S, F and h_i > 0");
  if (!(hf >= 0.0 && hf < hi))
    throw InputError("cross-flooding time", "the final head must lie in [0, h_i)", "give 0 <= h_f < h_i");
  const double ratio = hf / hi;
  return 2.0 * w / (s * f * std::sqrt(2.0 * g * hi)) * (1.0 - std::sqrt(ratio)) / (1.0 - ratio);
}

// SOLAS II-1/7-2.2 (with MSC.362(92) for the equalisation time).
IntermediateAssessment assess_intermediate_stages(const fc::ProgressiveFlooding& run, ShipType type) {
  IntermediateAssessment a;
  a.equalisation_time_s = run.equalisation_time_s;
  if (run.status == fc::ProgressiveStatus::sinks || run.status == fc::ProgressiveStatus::capsizes ||
      run.status == fc::ProgressiveStatus::not_converged) {
    a.s_intermediate = 0.0;
    a.governing_stage = static_cast<int>(run.stages.size()) - 1;
    a.reason = std::string("the flooding ") + fc::to_string(run.status) + ": " + run.message;
    return a;
  }
  constexpr double kRad = kDegPerRad;
  for (std::size_t k = 0; k + 1 < run.stages.size(); ++k) {
    const fc::DamageResult& r = run.stages[k].result;
    const double heel = std::abs(r.equilibrium.attitude.heel_rad) * kRad;
    const double s = r.status == fc::DamageStatus::survives
                         ? s_intermediate(r.gz_max_m, r.range_rad * kRad, heel, type)
                         : 0.0;
    if (s < a.s_intermediate) {
      a.s_intermediate = s;
      a.governing_stage = static_cast<int>(k);
      std::ostringstream why;
      why << "stage '" << run.stages[k].label << "' (t = " << run.stages[k].time_s << " s): ";
      if (r.status != fc::DamageStatus::survives)
        why << fc::to_string(r.status);
      else
        why << "heel " << heel << "°, GZmax " << r.gz_max_m << " m, range " << r.range_rad * kRad << "°";
      a.reason = why.str();
    }
  }
  if (run.has_cross_flooding &&
      (!run.equalisation_time_s || *run.equalisation_time_s > kMaxEqualisationTime_s)) {
    a.s_intermediate = 0.0;
    std::ostringstream why;
    if (run.equalisation_time_s)
      why << "cross-flooding takes " << *run.equalisation_time_s << " s, more than 10 minutes (Reg. 7-2.2)";
    else
      why << "cross-flooding had not ended when the run stopped at " << run.end_time_s << " s (Reg. 7-2.2)";
    a.reason = why.str();
  }
  return a;
}

}  // namespace floodline::regulations
