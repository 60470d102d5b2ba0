#pragma once
// Analyses that the command line and library users run on a ship.
#include <string>
#include <vector>

#include "floodline/engine/ship.hpp"

namespace floodline::engine {

// "A:STEP:B" -> A, A+STEP, ..., up to B (inclusive within 1e-9 of a step); a single number -> one value.
// Throws InputError naming `option` on malformed text, a zero step, a step of the wrong sign or more than
// 100 000 values.
std::vector<double> parse_range(const std::string& text, const std::string& option);

// The hydrostatic table at the given drafts, one heel and one trim.
std::vector<hull::Hydrostatics> hydrostatic_table(const Ship& ship, const std::vector<double>& drafts_m,
                                                  double heel_deg, double trim_m);

// Intact equilibrium and the free-trim GZ curve of a load case at the given heels (degrees, absolute).
struct IntactStability {
  std::string loadcase;
  hull::Equilibrium equilibrium;
  hull::GzCurve gz;
};
IntactStability intact_stability(const Ship& ship, const LoadCase& lc, const std::vector<double>& heels_deg);

// The intact condition of a load case: displacement, centre of gravity, free-surface moment, equilibrium.
compartments::LoadingSummary loading_summary(const Ship& ship, const LoadCase& lc);

// A damage case of the ship file, flooded from a load case.
compartments::DamageResult damage_stability(const Ship& ship, const LoadCase& lc,
                                            const compartments::DamageCase& dc,
                                            const compartments::FloodingOptions& options = {});

constexpr double kDegPerRad = 57.295779513082320876798;
constexpr double kRadPerDeg = 1.0 / kDegPerRad;

}  // namespace floodline::engine
