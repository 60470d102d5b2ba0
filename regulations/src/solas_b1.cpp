#include "floodline/regulations/solas_b1.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "floodline/base/error.hpp"
#include "floodline/base/interpolation.hpp"

namespace floodline::regulations {

namespace {
// Reg. 7-1.1.1 constants.
constexpr double kJmax = 10.0 / 33.0;
constexpr double kJkn = 5.0 / 33.0;
constexpr double kPk = 11.0 / 12.0;
constexpr double kLmax = 60.0;
constexpr double kLstar = 260.0;
constexpr double kB0 = 2.0 * (kPk / kJkn - (1.0 - kPk) / (kJmax - kJkn));  // = 11

double sq(double jx) {
  return std::sqrt(1.0 + (1.0 - 2.0 * kPk) * kB0 * jx + 0.25 * kB0 * kB0 * jx * jx);
}

// Position of an interval relative to the terminals of Ls [I: terminal detection with 1e-6·Ls].
enum class Position { internal, one_terminal, whole };
Position position(double x1, double x2, double ls) {
  const double tol = 1e-6 * ls;
  const bool aft = std::abs(x1) <= tol, fwd = std::abs(x2 - ls) <= tol;
  return aft && fwd ? Position::whole : (aft || fwd) ? Position::one_terminal : Position::internal;
}

// Reg. 7-1.1.1: p_1 (J <= J_k) or p_2, the internal value.
double p_internal(double j, const DensityCoefficients& c) {
  if (j <= c.j_k) return j * j / 6.0 * (c.b11 * j + 3.0 * c.b12);
  const double jn = std::min(j, c.j_m), jk = c.j_k;
  return -c.b11 * jk * jk * jk / 3.0 + 0.5 * (c.b11 * j - c.b12) * jk * jk + c.b12 * j * jk -
         c.b21 * (jn * jn * jn - jk * jk * jk) / 3.0 + 0.5 * (c.b21 * j - c.b22) * (jn * jn - jk * jk) +
         c.b22 * j * (jn - jk);
}

std::string num(double v) {
  return std::to_string(v);
}
}  // namespace

// SOLAS II-1/6.2.1 and 6.2.2.
double required_index_cargo(double ls_m) {
  if (!(ls_m >= 80.0))
    throw InputError("subdivision_length_m",
                     "cargo ships below 80 m (" + num(ls_m) + " m) are outside Part B-1's index",
                     "the probabilistic method applies to cargo ships of 80 m and over");
  const double r0 = 1.0 - 128.0 / (ls_m + 152.0);
  if (ls_m > 100.0) return r0;
  return 1.0 - 1.0 / (1.0 + (ls_m / 100.0) * r0 / (1.0 - r0));
}

// SOLAS 2009 II-1/6.2.3.
double required_index_passenger_2009(double ls_m, int n1, int n2, std::optional<int> reduced_n) {
  if (n1 < 0 || n2 < 0)
    throw InputError("persons", "N1 and N2 must not be negative", "give numbers of persons");
  int n = n1 + 2 * n2;
  if (reduced_n) {
    if (*reduced_n < n1 + n2)
      throw InputError("reduced N", "a reduced N may not be below N1 + N2", "give N >= N1 + N2");
    n = *reduced_n;
  }
  return 1.0 - 5000.0 / (ls_m + 2.5 * n + 15225.0);
}

// MSC.421(98) II-1/6.2.3 (SOLAS 2020): branches implemented literally (not continuous at 6000).
double required_index_passenger_2020(int n) {
  if (n <= 0) throw InputError("persons_on_board", "a passenger ship needs persons on board", "give N > 0");
  if (n < 400) return 0.722;
  if (n <= 1350) return n / 7580.0 + 0.66923;
  if (n <= 6000) return 0.0369 * std::log(n + 89.048) + 0.579;
  return 1.0 - (852.5 + 0.03875 * n) / (n + 5000.0);
}

// SOLAS II-1/6.1.
double partial_index_floor(ShipType type) {
  return type == ShipType::passenger ? 0.9 : 0.5;
}

// SOLAS II-1/7-1.1.1.
DensityCoefficients density_coefficients(double ls_m) {
  if (!(ls_m > 0)) throw InputError("subdivision_length_m", "Ls must be positive", "give Ls in metres");
  DensityCoefficients c{};
  if (ls_m <= kLstar) {
    c.j_m = std::min(kJmax, kLmax / ls_m);
    c.j_k = c.j_m / 2.0 + (1.0 - sq(c.j_m)) / kB0;
    c.b12 = kB0;
  } else {
    const double jm_star = std::min(kJmax, kLmax / kLstar);
    const double jk_star = jm_star / 2.0 + (1.0 - sq(jm_star)) / kB0;
    c.j_m = jm_star * kLstar / ls_m;
    c.j_k = jk_star * kLstar / ls_m;
    c.b12 = 2.0 * (kPk / c.j_k - (1.0 - kPk) / (c.j_m - c.j_k));
  }
  c.b11 = 4.0 * (1.0 - kPk) / ((c.j_m - c.j_k) * c.j_k) - 2.0 * kPk / (c.j_k * c.j_k);
  c.b21 = -2.0 * (1.0 - kPk) / ((c.j_m - c.j_k) * (c.j_m - c.j_k));
  c.b22 = -c.b21 * c.j_m;
  return c;
}

// SOLAS II-1/7-1.1.1: p with the terminal cases; a zero-length interval has p = 0 [I].
double p_interval(double x1, double x2, double ls, const DensityCoefficients& c) {
  if (x2 - x1 <= 1e-9 * ls) return 0.0;
  const double j = (x2 - x1) / ls;
  switch (position(x1, x2, ls)) {
    case Position::whole:
      return 1.0;
    case Position::one_terminal:
      return 0.5 * (p_internal(j, c) + j);
    case Position::internal:
      break;
  }
  return p_internal(j, c);
}

// SOLAS II-1/7-1.1.2.
double r_factor(double x1, double x2, double b, double ls, double breadth, const DensityCoefficients& c) {
  if (b <= 0.0) return 0.0;
  if (b >= 0.5 * breadth * (1.0 - 1e-12)) return 1.0;
  const double p = p_interval(x1, x2, ls, c);
  if (p <= 0.0) return 0.0;
  const double jb = b / (15.0 * breadth);
  const double cc = 12.0 * jb * (-45.0 * jb + 4.0);
  const double j = (x2 - x1) / ls;
  const double g1 = 0.5 * c.b11 * jb * jb + c.b12 * jb;
  const double j0 = std::min(j, jb);
  const double g2 = -c.b11 * j0 * j0 * j0 / 3.0 + 0.5 * (c.b11 * j - c.b12) * j0 * j0 + c.b12 * j * j0;
  double g = g2;
  switch (position(x1, x2, ls)) {
    case Position::whole:
      g = g1;
      break;
    case Position::one_terminal:
      g = 0.5 * (g2 + g1 * j);
      break;
    case Position::internal:
      break;
  }
  return 1.0 - (1.0 - cc) * (1.0 - g / p);
}

namespace {
// P(a, b)·[bracket] over the interval from the aft end of zone a to the forward end of zone b (1-based).
template <class Term>
double combine(const std::vector<double>& z, int j, int n, Term term) {
  const auto x = [&](int a, int b) {
    return std::pair<double, double>{z[static_cast<std::size_t>(a - 1)], z[static_cast<std::size_t>(b)]};
  };
  auto t = [&](int a, int b) {
    if (b < a) return 0.0;  // zero-length interval
    const auto [x1, x2] = x(a, b);
    return term(x1, x2);
  };
  if (n == 1) return t(j, j);
  if (n == 2) return t(j, j + 1) - t(j, j) - t(j + 1, j + 1);
  return t(j, j + n - 1) - t(j, j + n - 2) - t(j + 1, j + n - 1) + t(j + 1, j + n - 2);
}

void check_zones(const std::vector<double>& z, int j, int n) {
  if (z.size() < 2 || j < 1 || n < 1 || j + n - 1 > static_cast<int>(z.size()) - 1)
    throw InputError("damage case",
                     "zones " + std::to_string(j) + ".." + std::to_string(j + n - 1) +
                         " are not within the " + std::to_string(z.size() - 1) + " zones",
                     "number zones from 1 at the aft end");
}
}  // namespace

// SOLAS II-1/7-1.1 (combination of adjacent zones).
double p_zones(const std::vector<double>& z, int j, int n, const DensityCoefficients& c) {
  check_zones(z, j, n);
  const double ls = z.back() - z.front();
  return combine(z, j, n,
                 [&](double x1, double x2) { return p_interval(x1 - z.front(), x2 - z.front(), ls, c); });
}

// SOLAS II-1/7-1.1 with 7-1.1.2 (wing compartments): every term with its own r bracket.
double p_zones_barrier(const std::vector<double>& z, int j, int n, double bk, double bkm1, double breadth,
                       const DensityCoefficients& c) {
  check_zones(z, j, n);
  const double ls = z.back() - z.front();
  return combine(z, j, n, [&](double x1, double x2) {
    const double a = x1 - z.front(), b = x2 - z.front();
    return p_interval(a, b, ls, c) *
           (r_factor(a, b, bk, ls, breadth, c) - r_factor(a, b, bkm1, ls, breadth, c));
  });
}

double r_bracket(const std::vector<double>& z, int j, int n, double bk, double bkm1, double breadth,
                 const DensityCoefficients& c) {
  check_zones(z, j, n);
  const double ls = z.back() - z.front();
  const double a = z[static_cast<std::size_t>(j - 1)] - z.front(),
               b = z[static_cast<std::size_t>(j + n - 1)] - z.front();
  return r_factor(a, b, bk, ls, breadth, c) - r_factor(a, b, bkm1, ls, breadth, c);
}

// SOLAS II-1/7-2.3.
double heel_factor_k(double theta_e_deg, ShipType type) {
  const double tmin = type == ShipType::passenger ? 7.0 : 25.0;
  const double tmax = type == ShipType::passenger ? 15.0 : 30.0;
  const double te = std::abs(theta_e_deg);
  if (te <= tmin) return 1.0;
  if (te >= tmax) return 0.0;
  return std::sqrt((tmax - te) / (tmax - tmin));
}

// SOLAS II-1/7-2.3 (targets 7-2.3.1; MSC.421(98) 0.20 m / 20° for ro-ro passenger ships' ro-ro cases).
FinalTargets s_final_targets(ShipType type, Edition edition, bool roro) {
  if (edition == Edition::solas2020 && type == ShipType::passenger && roro) return {0.20, 20.0};
  return {0.12, 16.0};
}

double s_final(double gz_max, double range, double theta_e, ShipType type, Edition edition, bool roro) {
  const FinalTargets t = s_final_targets(type, edition, roro);
  if (!(gz_max > 0) || !(range > 0)) return 0.0;
  const double g = std::min(gz_max, t.gz_max_m) / t.gz_max_m, r = std::min(range, t.range_deg) / t.range_deg;
  return heel_factor_k(theta_e, type) * std::pow(g * r, 0.25);
}

// SOLAS II-1/7-2.2.
double s_intermediate(double gz_max, double range, double heel, ShipType type) {
  const double limit = type == ShipType::passenger ? 15.0 : 30.0;
  if (std::abs(heel) > limit || !(gz_max > 0) || !(range > 0)) return 0.0;
  return std::pow(std::min(gz_max, 0.05) / 0.05 * std::min(range, 7.0) / 7.0, 0.25);
}

// SOLAS II-1/7-2.4.
double s_mom(double gz_max, double displacement, double m_heel) {
  if (!(m_heel > 0)) return 1.0;
  return std::clamp((gz_max - 0.04) * displacement / m_heel, 0.0, 1.0);
}
// SOLAS II-1/7-2.4.1.2: s_mom = 1 from (GZmax − 0.04)·Δ/M_heel = 1 on. 0.04 + M_heel/Δ is that point to
// within its rounding; the steps to the next doubles make the clamp in s_mom give exactly 1 there. +∞ where
// no finite GZmax caps it (no positive displacement).
double s_mom_capping_gz_m(double displacement, double m_heel) {
  constexpr double kInfinity = std::numeric_limits<double>::infinity();
  if (!(m_heel > 0)) return -kInfinity;
  if (!(displacement > 0)) return kInfinity;
  double gz = 0.04 + m_heel / displacement;
  for (int step = 0; step < 16 && std::isfinite(gz); ++step, gz = std::nextafter(gz, kInfinity))
    if (s_mom(gz, displacement, m_heel) >= 1.0) return gz;
  return kInfinity;
}
double moment_passengers_tm(int passengers, double breadth) {
  return 0.075 * passengers * 0.45 * breadth;
}
double moment_wind_tm(double area, double lever) {
  return 120.0 * area * lever / 9806.0;
}

// SOLAS II-1/7-2.6.1.1.
double v_factor(double h, double d) {
  const double e = h - d;
  const double v = e <= 7.8 ? 0.8 * e / 7.8 : 0.8 + 0.2 * (e - 7.8) / 4.7;
  return std::clamp(v, 0.0, 1.0);
}

GzSummary summarize_gz_table(const std::vector<double>& heel, const std::vector<double>& gz,
                             std::optional<double> opening) {
  GzSummary s;
  if (heel.size() != gz.size() || heel.empty())
    throw InputError("GZ table", "heel and GZ lists differ in length or are empty", "give one GZ per heel");
  s.theta_e_deg = heel.front();
  double end = heel.back();
  for (std::size_t k = 1; k < heel.size(); ++k)
    if (gz[k] < 0.0 && gz[k - 1] >= 0.0) {
      end = zero_crossing(heel[k - 1], gz[k - 1], heel[k], gz[k]);
      break;
    }
  if (opening && *opening < end) end = *opening;
  s.theta_v_deg = end;
  s.range_deg = std::max(0.0, end - s.theta_e_deg);
  for (std::size_t k = 0; k < heel.size(); ++k) {
    if (heel[k] <= end) s.gz_max_m = std::max(s.gz_max_m, gz[k]);
    if (k > 0 && heel[k - 1] < end && heel[k] > end) {
      const double f = (end - heel[k - 1]) / (heel[k] - heel[k - 1]);
      s.gz_max_m = std::max(s.gz_max_m, gz[k - 1] + f * (gz[k] - gz[k - 1]));
    }
  }
  return s;
}

// SOLAS II-1/7.1.
double attained_index(double a_s, double a_p, double a_l) {
  return kDraughtWeight[0] * a_s + kDraughtWeight[1] * a_p + kDraughtWeight[2] * a_l;
}
// SOLAS II-1/2.
double partial_draught_m(double ds, double dl) {
  return dl + 0.6 * (ds - dl);
}

}  // namespace floodline::regulations
