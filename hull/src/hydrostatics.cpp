#include "floodline/hull/hydrostatics.hpp"

#include <cmath>
#include <limits>

#include "floodline/hull/error.hpp"
#include "moments.hpp"

namespace floodline::hull {

void Environment::validate() const {
  if (!(water_density_t_per_m3 > 0) || !std::isfinite(water_density_t_per_m3))
    throw InputError("water_density_t_per_m3", "must be a positive number", "sea water is 1.025 t/m³");
  if (!(gravity_m_per_s2 > 0) || !std::isfinite(gravity_m_per_s2))
    throw InputError("gravity_m_per_s2", "must be a positive number", "standard gravity is 9.80665 m/s²");
}

const char* to_string(HydrostaticsStatus s) {
  switch (s) {
    case HydrostaticsStatus::floating: return "floating";
    case HydrostaticsStatus::submerged: return "submerged";
    case HydrostaticsStatus::dry: return "dry";
  }
  return "unknown";
}

Eigen::Vector3d attitude_normal(double heel_rad, double trim_angle_rad) {
  const double st = std::sin(trim_angle_rad), ct = std::cos(trim_angle_rad);
  return {st, ct * std::sin(heel_rad), ct * std::cos(heel_rad)};
}

Attitude to_attitude(const Waterplane& wp, const HullParticulars& hp) {
  // Plane z = T - s (x - x_ref) - y tan h, s = trim/Lpp: normal ∝ (s cos h, sin h, cos h).
  Attitude a;
  a.heel_rad = wp.heel_rad;
  a.trim_angle_rad = std::atan(std::cos(wp.heel_rad) * wp.trim_m / hp.length_m);
  const Eigen::Vector3d n = attitude_normal(a.heel_rad, a.trim_angle_rad);
  a.offset_m = n.dot(Eigen::Vector3d(hp.x_reference_m, 0.0, wp.draft_m));
  return a;
}

bool to_waterplane(const Attitude& a, const HullParticulars& hp, Waterplane* wp) {
  const Eigen::Vector3d n = attitude_normal(a.heel_rad, a.trim_angle_rad);
  wp->heel_rad = a.heel_rad;
  if (std::abs(std::cos(a.heel_rad)) < 1e-9) {
    wp->draft_m = 0.0;
    wp->trim_m = 0.0;
    return false;
  }
  wp->draft_m = (a.offset_m - n[0] * hp.x_reference_m) / n[2];
  wp->trim_m = hp.length_m * std::tan(a.trim_angle_rad) / std::cos(a.heel_rad);
  return true;
}

namespace {

// Clips triangle (h = signed height above the plane at each corner) to h < 0 and adds the moments of the
// immersed part. A corner with h >= 0 counts as dry, so a vertex on the plane is treated the same way by
// every triangle that shares it and the clipped surface stays closed against the waterplane cap.
inline void add_immersed_part(detail::SurfaceMoments& acc, const detail::TriangleCorners& t, const double h[3]) {
  double poly[4][3];
  int n = 0;
  for (int v = 0; v < 3; ++v) {
    const int w = (v + 1) % 3;
    const bool wet_v = h[v] < 0.0, wet_w = h[w] < 0.0;
    if (wet_v) {
      for (int k = 0; k < 3; ++k) poly[n][k] = t.v[v][k];
      ++n;
    }
    if (wet_v != wet_w) {
      const double s = h[v] / (h[v] - h[w]);
      for (int k = 0; k < 3; ++k) poly[n][k] = t.v[v][k] + s * (t.v[w][k] - t.v[v][k]);
      ++n;
    }
  }
  for (int k = 1; k + 1 < n; ++k) detail::accumulate_triangle(acc, poly[0], poly[k], poly[k + 1]);
}

// Immersed surface moments in local coordinates (relative to hull.origin()); plane n·p = c_local.
void immersed_moments(const Hull& hull, const double n[3], double c_local, detail::SurfaceMoments& acc) {
  detail::clear(acc);
  const auto& nodes = hull.nodes();
  const auto& corners = hull.corners();
  const double an[3] = {std::abs(n[0]), std::abs(n[1]), std::abs(n[2])};
  std::int32_t stack[128];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const detail::MomentNode& node = nodes[static_cast<std::size_t>(stack[--top])];
    double hc = -c_local, r = 0.0;
    for (int k = 0; k < 3; ++k) {
      hc += n[k] * 0.5 * (node.box_min[k] + node.box_max[k]);
      r += an[k] * 0.5 * (node.box_max[k] - node.box_min[k]);
    }
    if (hc - r >= 0.0) continue;  // wholly dry
    if (hc + r < 0.0) {           // wholly immersed
      detail::add(acc, node.moments);
      continue;
    }
    if (node.count < 0) {
      stack[top++] = node.right;
      stack[top++] = node.first;
      continue;
    }
    for (std::int32_t i = node.first; i < node.first + node.count; ++i) {
      const detail::TriangleCorners& t = corners[static_cast<std::size_t>(i)];
      double h[3];
      for (int v = 0; v < 3; ++v) h[v] = n[0] * t.v[v][0] + n[1] * t.v[v][1] + n[2] * t.v[v][2] - c_local;
      if (h[0] >= 0.0 && h[1] >= 0.0 && h[2] >= 0.0) continue;
      if (h[0] < 0.0 && h[1] < 0.0 && h[2] < 0.0)
        detail::accumulate_triangle(acc, t.v[0], t.v[1], t.v[2]);
      else
        add_immersed_part(acc, t, h);
    }
  }
}

}  // namespace

