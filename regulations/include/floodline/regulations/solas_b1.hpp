#pragma once
// SOLAS 2009 Chapter II-1 Part B-1 (as amended by MSC.421(98), "SOLAS 2020"): the probabilistic damage
// stability formulas, implemented literally from ../shared/docs/solas-b1.md. Each function cites its clause.
#include <optional>
#include <vector>

namespace floodline::regulations {

enum class Edition { solas2009, solas2020 };
enum class ShipType { cargo, passenger };

// ---- Reg. 6: required subdivision index R ---------------------------------------------------------------
// Cargo ships (Reg. 6.2.1, 6.2.2): Ls > 100 m and 80 m <= L, Ls <= 100 m. Throws InputError below 80 m.
double required_index_cargo(double ls_m);
// Passenger ships, SOLAS 2009 (Reg. 6.2.3): N = N1 + 2·N2, or a reduced N (never below N1 + N2).
double required_index_passenger_2009(double ls_m, int n1, int n2,
                                     std::optional<int> reduced_n = std::nullopt);
// Passenger ships, SOLAS 2020 (MSC.421(98) Reg. 6.2.3): by the total number of persons on board.
double required_index_passenger_2020(int persons_on_board);

// Reg. 6.1: A >= R, and each partial index >= 0.5 R (cargo) or 0.9 R (passenger).
double partial_index_floor(ShipType type);  // 0.5 or 0.9

// ---- Reg. 7-1: factor p (damage length) and r (penetration) ---------------------------------------------
struct DensityCoefficients {
  double j_m, j_k, b11, b12, b21, b22;
};
// Reg. 7-1.1.1: both the Ls <= 260 m and the Ls > 260 m branches.
DensityCoefficients density_coefficients(double ls_m);
// Reg. 7-1.1.1: p for one interval [x1, x2] (x from the aft terminal), with the terminal cases.
double p_interval(double x1_m, double x2_m, double ls_m, const DensityCoefficients& c);
// Reg. 7-1.1.2: r(x1, x2, b); 0 at b = 0, 1 at b = B/2.
double r_factor(double x1_m, double x2_m, double b_m, double ls_m, double breadth_m,
                const DensityCoefficients& c);
// Reg. 7-1.1: p of the damage spanning zones j..j+n-1 (1-based), without longitudinal subdivision
// (zone_limits_m: x of every zone limit from the aft terminal 0 to the forward terminal Ls).
double p_zones(const std::vector<double>& zone_limits_m, int j, int n, const DensityCoefficients& c);
// Reg. 7-1.1 with 7-1.1.2: the same with the r bracket of barrier k: penetration beyond b_{k-1}, stopped by
// b_k (b_{k-1} = 0 for the shell; b_k = B/2 for the centreline). The same b in all terms of the case.
double p_zones_barrier(const std::vector<double>& zone_limits_m, int j, int n, double b_k_m, double b_km1_m,
                       double breadth_m, const DensityCoefficients& c);
// The r bracket alone, r(b_k) - r(b_{k-1}) over the whole case interval (reported per case).
double r_bracket(const std::vector<double>& zone_limits_m, int j, int n, double b_k_m, double b_km1_m,
                 double breadth_m, const DensityCoefficients& c);

// ---- Reg. 7-2: factor s ----------------------------------------------------------------------------------
// Reg. 7-2.3: K = 1 at θe <= θmin, 0 at θe >= θmax, sqrt((θmax - θe)/(θmax - θmin)) between; θmin/θmax
// 25°/30° cargo, 7°/15° passenger.
double heel_factor_k(double theta_e_deg, ShipType type);
// Reg. 7-2.3: s_final = K·[(GZmax/TGZmax)·(Range/TRange)]^(1/4), GZmax and Range capped at the targets:
// 0.12 m / 16°, or 0.20 m / 20° for a SOLAS 2020 ro-ro passenger ship's case involving a ro-ro space.
double s_final(double gz_max_m, double range_deg, double theta_e_deg, ShipType type, Edition edition,
               bool roro_space_involved = false);
// The two targets of Reg. 7-2.3 (7-2.3.1; MSC.421(98) for SOLAS 2020 ro-ro passenger ships), beyond which
// s_final takes neither GZmax nor Range.
struct FinalTargets {
  double gz_max_m = 0.12, range_deg = 16.0;
};
FinalTargets s_final_targets(ShipType type, Edition edition, bool roro_space_involved = false);
// Reg. 7-2.2: s_intermediate = [(GZmax/0.05)·(Range/7)]^(1/4), 0 when the heel exceeds 15° (passenger) or
// 30° (cargo with cross-flooding, 2020).
double s_intermediate(double gz_max_m, double range_deg, double heel_deg, ShipType type);
// Reg. 7-2.4: s_mom = (GZmax - 0.04)·Δ/M_heel, within [0, 1]; passenger ships only.
double s_mom(double gz_max_m, double displacement_t, double heeling_moment_tm);
// The least GZmax at which s_mom, as computed above, is 1: any GZmax from it on gives s_mom = 1 too, the
// operations being monotone. −∞ without a heeling moment (s_mom is 1 anyway), +∞ without a positive
// displacement (no GZmax caps it).
double s_mom_capping_gz_m(double displacement_t, double heeling_moment_tm);
double moment_passengers_tm(int passengers, double breadth_m);  // (0.075 N_p)(0.45 B)
double moment_wind_tm(double lateral_area_m2, double lever_m);  // P·A·Z/9806, P = 120
// Reg. 7-2.6.1: v(H, d), the probability that the vertical extent stays below H at draught d.
double v_factor(double h_m, double d_m);

// s from a GZ table (linear interpolation between the points), θe the first heel; an unprotected opening
// immersing at `opening_deg` (if given) ends the range there (Reg. 7-2.3.1).
struct GzSummary {
  double theta_e_deg = 0, theta_v_deg = 0, range_deg = 0, gz_max_m = 0;
};
GzSummary summarize_gz_table(const std::vector<double>& heel_deg, const std::vector<double>& gz_m,
                             std::optional<double> opening_deg = std::nullopt);

// ---- Reg. 7: attained index ------------------------------------------------------------------------------
// Reg. 7.1: A = 0.4 A_s + 0.4 A_p + 0.2 A_l; the weight of each draught's partial index.
inline constexpr double kDraughtWeight[3] = {0.4, 0.4, 0.2};  // ds, dp, dl
double attained_index(double a_s, double a_p, double a_l);
// Reg. 2: dp = dl + 0.6 (ds - dl).
double partial_draught_m(double ds_m, double dl_m);

}  // namespace floodline::regulations
