#pragma once
// The constants every layer needs, once. Physical constants (g, ρ) are not here: they are passed in an
// Environment (conventions.md §6).
namespace floodline {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kDegPerRad = 57.295779513082320876798;  // 180/π
inline constexpr double kRadPerDeg = 0.017453292519943295769;   // π/180

}  // namespace floodline
