#pragma once
// Mathieu parameters of a ship (the study's Eq. 2–8): from the displacement, the GM and its variation, the
// roll inertia (k_xx and the added inertia A44(ω)) and the damping (ζ or B44(ω)).
#include <optional>
#include <vector>

#include "floodline/dynamics/floquet.hpp"

namespace floodline::dynamics {

// A coefficient tabulated against frequency, interpolated linearly (held constant beyond the ends).
struct FrequencyTable {
  std::vector<double> omega_rad_s, value;
  bool empty() const { return omega_rad_s.empty(); }
  double at(double omega) const;
};

struct RollProperties {
  double kxx_m = 0.0;                 // roll radius of gyration (dry)
  FrequencyTable added_inertia_t_m2;  // A44(ω); empty: none
  std::optional<double> zeta;         // damping ratio, or
  FrequencyTable damping_t_m2_per_s;  // B44(ω)
  void validate() const;              // throws InputError
};

struct ShipMathieu {
  double omega_m_rad_s = 0.0;  // ω_m = √(g·Δ·GM_m / (Δ·k² + A44))
  MathieuParameters params;    // α = (ω_m/ω)², γ = α·GM_a/GM_m, μ = 2ζω_m/ω or B44/((I + A44)·ω)
};

ShipMathieu mathieu_from_ship(double displacement_t, double gm_mean_m, double gm_amplitude_m,
                              const RollProperties& roll, double omega_rad_s,
                              double gravity_m_per_s2 = 9.80665);

}  // namespace floodline::dynamics
