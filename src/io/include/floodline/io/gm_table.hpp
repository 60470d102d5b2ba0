#pragma once
// GM tables as CSV, shaped like the reference study's Table 5: header `case,compartment,LC1,...,LCn`, first
// data row `Intact`.
#include <string>

#include "floodline/dynamics/gm_table.hpp"

namespace floodline::io {

// Throws InputError naming the file, line and column for a missing intact row, a non-numeric or
// non-positive intact cell, a ragged row.
dynamics::GmTable read_gm_table(const std::string& path);

// The table in the layout read_gm_table reads (NaN cells print as nan).
std::string gm_table_csv(const dynamics::GmTable& table);

}  // namespace floodline::io
