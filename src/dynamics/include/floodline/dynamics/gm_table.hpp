#pragma once
// GM per load case and damage case (a table shaped like the reference study's Table 5, or computed by the
// damage engine) and the parametric-excitation amplitude γ that each damage adds (the study's Table 7).
#include <string>
#include <vector>

namespace floodline::dynamics {

struct GmTable {
  std::vector<std::string> loadcases;  // LC1..LCn
  std::vector<double> intact_gm_m;     // per load case
  struct Row {
    std::string damage_case, compartment;
    std::vector<double> gm_m;  // per load case
  };
  std::vector<Row> rows;
};

struct GammaCase {
  std::string damage_case, compartment;
  double gm_m = 0.0, gamma = 0.0;
};
struct GammaLoadcase {
  std::string loadcase;
  double gm_intact_m = 0.0;
  std::vector<GammaCase> cases;
  GammaCase max;  // the largest γ (the first such row on a tie)
};

// γ = α·|GM_intact − GM_damaged|/GM_intact for every cell, with the maximum per load case.
std::vector<GammaLoadcase> gamma_maxima(const GmTable& table, double alpha);

}  // namespace floodline::dynamics
