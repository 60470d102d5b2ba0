#include "floodline/base/environment.hpp"

#include <cmath>

#include "floodline/base/error.hpp"

namespace floodline {

void Environment::validate() const {
  if (!(water_density_t_per_m3 > 0) || !std::isfinite(water_density_t_per_m3))
    throw InputError("water_density_t_per_m3", "must be a positive number", "sea water is 1.025 t/m³");
  if (!(gravity_m_per_s2 > 0) || !std::isfinite(gravity_m_per_s2))
    throw InputError("gravity_m_per_s2", "must be a positive number", "standard gravity is 9.80665 m/s²");
}

}  // namespace floodline
