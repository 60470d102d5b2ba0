#include "floodline/hull/hydrostatics.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <tuple>
#include <utility>

#include "floodline/base/error.hpp"
#include "moments.hpp"

namespace floodline::hull {

const char* to_string(HydrostaticsStatus s) {
  switch (s) {
    case HydrostaticsStatus::floating:
      return "floating";
    case HydrostaticsStatus::submerged:
      return "submerged";
    case HydrostaticsStatus::dry:
      return "dry";
  }
  return "unknown";
}

Eigen::Vector3d attitude_normal(double heel_rad, double trim_angle_rad) {
  const double st = std::sin(trim_angle_rad), ct = std::cos(trim_angle_rad);
  return {st, ct * std::sin(heel_rad), ct * std::cos(heel_rad)};
}

DeckFreeboard deck_freeboard(const Hull& hull, const Attitude& a) {
  // Along the straight edge between two points the height is linear: the least is at one of them.
  const Eigen::Vector3d up = attitude_normal(a.heel_rad, a.trim_angle_rad);
  DeckFreeboard f;
  for (const Eigen::Vector3d& p : hull.deck_edge()) {
    const double h = up.dot(p) - a.offset_m;
    f.least_m = f.least_m ? std::min(*f.least_m, h) : h;
    if (h < 0.0)
      f.immersed_x_m = f.immersed_x_m ? std::array<double, 2>{std::min((*f.immersed_x_m)[0], p.x()),
                                                              std::max((*f.immersed_x_m)[1], p.x())}
                                      : std::array<double, 2>{p.x(), p.x()};
  }
  return f;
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

std::optional<Waterplane> to_waterplane(const Attitude& a, const HullParticulars& hp) {
  // Past ±90° of trim the plane is that of a trim angle 180° away with the water on its other side, which a
  // trim in metres (tan of the angle) cannot tell apart: no draft or trim there either.
  if (std::abs(std::cos(a.heel_rad)) < 1e-9 || std::cos(a.trim_angle_rad) < 1e-9) return std::nullopt;
  const Eigen::Vector3d n = attitude_normal(a.heel_rad, a.trim_angle_rad);
  Waterplane wp;
  wp.heel_rad = a.heel_rad;
  wp.draft_m = (a.offset_m - n[0] * hp.x_reference_m) / n[2];
  wp.trim_m = hp.length_m * std::tan(a.trim_angle_rad) / std::cos(a.heel_rad);
  return wp;
}

namespace {

// The surface moments contracted with the plane normal n, which is all the hydrostatics need:
//   na0 = ∫ (n·N) dA,  u_k = ∫ p_k (n·N) dA,  w_ab = ∫ p_a p_b (n·N) dA (xx, yy, zz, xy, xz, yz),  area.
// Triangles near the waterline are accumulated straight into these 11 numbers (instead of the 31
// plane-independent moments the tree nodes store), which is what keeps the kernel fast.
struct Contracted {
  double na0 = 0, u[3] = {0, 0, 0}, w[6] = {0, 0, 0, 0, 0, 0}, area = 0;
};

inline void add_node(Contracted& acc, const detail::SurfaceMoments& m, const double n[3]) {
  acc.na0 += n[0] * m.a0[0] + n[1] * m.a0[1] + n[2] * m.a0[2];
  for (int k = 0; k < 3; ++k) acc.u[k] += n[0] * m.m1[k][0] + n[1] * m.m1[k][1] + n[2] * m.m1[k][2];
  for (int s = 0; s < 6; ++s) acc.w[s] += n[0] * m.m2[s][0] + n[1] * m.m2[s][1] + n[2] * m.m2[s][2];
  acc.area += m.area;
}

// A whole triangle, from its precomputed sums: ∫ p_k (n·N) = (n·Nv) S_k/3, ∫ p_a p_b (n·N) = (n·Nv) q_ab/12.
inline void add_triangle(Contracted& acc, const detail::TriangleCorners& t, const double n[3], double sign) {
  const double nn = sign * (n[0] * t.nv[0] + n[1] * t.nv[1] + n[2] * t.nv[2]);
  const double k1 = nn * (1.0 / 3.0), k2 = nn * (1.0 / 12.0);
  acc.na0 += nn;
  for (int k = 0; k < 3; ++k) acc.u[k] += k1 * t.s[k];
  for (int k = 0; k < 6; ++k) acc.w[k] += k2 * t.q[k];
  acc.area += sign * t.area;
}

// The moments of the triangle (p0, p1, p2) whose vector area has component nn along n and whose area is
// `area`: ∫ p_k (n·N) = nn·S_k/3, ∫ p_a p_b (n·N) = nn·q_ab/12 with S = p0 + p1 + p2.
inline void add_moments(Contracted& acc, const double* p0, const double* p1, const double* p2, double nn,
                        double area) {
  double s[3];
  for (int k = 0; k < 3; ++k) s[k] = p0[k] + p1[k] + p2[k];
  const double k1 = nn * (1.0 / 3.0), k2 = nn * (1.0 / 12.0);
  acc.na0 += nn;
  acc.u[0] += k1 * s[0];
  acc.u[1] += k1 * s[1];
  acc.u[2] += k1 * s[2];
  acc.w[0] += k2 * (p0[0] * p0[0] + p1[0] * p1[0] + p2[0] * p2[0] + s[0] * s[0]);
  acc.w[1] += k2 * (p0[1] * p0[1] + p1[1] * p1[1] + p2[1] * p2[1] + s[1] * s[1]);
  acc.w[2] += k2 * (p0[2] * p0[2] + p1[2] * p1[2] + p2[2] * p2[2] + s[2] * s[2]);
  acc.w[3] += k2 * (p0[0] * p0[1] + p1[0] * p1[1] + p2[0] * p2[1] + s[0] * s[1]);
  acc.w[4] += k2 * (p0[0] * p0[2] + p1[0] * p1[2] + p2[0] * p2[2] + s[0] * s[2]);
  acc.w[5] += k2 * (p0[1] * p0[2] + p1[1] * p1[2] + p2[1] * p2[2] + s[1] * s[2]);
  acc.area += area;
}

// Four doubles, one per lane: the corners below are clipped four at a time. GCC/Clang vector extensions,
// which lower to whatever the target has (two SSE2 operations each on baseline x86-64); every lane does the
// same IEEE operations as the scalar code would, so the result does not depend on the instruction set.
// (No function takes or returns one: without AVX that would change the calling convention.)
typedef double Lanes __attribute__((vector_size(32)));

// The batch's arithmetic and the tree walk (immersed_moments) are compiled three times where GCC can
// dispatch at load time (x86-64 Linux): for AVX-512, for AVX2 and for baseline x86-64, the loader picking
// the best the CPU has. The walk's scalar code gains from the VEX three-operand forms and, with AVX-512, from
// 32 vector registers instead of 16 (fewer spills); docs/performance.md has what each gives. AVX-512 would
// also allow fused multiply-adds, which round differently: this file is compiled with -ffp-contract=off
// (hull/CMakeLists.txt), so no clone contracts a multiply and an add and all three give the same bits
// (checked: the Ro-Ro and cargo-ship index JSON byte-identical, and no FMA instruction in the object). Not
// under the sanitizers, whose runtime must start before any load-time resolver runs, nor with Clang (the
// fuzzing build), which compile the single baseline version.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__) && \
    !defined(__SANITIZE_ADDRESS__) && !defined(__SANITIZE_THREAD__)
#define FLOODLINE_KERNEL_CLONES __attribute__((target_clones("avx512f", "avx2", "default"), noinline))
#else
#define FLOODLINE_KERNEL_CLONES
#endif

typedef double LanesOfDoubles __attribute__((vector_size(32), may_alias));     // to read the arrays as lanes
#define FLOODLINE_LANES(p) Lanes(*reinterpret_cast<const LanesOfDoubles*>(p))  // p: 32-byte aligned doubles

// The corners (a, a + sb (b − a), a + sc (c − a)) of the triangles the plane crosses, collected while the
// tree is walked and clipped in groups of four (the crossing triangles are a large part of the kernel's
// arithmetic: ~180 per call on the Ro-Ro's 4 600-triangle hull). Each entry holds the corner a, the two other
// vertices, their heights over the plane (sb, sc are computed in the batch, divisions included) and the
// triangle's n·Nv and area with the corner's sign (the corner's vector area is the triangle's scaled by
// sb·sc, so it needs no cross product or square root). Accumulated in four lane sums per moment, reduced once
// per call.
class CornerBatch {
 public:
  static constexpr int kSize = 16;

  void push(const detail::TriangleCorners& t, int ia, const double h[3], double nn, double area) {
    const int ib = ia == 2 ? 0 : ia + 1, ic = ia == 0 ? 2 : ia - 1;
    for (int k = 0; k < 3; ++k) {
      a_[k][count_] = t.v[ia][k];
      b_[k][count_] = t.v[ib][k];
      c_[k][count_] = t.v[ic][k];
    }
    ha_[count_] = h[ia];
    hb_[count_] = h[ib];
    hc_[count_] = h[ic];
    nn_[count_] = nn;
    area_[count_] = area;
    if (++count_ == kSize) flush();
  }

  // Clips what is queued; the lanes past the last entry of a partial group add exact zeros.
  FLOODLINE_KERNEL_CLONES void flush() {
    for (int i = count_; i % 4 != 0; ++i) {
      for (int k = 0; k < 3; ++k) a_[k][i] = b_[k][i] = c_[k][i] = 0.0;
      ha_[i] = -1.0;
      hb_[i] = hc_[i] = 1.0;
      nn_[i] = area_[i] = 0.0;
    }
    for (int i = 0; i < count_; i += 4) {
      const Lanes ha = FLOODLINE_LANES(ha_ + i);
      const Lanes sb = ha / (ha - FLOODLINE_LANES(hb_ + i));
      const Lanes sc = ha / (ha - FLOODLINE_LANES(hc_ + i));
      Lanes a[3], p[3], q[3], sum[3];
      for (int k = 0; k < 3; ++k) {
        a[k] = FLOODLINE_LANES(a_[k] + i);
        p[k] = a[k] + sb * (FLOODLINE_LANES(b_[k] + i) - a[k]);
        q[k] = a[k] + sc * (FLOODLINE_LANES(c_[k] + i) - a[k]);
        sum[k] = a[k] + p[k] + q[k];
      }
      const Lanes ratio = sb * sc;
      const Lanes nn = ratio * FLOODLINE_LANES(nn_ + i);
      const Lanes k1 = nn * (1.0 / 3.0), k2 = nn * (1.0 / 12.0);
      na0_ += nn;
      for (int k = 0; k < 3; ++k) u_[k] += k1 * sum[k];
      constexpr int pa[6] = {0, 1, 2, 0, 0, 1};
      constexpr int pb[6] = {0, 1, 2, 1, 2, 2};
      for (int m = 0; m < 6; ++m) {
        const int x = pa[m], y = pb[m];
        w_[m] += k2 * (a[x] * a[y] + p[x] * p[y] + q[x] * q[y] + sum[x] * sum[y]);
      }
      area_sum_ += ratio * FLOODLINE_LANES(area_ + i);
    }
    count_ = 0;
  }

  // Flushes and adds the lane sums to `acc`.
  void add_to(Contracted& acc) {
    flush();
    auto sum = [](const Lanes& v) { return (v[0] + v[1]) + (v[2] + v[3]); };
    acc.na0 += sum(na0_);
    for (int k = 0; k < 3; ++k) acc.u[k] += sum(u_[k]);
    for (int m = 0; m < 6; ++m) acc.w[m] += sum(w_[m]);
    acc.area += sum(area_sum_);
  }

 private:
  alignas(32) double a_[3][kSize], b_[3][kSize], c_[3][kSize];
  alignas(32) double ha_[kSize], hb_[kSize], hc_[kSize], nn_[kSize], area_[kSize];
  int count_ = 0;
  Lanes na0_ = {0, 0, 0, 0}, u_[3] = {}, w_[6] = {}, area_sum_ = {0, 0, 0, 0};
};

// The immersed part (h < 0) of a triangle that the plane crosses. A corner with h >= 0 counts as dry, so a
// vertex on the plane is treated the same way by every triangle that shares it and the clipped surface
// stays closed against the waterplane cap. One wet corner: that corner's triangle; two: the whole triangle
// less the dry corner's. The corner goes to the batch.
inline void add_immersed_part(Contracted& acc, CornerBatch& batch, const detail::TriangleCorners& t,
                              const double h[3], const double n[3]) {
  const bool wet[3] = {h[0] < 0.0, h[1] < 0.0, h[2] < 0.0};
  const int wet_count = int(wet[0]) + int(wet[1]) + int(wet[2]);
  const bool want = wet_count == 1;  // the odd corner is the wet one (1 wet) or the dry one (2 wet)
  int odd = 0;
  while (wet[odd] != want) ++odd;
  const double nn = n[0] * t.nv[0] + n[1] * t.nv[1] + n[2] * t.nv[2];
  if (wet_count == 1) {
    batch.push(t, odd, h, nn, t.area);
  } else {
    add_triangle(acc, t, n, 1.0);
    batch.push(t, odd, h, -nn, -t.area);
  }
}

// A triangle (p0, p1, p2) of a flat face, of signed area `area` about the face's normal, whose normal
// component along n is nk = σ n_k.
inline void add_flat_triangle(Contracted& acc, const double* p0, const double* p1, const double* p2,
                              double area, double nk) {
  add_moments(acc, p0, p1, p2, nk * area, area);
}

// A wholly wet edge of a flat face: its triangle (o, a, b), from the precomputed sums.
inline void add_face_edge(Contracted& acc, const detail::FaceEdge& e, const double n[3]) {
  const double nn = e.sign * n[e.axis] * e.area;
  const double k1 = nn * (1.0 / 3.0), k2 = nn * (1.0 / 12.0);
  acc.na0 += nn;
  for (int k = 0; k < 3; ++k) acc.u[k] += k1 * e.s[k];
  for (int k = 0; k < 6; ++k) acc.w[k] += k2 * e.q[k];
  acc.area += e.area;
}

// An edge of a flat face that the plane crosses at x (ha < 0 <= hb: the boundary leaves the water there;
// the other way round it enters). Its wet part adds its triangle from the apex o, and the waterline chord
// that starts (leaving) or ends (entering) at x adds ∓ the triangle (o, x0, x): summed over the face's
// crossings these are the chords' triangles from o, because for x0, x, y on one line (o, x, y) = (o, x0, y) −
// (o, x0, x). x0 is the foot of the perpendicular from o to the waterline in the face's plane (n·x0 = c), the
// same for every edge of the face. In exact arithmetic it lies within the face's radius of o whenever the
// line crosses the face; a face nearly parallel to the water whose crossing is round-off (|g| ~ 1e-17) would
// put it far away, so it is kept within that radius, where the error is the clipping's own.
inline void add_crossing_face_edge(Contracted& acc, const detail::FaceEdge& e, double ha, double hb,
                                   const double n[3], double c_local) {
  const int k = e.axis, i = (k + 1) % 3, j = (k + 2) % 3;
  const double nk = e.sign * n[k];
  const bool leaves = ha < 0.0;
  const double f = ha / (ha - hb);
  const double x[3] = {e.a[0] + f * (e.b[0] - e.a[0]), e.a[1] + f * (e.b[1] - e.a[1]),
                       e.a[2] + f * (e.b[2] - e.a[2])};
  if (leaves)
    add_flat_triangle(acc, e.o, e.a, x, f * e.area, nk);
  else
    add_flat_triangle(acc, e.o, x, e.b, (1.0 - f) * e.area, nk);
  const double gg = n[i] * n[i] + n[j] * n[j];  // |g|², g = n less its k component (in the face's plane)
  if (!(gg > 0.0)) return;  // h is then the same at every vertex of the face: no edge is crossed
  const double ho = n[0] * e.o[0] + n[1] * e.o[1] + n[2] * e.o[2] - c_local;
  double t = ho / gg;
  if (ho * ho > e.radius * e.radius * gg) t = std::copysign(e.radius / std::sqrt(gg), ho);
  double x0[3];
  x0[k] = e.o[k];
  x0[i] = e.o[i] - t * n[i];
  x0[j] = e.o[j] - t * n[j];
  double chord = 0.5 * e.sign * ((x0[i] - e.o[i]) * (x[j] - e.o[j]) - (x0[j] - e.o[j]) * (x[i] - e.o[i]));
  if (leaves) chord = -chord;
  add_flat_triangle(acc, e.o, x0, x, chord, nk);
}

// Immersed moments in local coordinates (relative to hull.origin()); plane n·p = c_local. Compiled once per
// instruction set (FLOODLINE_KERNEL_CLONES, above).
FLOODLINE_KERNEL_CLONES Contracted immersed_moments(const Hull& hull, const double n[3], double c_local) {
  Contracted acc;
  const auto& nodes = hull.nodes();
  const auto& corners = hull.corners();
  const auto& edges = hull.face_edges();
  const double an[3] = {std::abs(n[0]), std::abs(n[1]), std::abs(n[2])};
  // A node is taken whole (wet or dry) only when its box clears the plane by more than the round-off of
  // this test and of h at a vertex (each within 8ε of |c| plus the root box's half extents, since the origin
  // is the box's centre): then every vertex inside it gets the same verdict from its own h. A flat face needs
  // that: its chords' terms cancel only between edges that agree where the boundary enters and leaves.
  const detail::MomentNode& root = nodes[0];
  const double margin = 16.0 * std::numeric_limits<double>::epsilon() *
                        (root.half[0] + root.half[1] + root.half[2] + std::abs(c_local));
  std::int32_t stack[128];
  int top = 0;
  stack[top++] = 0;
  const auto& moments = hull.node_moments();
  CornerBatch batch;
  while (top > 0) {
    const std::int32_t index = stack[--top];
    const detail::MomentNode& node = nodes[static_cast<std::size_t>(index)];
    const double hc = n[0] * node.centre[0] + n[1] * node.centre[1] + n[2] * node.centre[2] - c_local;
    const double r = an[0] * node.half[0] + an[1] * node.half[1] + an[2] * node.half[2];
    if (hc - r >= margin) continue;  // wholly dry
    if (hc + r < -margin) {          // wholly immersed
      add_node(acc, moments[static_cast<std::size_t>(index)], n);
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
        add_triangle(acc, t, n, 1.0);
      else
        add_immersed_part(acc, batch, t, h, n);
    }
    for (std::int32_t i = node.right; i < node.right + node.edge_count; ++i) {
      const detail::FaceEdge& e = edges[static_cast<std::size_t>(i)];
      const double ha = n[0] * e.a[0] + n[1] * e.a[1] + n[2] * e.a[2] - c_local;
      const double hb = n[0] * e.b[0] + n[1] * e.b[1] + n[2] * e.b[2] - c_local;
      if (ha >= 0.0 && hb >= 0.0) continue;
      if (ha < 0.0 && hb < 0.0)
        add_face_edge(acc, e, n);
      else
        add_crossing_face_edge(acc, e, ha, hb, n, c_local);
    }
  }
  batch.add_to(acc);
  return acc;
}

}  // namespace

ImmersedIntegrals integrate_immersed(const Hull& hull, const Eigen::Vector3d& normal, double offset_m) {
  const Eigen::Vector3d& o = hull.origin();
  const double n[3] = {normal[0], normal[1], normal[2]};
  const double c = offset_m - normal.dot(o);
  const Contracted m = immersed_moments(hull, n, c);

  // Contractions (divergence theorem over the immersed surface S closed by the waterplane cap; the fields
  // are chosen to vanish on the cap, or to give the cap integrals, see docs/hydrostatics-method.md):
  //   V            = ∫S h (n·N)                     with h = n·p - c
  //   ∫Ω h dV      = ∫S h²/2 (n·N)
  //   ∫Ω p_k dV    = ∫S p_k h (n·N) - n_k ∫Ω h dV
  //   ∫cap p_k     = -∫S (p_k - n_k h)(n·N)
  //   ∫cap p_k p_l = -∫S q_k q_l (n·N),  q = p - n h
  const double na0 = m.na0;
  const double u[3] = {m.u[0], m.u[1], m.u[2]};
  constexpr int pa[6] = {0, 1, 2, 0, 0, 1};
  constexpr int pb[6] = {0, 1, 2, 1, 2, 2};
  Eigen::Matrix3d w;  // W_ab = ∫S p_a p_b (n·N)
  for (int s = 0; s < 6; ++s) {
    w(pa[s], pb[s]) = m.w[s];
    w(pb[s], pa[s]) = m.w[s];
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
  const Eigen::Matrix3d cap_second = -(proj * w * proj + c * (pu * nv.transpose() + nv * pu.transpose()) +
                                       (c * c * na0) * (nv * nv.transpose()));

  ImmersedIntegrals r;
  r.volume_m3 = volume;
  r.volume_moment_m4 = vol_moment + o * volume;
  r.waterplane_area_m2 = cap_area;
  r.waterplane_moment_m3 = cap_moment + o * cap_area;
  r.waterplane_second_m4 =
      cap_second + cap_moment * o.transpose() + o * cap_moment.transpose() + cap_area * (o * o.transpose());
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
    double hmean_fraction;                             // ∫ h ds / length over the wet part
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

// Depth-first walk of the moment tree for the queries below (not the integration kernel, whose node test
// also adds whole nodes): `enter(node)` says whether to look inside a node, `segment(p, q)` is told each edge
// of the triangles and each boundary edge of the flat faces in the leaves entered (a flat face's extreme
// points along any direction, and where its waterline ends, are on its boundary).
template <class Enter, class Segment>
void walk_tree(const Hull& hull, Enter&& enter, Segment&& segment) {
  std::int32_t stack[128];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const detail::MomentNode& node = hull.nodes()[static_cast<std::size_t>(stack[--top])];
    if (!enter(node)) continue;
    if (node.count < 0) {
      stack[top++] = node.right;
      stack[top++] = node.first;
      continue;
    }
    for (std::int32_t i = node.first; i < node.first + node.count; ++i) {
      const detail::TriangleCorners& t = hull.corners()[static_cast<std::size_t>(i)];
      for (int v = 0; v < 3; ++v) segment(t.v[v], t.v[(v + 1) % 3]);
    }
    for (std::int32_t i = node.right; i < node.right + node.edge_count; ++i) {
      const detail::FaceEdge& e = hull.face_edges()[static_cast<std::size_t>(i)];
      segment(e.a, e.b);
    }
  }
}

// Extent of the waterline along two directions of the waterplane: the points where the plane crosses the
// edges of the triangles it cuts (only nodes the plane crosses are visited). Corners with h >= 0 are dry,
// as in the immersed integrals. Returns {extent along e1, extent along e2}.
std::pair<double, double> waterline_extent(const Hull& hull, const Eigen::Vector3d& normal, double offset_m,
                                           const Eigen::Vector3d& e1, const Eigen::Vector3d& e2) {
  const Eigen::Vector3d& o = hull.origin();
  const double n[3] = {normal[0], normal[1], normal[2]};
  const double c = offset_m - normal.dot(o);
  const double an[3] = {std::abs(n[0]), std::abs(n[1]), std::abs(n[2])};
  double lo1 = std::numeric_limits<double>::infinity(), hi1 = -lo1, lo2 = lo1, hi2 = -lo1;
  auto crossed = [&](const detail::MomentNode& node) {
    const double hc = n[0] * node.centre[0] + n[1] * node.centre[1] + n[2] * node.centre[2] - c;
    const double r = an[0] * node.half[0] + an[1] * node.half[1] + an[2] * node.half[2];
    return !(hc - r >= 0.0 || hc + r < 0.0);
  };
  walk_tree(hull, crossed, [&](const double* p0, const double* p1) {
    const double h0 = n[0] * p0[0] + n[1] * p0[1] + n[2] * p0[2] - c;
    const double h1 = n[0] * p1[0] + n[1] * p1[1] + n[2] * p1[2] - c;
    if ((h0 < 0.0) == (h1 < 0.0)) return;
    const double s = h0 / (h0 - h1);
    const Eigen::Vector3d p(p0[0] + s * (p1[0] - p0[0]), p0[1] + s * (p1[1] - p0[1]),
                            p0[2] + s * (p1[2] - p0[2]));
    const double a = e1.dot(p), b = e2.dot(p);
    lo1 = std::min(lo1, a);
    hi1 = std::max(hi1, a);
    lo2 = std::min(lo2, b);
    hi2 = std::max(hi2, b);
  });
  if (!(hi1 >= lo1)) return {0.0, 0.0};
  return {hi1 - lo1, hi2 - lo2};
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
  const double st = std::sin(att.trim_angle_rad), ct = std::cos(att.trim_angle_rad);
  const double sh = std::sin(att.heel_rad), ch = std::cos(att.heel_rad);
  const Eigen::Vector3d e_long(ct, -st * sh, -st * ch);  // in the waterplane, along the ship
  const Eigen::Vector3d e_tran(0.0, ch, -sh);            // in the waterplane, across the ship
  if (h.status == HydrostaticsStatus::floating) {
    // Lwl along the waterplane's trace on the centreplane, Bwl square to it in the waterplane: a wall-sided
    // hull's sides are parallel to that trace at any heel and trim, so Bwl is the distance between them.
    const Eigen::Vector3d along = Eigen::Vector3d(n[2], 0.0, -n[0]).normalized();
    const Eigen::Vector3d across = n.cross(along);
    std::tie(h.lwl_m, h.bwl_m) = waterline_extent(hull, n, att.offset_m, along, across);
  }
  h.basis_is_lpp = hp.length_is_lpp;
  h.basis_length_m = hp.length_is_lpp ? hp.length_m : h.lwl_m;
  h.basis_breadth_m = h.bwl_m;
  const double t = wp.draft_m, L = h.basis_length_m, B = h.basis_breadth_m;
  if (t > 0 && L > 0 && B > 0) h.cb = h.volume_m3 / (L * B * t);
  if (t > 0 && B > 0) h.cm = h.midship_area_m2 / (B * t);
  if (h.midship_area_m2 > 0 && L > 0) h.cp = h.volume_m3 / (h.midship_area_m2 * L);
  h.kmt_m = h.kb_m;
  h.kml_m = h.kb_m;
  if (h.status == HydrostaticsStatus::floating) {
    const double a = in.waterplane_area_m2;
    const Eigen::Vector3d f = in.waterplane_moment_m3 / a;
    h.waterplane_area_m2 = a;
    h.lcf_m = f[0];
    h.tcf_m = f[1];
    const Eigen::Matrix3d central = in.waterplane_second_m4 - a * (f * f.transpose());
    h.it_m4 = e_tran.dot(central * e_tran);
    h.il_m4 = e_long.dot(central * e_long);
    h.bmt_m = h.it_m4 / h.volume_m3;
    h.bml_m = h.il_m4 / h.volume_m3;
    h.kmt_m = h.kb_m + h.bmt_m;
    h.kml_m = h.kb_m + h.bml_m;
    h.tpc_t_per_cm = a * env.water_density_t_per_m3 / 100.0;
    h.mct_tm_per_cm = h.displacement_t * h.bml_m / (100.0 * hp.length_m);
    if (L > 0 && B > 0) h.cwp = a / (L * B);
  }
  return h;
}

double deepest_point_depth_m(const Hull& hull, const Eigen::Vector3d& normal, double offset_m) {
  const Eigen::Vector3d& o = hull.origin();
  const double n[3] = {normal[0], normal[1], normal[2]};
  const double c = offset_m - normal.dot(o);
  const double an[3] = {std::abs(n[0]), std::abs(n[1]), std::abs(n[2])};
  double best = -std::numeric_limits<double>::infinity();  // max of c − n·p over the corners
  auto may_be_deeper = [&](const detail::MomentNode& node) {
    const double hc = n[0] * node.centre[0] + n[1] * node.centre[1] + n[2] * node.centre[2];
    const double r = an[0] * node.half[0] + an[1] * node.half[1] + an[2] * node.half[2];
    return c - (hc - r) > best;  // else nothing in this box is deeper
  };
  walk_tree(hull, may_be_deeper, [&](const double* p0, const double*) {
    best = std::max(best, c - (n[0] * p0[0] + n[1] * p0[1] + n[2] * p0[2]));
  });
  return best;
}

double mct_tm_per_cm(const Hydrostatics& h, double vcg_m, double length_m) {
  return h.displacement_t * (h.kml_m - vcg_m) / (100.0 * length_m);
}

}  // namespace floodline::hull
