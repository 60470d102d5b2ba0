#include "floodline/engine/dynamics/gm_table.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "../io/text.hpp"
#include "floodline/engine/dynamics/floquet.hpp"
#include "floodline/hull/error.hpp"

namespace floodline::engine::dynamics {

namespace {
double number(const std::string& s, const std::string& where) {
  double v = 0;
  if (!io::parse_finite(s, &v)) throw InputError(where, "'" + s + "' is not a number", "write GM in metres");
  return v;
}
}  // namespace

GmTable read_gm_table(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw InputError(path, "GM table does not exist", "check the path");
  std::ifstream in(path);
  std::string line;
  int line_no = 0;
  if (!std::getline(in, line))
    throw InputError(path, "the GM table is empty", "see tables/table5_gm_damage.csv");
  ++line_no;
  const auto header = io::split_csv(line);
  if (header.size() < 3 || header[0] != "case" || header[1] != "compartment")
    throw InputError(path + ":1", "the header must be case,compartment,LC1,...",
                     "name the columns like Table 5");
  GmTable t;
  t.loadcases.assign(header.begin() + 2, header.end());
  bool intact = false;
  while (std::getline(in, line)) {
    ++line_no;
    if (io::split_csv(line).empty() || (io::split_csv(line).size() == 1 && io::split_csv(line)[0].empty()))
      continue;
    const auto c = io::split_csv(line);
    const std::string where = path + ":" + std::to_string(line_no);
    if (c.size() != header.size())
      throw InputError(
          where, "expected " + std::to_string(header.size()) + " cells, found " + std::to_string(c.size()),
          "give one GM per load case");
    std::vector<double> gm;
    for (std::size_t k = 2; k < c.size(); ++k)
      gm.push_back(number(c[k], where + " (column " + header[k] + ")"));
    if (!intact) {
      if (c[0] != "Intact")
        throw InputError(where, "the first row must be the intact GMs (case 'Intact')",
                         "put the Intact row first");
      for (std::size_t k = 0; k < gm.size(); ++k)
        if (!(gm[k] > 0))
          throw InputError(where + " (column " + header[k + 2] + ")", "intact GM must be positive",
                           "check the value");
      t.intact_gm_m = gm;
      intact = true;
      continue;
    }
    t.rows.push_back({c[0], c[1], gm});
  }
  if (!intact) throw InputError(path, "no Intact row", "add the intact GMs as the first row");
  return t;
}

std::vector<GammaLoadcase> gamma_maxima(const GmTable& t, double alpha) {
  if (!(alpha > 0) || !std::isfinite(alpha))
    throw InputError("--alpha", "must be positive", "e.g. --alpha 3.783");
  std::vector<GammaLoadcase> out;
  for (std::size_t k = 0; k < t.loadcases.size(); ++k) {
    GammaLoadcase lc;
    lc.loadcase = t.loadcases[k];
    lc.gm_intact_m = t.intact_gm_m[k];
    for (const auto& row : t.rows) {
      GammaCase g{row.damage_case, row.compartment, row.gm_m[k],
                  gamma_from_gm(alpha, lc.gm_intact_m, row.gm_m[k])};
      if (lc.cases.empty() || g.gamma > lc.max.gamma) lc.max = g;
      lc.cases.push_back(g);
    }
    out.push_back(lc);
  }
  return out;
}

}  // namespace floodline::engine::dynamics
