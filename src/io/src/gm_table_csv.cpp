#include "floodline/io/gm_table.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "floodline/base/error.hpp"
#include "text_detail.hpp"

namespace floodline::io {

using dynamics::GmTable;

namespace {
double number(const std::string& s, const std::string& where) {
  double v = 0;
  if (!io::parse_finite(s, &v))
    throw InputError(where, "'" + printable_excerpt(s) + "' is not a number", "write GM in metres");
  return v;
}
}  // namespace

GmTable read_gm_table(const std::string& path) {
  std::ifstream in = open_text_file(path, "GM table");
  std::string line;
  int line_no = 0;
  if (!read_line(in, line, path))
    throw InputError(path, "the GM table is empty", "see tables/table5_gm_damage.csv");
  strip_bom(line);
  ++line_no;
  const auto header = io::split_csv(line);
  if (header.size() < 3 || header[0] != "case" || header[1] != "compartment")
    throw InputError(path + ":1", "the header must be case,compartment,LC1,...",
                     "name the columns like Table 5");
  GmTable t;
  t.loadcases.assign(header.begin() + 2, header.end());
  bool intact = false;
  while (read_line(in, line, path)) {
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

std::string gm_table_csv(const GmTable& t) {
  std::ostringstream s;
  s.precision(10);
  s << "case,compartment";
  for (const auto& l : t.loadcases) s << "," << l;
  s << "\nIntact,";
  for (double g : t.intact_gm_m) s << "," << g;
  s << "\n";
  for (const auto& r : t.rows) {
    s << r.damage_case << "," << r.compartment;
    for (double g : r.gm_m) s << "," << g;
    s << "\n";
  }
  return s.str();
}

}  // namespace floodline::io
