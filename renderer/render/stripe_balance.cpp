// Stage: render, the plan of the multi-thread raster's stripes (stripe_balance.h).
#include "renderer/render/stripe_balance.h"

#include <algorithm>
#include <cmath>

namespace zbuf {

std::vector<int> balancedStripeStarts(std::span<const int> starts, std::span<const double> work, int minRows) {
  std::vector<int> out(starts.begin(), starts.end());
  const std::size_t count = work.size();
  if (count < 2 || starts.size() != count + 1) return out;
  double total = 0;
  for (double w : work) {
    if (!std::isfinite(w) || w < 0) return out;
    total += w;
  }
  if (!(total > 0)) return out;
  const int height = starts.back();
  // Each new start where the work above it, spread evenly over each old stripe's rows, reaches
  // its share of the total.
  std::size_t k = 0;
  double before = 0;  // the work of the old stripes before stripe k
  for (std::size_t j = 1; j < count; ++j) {
    const double target = total * double(j) / double(count);
    while (k + 1 < count && before + work[k] < target) before += work[k++];
    const int rows = starts[k + 1] - starts[k];
    const double within = work[k] > 0 ? (target - before) / work[k] : 0.0;
    out[j] = starts[k] + int(std::lround(std::clamp(within, 0.0, 1.0) * rows));
  }
  // At least minRows a stripe (fewer where the height has not that many for each), and
  // increasing: forwards from the top, then back from the bottom.
  const int least = std::max(1, std::min(minRows, height / int(count)));
  for (std::size_t j = 1; j < count; ++j) out[j] = std::max(out[j], out[j - 1] + least);
  for (std::size_t j = count - 1; j >= 1; --j) out[j] = std::min(out[j], out[j + 1] - least);
  return out;
}

}  // namespace zbuf
