#pragma once
// The study page of a design study: the attained index and the partial indices against each parameter
// (gnuplot SVG, embedded), the table of points and the optimum. Written as DIR/study.html with its figures
// under DIR/figures and their data under DIR/data.
#include <string>
#include <vector>

#include "floodline/engine/ship.hpp"
#include "floodline/engine/study.hpp"

namespace floodline::report {

// `best`: the optimum of `floodline optimise` (nullptr for a sweep). Throws std::runtime_error when gnuplot
// is missing or fails.
void write_study_page(const std::string& dir, const engine::Ship& ship, const engine::Study& study,
                      const engine::StudyPoint& base, const std::vector<engine::StudyPoint>& points,
                      const engine::StudyPoint* best, const std::string& gnuplot = "gnuplot");

}  // namespace floodline::report
