#pragma once
// Calibration plans (YAML; docs/calibration.md), the file `floodline calibrate` reads.
#include <string>

#include "floodline/engine/calibration.hpp"

namespace floodline::io {

// Reads a plan and checks every name against the ship. Throws InputError naming the file, line and key.
engine::CalibrationPlan read_calibration_plan(const std::string& path, const engine::Ship& ship);

}  // namespace floodline::io