ImmersedIntegrals integrate_immersed(const Hull& hull, const Eigen::Vector3d& normal, double offset_m) {
  const Eigen::Vector3d& o = hull.origin();
  const double n[3] = {normal[0], normal[1], normal[2]};
  const double c = offset_m - normal.dot(o);
  detail::SurfaceMoments m;
  immersed_moments(hull, n, c, m);

  // Contractions (divergence theorem over the immersed surface S closed by the waterplane cap; the fields
  // are chosen to vanish on the cap, or to give the cap integrals, see docs/hydrostatics-method.md):
  //   V            = ∫S h (n·N)                     with h = n·p - c
  //   ∫Ω h dV      = ∫S h²/2 (n·N)
  //   ∫Ω p_k dV    = ∫S p_k h (n·N) - n_k ∫Ω h dV
  //   ∫cap p_k     = -∫S (p_k - n_k h)(n·N)
  //   ∫cap p_k p_l = -∫S q_k q_l (n·N),  q = p - n h
  double na0 = 0.0, u[3] = {0, 0, 0};
  for (int j = 0; j < 3; ++j) na0 += n[j] * m.a0[j];
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 3; ++j) u[k] += m.m1[k][j] * n[j];
  constexpr int pa[6] = {0, 1, 2, 0, 0, 1};
  constexpr int pb[6] = {0, 1, 2, 1, 2, 2};
  Eigen::Matrix3d w;  // W_ab = ∫S p_a p_b (n·N)
  for (int s = 0; s < 6; ++s) {
    double v = 0.0;
    for (int j = 0; j < 3; ++j) v += m.m2[s][j] * n[j];
    w(pa[s], pb[s]) = v;
    w(pb[s], pa[s]) = v;
  }
  const Eigen::Vector3d nv(n[0], n[1], n[2]);
  const Eigen::Vector3d uv(u[0], u[1], u[2]);
  const double n_u = nv.dot(uv);
  const double volume = n_u - c * na0;
  const double h1 = 0.5 * (nv.dot(w * nv) - 2.0 * c * n_u + c * c * na0);
  const Eigen::Vector3d vol_moment = w * nv - c * uv - nv * h1;
  const double cap_area = -na0;
  const Eigen::Vector3d cap_moment = -uv + nv * volume;
  const Eigen::Matrix3d proj = Eigen::Matrix3d::Identity() - nv * nv.transpose();
  const Eigen::Vector3d pu = proj * uv;
  const Eigen::Matrix3d cap_second =
      -(proj * w * proj + c * (pu * nv.transpose() + nv * pu.transpose()) + (c * c * na0) * (nv * nv.transpose()));

  ImmersedIntegrals r;
  r.volume_m3 = volume;
  r.volume_moment_m4 = vol_moment + o * volume;
  r.waterplane_area_m2 = cap_area;
  r.waterplane_moment_m3 = cap_moment + o * cap_area;
  r.waterplane_second_m4 = cap_second + cap_moment * o.transpose() + o * cap_moment.transpose() +
                           cap_area * (o * o.transpose());
  r.wetted_area_m2 = m.area;
  return r;
}

