// The multi-thread raster's stripe plan (render/stripe_balance.h): stripes moved to where the
// last pass's work was, and the picture the same whatever the plan.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <numeric>
#include <vector>

#include "renderer/render/stripe_balance.h"

using namespace zbuf;

namespace {

// The work each new stripe holds when `work` is spread evenly over each old stripe's rows.
std::vector<double> workIn(const std::vector<int>& oldStarts, const std::vector<double>& work,
                           const std::vector<int>& newStarts) {
  std::vector<double> perRow(std::size_t(oldStarts.back()), 0.0);
  for (std::size_t k = 0; k + 1 < oldStarts.size(); ++k)
    for (int y = oldStarts[k]; y < oldStarts[k + 1]; ++y) perRow[std::size_t(y)] = work[k] / (oldStarts[k + 1] - oldStarts[k]);
  std::vector<double> out;
  for (std::size_t k = 0; k + 1 < newStarts.size(); ++k)
    out.push_back(std::accumulate(perRow.begin() + newStarts[k], perRow.begin() + newStarts[k + 1], 0.0));
  return out;
}

void checkPlan(const std::vector<int>& starts, int height, std::size_t stripes, int minRows) {
  REQUIRE(starts.size() == stripes + 1);
  CHECK(starts.front() == 0);
  CHECK(starts.back() == height);
  for (std::size_t k = 0; k + 1 < starts.size(); ++k) CHECK(starts[k + 1] - starts[k] >= minRows);
}

}  // namespace

TEST_CASE("stripes balanced by their work each hold about a share of it", "[render][stripes]") {
  // W1's first pass: four stripes of 75 rows, the middle two holding most of the fragments.
  const std::vector<int> uniform{0, 75, 150, 225, 300};
  const std::vector<double> work{9165, 66313, 69024, 9685};
  const std::vector<int> plan = balancedStripeStarts(uniform, work, 8);
  checkPlan(plan, 300, 4, 8);
  const double share = std::accumulate(work.begin(), work.end(), 0.0) / 4;
  for (double w : workIn(uniform, work, plan)) CHECK(w == Approx(share).epsilon(0.02));
  CHECK(plan[2] - plan[1] < 75);  // the crowded middle stripes narrowed
  CHECK(plan[3] - plan[2] < 75);
}

TEST_CASE("a plan whose stripes hold equal work stays as it is", "[render][stripes]") {
  const std::vector<int> starts{0, 108, 152, 194, 300};
  const std::vector<double> work{40000, 40000, 40000, 40000};
  CHECK(balancedStripeStarts(starts, work, 8) == starts);
}

TEST_CASE("balanced stripes keep the fewest rows asked for, or as many as the height allows", "[render][stripes]") {
  const std::vector<int> uniform{0, 75, 150, 225, 300};
  // All the work in one row band: the other stripes shrink to the minimum, not to nothing.
  const std::vector<double> crowded{0, 100000, 0, 0};
  const std::vector<int> plan = balancedStripeStarts(uniform, crowded, 8);
  checkPlan(plan, 300, 4, 8);
  CHECK(plan[1] >= 75);
  CHECK(plan[3] <= 150);
  // A canvas of 20 rows in four stripes: five rows each at least, not eight.
  const std::vector<int> small{0, 5, 10, 15, 20};
  checkPlan(balancedStripeStarts(small, std::vector<double>{100, 0, 0, 0}, 8), 20, 4, 5);
}

TEST_CASE("with nothing to go by the stripes are left as they were", "[render][stripes]") {
  const std::vector<int> uniform{0, 75, 150, 225, 300};
  CHECK(balancedStripeStarts(uniform, std::vector<double>{0, 0, 0, 0}, 8) == uniform);
  CHECK(balancedStripeStarts(uniform, std::vector<double>{1, std::numeric_limits<double>::quiet_NaN(), 1, 1}, 8) ==
        uniform);
  CHECK(balancedStripeStarts(uniform, std::vector<double>{1, -1, 1, 1}, 8) == uniform);
  CHECK(balancedStripeStarts(uniform, std::vector<double>{1, 2, 3}, 8) == uniform);  // counts that disagree
  const std::vector<int> one{0, 300};
  CHECK(balancedStripeStarts(one, std::vector<double>{5}, 8) == one);
}

TEST_CASE("seeded random work profiles give valid plans that even out the work", "[render][stripes]") {
  const unsigned seed = 20261225;
  CAPTURE(seed);
  std::uint64_t state = seed;
  const auto next = [&state] {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return double(state >> 33) / double(1ull << 31);
  };
  for (int round = 0; round < 200; ++round) {
    const int height = 16 + int(next() * 1200);
    const std::size_t stripes = 2 + std::size_t(next() * 8);
    std::vector<int> starts;
    for (std::size_t k = 0; k <= stripes; ++k) starts.push_back(int(std::lround(double(height) * double(k) / double(stripes))));
    if (height / int(stripes) < 1) continue;
    std::vector<double> work;
    for (std::size_t k = 0; k < stripes; ++k) work.push_back(next() < 0.2 ? 0.0 : next() * 1e5);
    CAPTURE(round, height, stripes);
    const std::vector<int> plan = balancedStripeStarts(starts, work, 8);
    checkPlan(plan, height, stripes, std::max(1, std::min(8, height / int(stripes))));
    const double total = std::accumulate(work.begin(), work.end(), 0.0);
    if (total == 0) continue;
    // No stripe holds much more than its share, bar a row's rounding and the minimum's rows.
    const std::vector<double> held = workIn(starts, work, plan);
    const double maxPerRow = [&] {
      double m = 0;
      for (std::size_t k = 0; k < stripes; ++k) m = std::max(m, work[k] / (starts[k + 1] - starts[k]));
      return m;
    }();
    for (double w : held) CHECK(w <= total / double(stripes) + maxPerRow * 9 + 1e-6);
  }
}
