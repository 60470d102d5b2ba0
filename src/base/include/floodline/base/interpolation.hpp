#pragma once
// Linear interpolation shared by every curve the engine scans (GZ, levers, heights).
namespace floodline {

// The x at which the straight line through (x0, y0) and (x1, y1) crosses zero (y0 and y1 of opposite signs,
// or y0 = 0): the vanishing angle between two GZ points, the immersion of an opening between two heels.
inline double zero_crossing(double x0, double y0, double x1, double y1) {
  return x0 + (x1 - x0) * y0 / (y0 - y1);
}

}  // namespace floodline