namespace {

// Immersed area of the section at x_reference: 2-D divergence theorem over the section's boundary
// segments clipped to the water, with the field F = h·g/|g|² (g the in-section gradient of h), which is
// zero on the waterline chord and has unit divergence.
double midship_area(const Hull& hull, const Eigen::Vector3d& n, double offset_m) {
  const double gy = n[1], gz = n[2];
  const double g2 = gy * gy + gz * gz;
  if (g2 < 1e-24) return 0.0;
  const double base = n[0] * hull.particulars().x_reference_m - offset_m;
  double area = 0.0;
  for (const auto& s : hull.midship_section()) {
    const double h0 = base + gy * s.y0 + gz * s.z0;
    const double h1 = base + gy * s.y1 + gz * s.z1;
    if (h0 >= 0.0 && h1 >= 0.0) continue;
    const double flux = (gy * s.ny + gz * s.nz) / g2;  // (g·ν)·length / |g|²
    double hmean_fraction;                              // ∫ h ds / length over the wet part
    if (h0 < 0.0 && h1 < 0.0) {
      hmean_fraction = 0.5 * (h0 + h1);
    } else {
      const double wet_h = h0 < 0.0 ? h0 : h1;
      const double fraction = wet_h / (wet_h - (h0 < 0.0 ? h1 : h0));
      hmean_fraction = 0.5 * wet_h * fraction;
    }
    area += hmean_fraction * flux;
  }
  return area;
}

}  // namespace

Hydrostatics hydrostatics(const Hull& hull, const Waterplane& wp, const Environment& env) {
  const HullParticulars& hp = hull.particulars();
  const Attitude att = to_attitude(wp, hp);
  const Eigen::Vector3d n = attitude_normal(att.heel_rad, att.trim_angle_rad);
  const ImmersedIntegrals in = integrate_immersed(hull, n, att.offset_m);

  Hydrostatics h;
  h.waterplane = wp;
  const double scale_volume = hull.total_volume_m3();
  const double scale_area = hp.length_m * hp.breadth_m;
  if (in.volume_m3 <= 1e-14 * scale_volume) {
    h.status = HydrostaticsStatus::dry;
    return h;
  }
  h.status = in.waterplane_area_m2 <= 1e-14 * scale_area ? HydrostaticsStatus::submerged
                                                          : HydrostaticsStatus::floating;
  h.volume_m3 = in.volume_m3;
  h.displacement_t = in.volume_m3 * env.water_density_t_per_m3;
  const Eigen::Vector3d b = in.volume_moment_m4 / in.volume_m3;
  h.lcb_m = b[0];
  h.tcb_m = b[1];
  h.kb_m = b[2];
  h.wetted_area_m2 = in.wetted_area_m2;
  h.midship_area_m2 = midship_area(hull, n, att.offset_m);
  const double t = wp.draft_m;
  if (t > 0) h.cb = h.volume_m3 / (hp.length_m * hp.breadth_m * t);
  if (t > 0) h.cm = h.midship_area_m2 / (hp.breadth_m * t);
  if (h.midship_area_m2 > 0) h.cp = h.volume_m3 / (h.midship_area_m2 * hp.length_m);
  h.kmt_m = h.kb_m;
  h.kml_m = h.kb_m;
  if (h.status == HydrostaticsStatus::floating) {
    const double a = in.waterplane_area_m2;
    const Eigen::Vector3d f = in.waterplane_moment_m3 / a;
    h.waterplane_area_m2 = a;
    h.lcf_m = f[0];
    h.tcf_m = f[1];
    const Eigen::Matrix3d central = in.waterplane_second_m4 - a * (f * f.transpose());
    const double st = std::sin(att.trim_angle_rad), ct = std::cos(att.trim_angle_rad);
    const double sh = std::sin(att.heel_rad), ch = std::cos(att.heel_rad);
    const Eigen::Vector3d e_long(ct, -st * sh, -st * ch);  // in the waterplane, along the ship
    const Eigen::Vector3d e_tran(0.0, ch, -sh);            // in the waterplane, across the ship
    h.it_m4 = e_tran.dot(central * e_tran);
    h.il_m4 = e_long.dot(central * e_long);
    h.bmt_m = h.it_m4 / h.volume_m3;
    h.bml_m = h.il_m4 / h.volume_m3;
    h.kmt_m = h.kb_m + h.bmt_m;
    h.kml_m = h.kb_m + h.bml_m;
    h.tpc_t_per_cm = a * env.water_density_t_per_m3 / 100.0;
    h.mct_tm_per_cm = h.displacement_t * h.bml_m / (100.0 * hp.length_m);
    h.cwp = a / scale_area;
  }
  return h;
}

double mct_tm_per_cm(const Hydrostatics& h, double vcg_m, double length_m) {
  return h.displacement_t * (h.kml_m - vcg_m) / (100.0 * length_m);
}

}  // namespace floodline::hull
