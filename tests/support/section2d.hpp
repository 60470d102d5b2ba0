#pragma once
// Independent 2-D reference for prismatic bodies: a rectangle clipped by a heeled line, the line found for a
// given area by bisection. Used to check 3-D results (box hull, rectangular tanks) without the 3-D code.
#include <cmath>
#include <vector>

namespace floodline::testing {

struct Pt {
  double y, z;
};

// Part of rectangle [y0, y1] x [z0, z1] with sin(h)·y + cos(h)·z < c.
inline std::vector<Pt> clip_rectangle(double y0, double y1, double z0, double z1, double heel, double c) {
  const std::vector<Pt> rect = {{y0, z0}, {y1, z0}, {y1, z1}, {y0, z1}};
  const double sh = std::sin(heel), ch = std::cos(heel);
  std::vector<Pt> out;
  for (std::size_t i = 0; i < rect.size(); ++i) {
    const Pt a = rect[i], b = rect[(i + 1) % rect.size()];
    const double ha = sh * a.y + ch * a.z - c, hb = sh * b.y + ch * b.z - c;
    if (ha < 0) out.push_back(a);
    if ((ha < 0) != (hb < 0)) {
      const double s = ha / (ha - hb);
      out.push_back({a.y + s * (b.y - a.y), a.z + s * (b.z - a.z)});
    }
  }
  return out;
}

inline void polygon_area_centroid(const std::vector<Pt>& p, double* area, Pt* centroid) {
  double a = 0, sy = 0, sz = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Pt u = p[i], v = p[(i + 1) % p.size()];
    const double cr = u.y * v.z - v.y * u.z;
    a += cr;
    sy += (u.y + v.y) * cr;
    sz += (u.z + v.z) * cr;
  }
  *area = 0.5 * a;
  *centroid = a != 0 ? Pt{sy / (3 * a), sz / (3 * a)} : Pt{0, 0};
}

// Centroid of the part of the rectangle below a heeled line that holds `area`.
inline Pt heeled_centroid(double y0, double y1, double z0, double z1, double heel, double area) {
  double lo = -1e3, hi = 1e3, a = 0;
  Pt c{};
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    polygon_area_centroid(clip_rectangle(y0, y1, z0, z1, heel, mid), &a, &c);
    (a < area ? lo : hi) = mid;
  }
  polygon_area_centroid(clip_rectangle(y0, y1, z0, z1, heel, 0.5 * (lo + hi)), &a, &c);
  return c;
}

// Righting lever of a prismatic body: -(B - G)·e_T with e_T = (cos h, -sin h) in (y, z).
inline double lever(const Pt& b, const Pt& g, double heel) {
  return -((b.y - g.y) * std::cos(heel) - (b.z - g.z) * std::sin(heel));
}

}  // namespace floodline::testing
