// The hot paths allocate nothing: a GZ point along a curve (gz_at_heel with the curve's guess and level
// hints, converged or screened) makes no heap allocation once the curve is under way. Its own executable,
// because it replaces the global operator new and delete to count what the code under test allocates.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <optional>
#include <vector>

#include "floodline/hull/equilibrium.hpp"
#include "test_hulls.hpp"

namespace {
std::atomic<long> allocations{0};
}  // namespace

void* operator new(std::size_t size) {
  allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) {
  return ::operator new(size);
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete[](void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
  std::free(p);
}

namespace fh = floodline::hull;

namespace {
constexpr double kDeg = 3.14159265358979323846 / 180.0;

// Walks a curve 0°, 1°, … 40° as the index does (each point's guess from the curve so far, one set of level
// hints carried along) and returns the allocations made inside gz_at_heel at the points from `from_deg` on.
long allocations_along_curve(const fh::FloatingBody& body, fh::GzAccuracy accuracy, int from_deg) {
  const fh::Environment env;
  fh::LiquidLevelHints hints;
  std::vector<fh::GzPoint> curve;
  curve.reserve(41);
  long counted = 0;
  for (int deg = 0; deg <= 40; ++deg) {
    const double heel = deg * kDeg;
    const std::optional<fh::Attitude> guess = fh::next_gz_guess(curve, heel);
    const long before = allocations.load();
    fh::GzPoint p = fh::gz_at_heel(body, heel, env, {}, guess ? &*guess : nullptr, &hints, accuracy);
    const long made = allocations.load() - before;
    EXPECT_EQ(p.status, fh::EquilibriumStatus::converged) << deg;
    if (deg >= from_deg) counted += made;
    curve.push_back(p);
  }
  return counted;
}
}  // namespace

TEST(HotPath, CountsTheAllocationsItIsGiven) {
  // The counter itself: a vector of the liquids' size is one allocation (what make_system made per point
  // before its per-liquid state was held inline).
  const long before = allocations.load();
  std::vector<double> v(14);
  EXPECT_EQ(allocations.load() - before, 1);
  EXPECT_EQ(v.size(), 14u);
}

TEST(HotPath, AGzPointAlongACurveAllocatesNothing) {
  // The first three points fill the level hints' record of the curve (LiquidLevelHints::along_curve keeps the
  // last three and reuses their storage from then on); every point after them allocates nothing.
  const floodline::testing::TransomWithTanks ship;
  EXPECT_EQ(allocations_along_curve(ship.body, fh::GzAccuracy::converged, 4), 0);
  EXPECT_EQ(allocations_along_curve(ship.body, fh::GzAccuracy::screened, 4), 0);
}
