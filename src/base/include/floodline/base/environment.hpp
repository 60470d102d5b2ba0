#pragma once
// The physical constants of a calculation, passed explicitly (conventions.md §6; interfaces.md: sea water
// 1.025 t/m³, g = 9.80665 m/s²).
namespace floodline {

struct Environment {
  double water_density_t_per_m3 = 1.025;
  double gravity_m_per_s2 = 9.80665;
  void validate() const;  // throws InputError if density or g is not positive and finite
};

}  // namespace floodline
