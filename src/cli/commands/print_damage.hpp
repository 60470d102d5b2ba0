#pragma once
// Human tables shared by the gz and damage commands.
#include <vector>

#include "floodline/compartments/flooding.hpp"
#include "floodline/hull/equilibrium.hpp"

namespace floodline::cli {

void print_gz_table(const std::vector<hull::GzPoint>& points, double sign);
void print_damage(const compartments::DamageResult& r);

}  // namespace floodline::cli
