// zbuf bench --between (bench_between.h).
#include "cli/bench_between.h"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <thread>
#include <vector>

#include "renderer/session/render_options.h"

namespace zbuf::cli {

namespace {

// Larger than any last-level cache of the machines measured (docs/performance.md).
constexpr std::size_t kCacheBytes = std::size_t(64) << 20;
// A few milliseconds of branches on one core. On the Zen 5 VM of docs/performance.md, one
// thread: W1's raster took 0.127 ms after these, 0.119 after llvmpipe's frame and 0.083 back
// to back; an eighth as many left it at 0.094, the predictor only partly retrained.
constexpr int kBranchSteps = 500000;

std::vector<std::uint8_t>& cacheBuffer() {
  static std::vector<std::uint8_t> bytes;
  return bytes;
}

// A line in every 64 bytes of [begin, end) written: every line of the range is then this
// core's, and nothing else is in its caches.
void writeLines(std::uint8_t* begin, std::uint8_t* end, std::uint8_t value) {
  for (std::uint8_t* p = begin; p < end; p += 64) *p = value;
}

// Conditional branches at several places whose outcomes come from a linear congruential
// sequence (a different one on each thread and each call): as good as random to a predictor,
// they take over its tables. The sum is returned so that none of it is optimised away.
std::uint32_t branchNoise(std::uint32_t seed) {
  std::uint32_t x = seed, sum = 0;
  for (int k = 0; k < kBranchSteps; ++k) {
    x = x * 1664525u + 1013904223u;
    switch ((x >> 24) & 7) {
      case 0: sum += (x & 1) ? 3u : sum >> 3; break;
      case 1: if (x & 2) sum ^= 9; else sum += 7; break;
      case 2: if (x & 4) sum -= 1; else sum += 2; break;
      case 3: if (x & 8) sum ^= 11; else sum -= 4; break;
      case 4: if (x & 16) sum += 13; break;
      case 5: if (x & 32) sum ^= 17; break;
      case 6: if (x & 64) sum -= 19; break;
      default: if ((x >> 8) & 1) sum += std::uint32_t(k); else sum ^= std::uint32_t(k); break;
    }
  }
  return sum;
}

}  // namespace

Between parseBetween(const std::string& name) {
  if (name == "nothing") return Between::Nothing;
  if (name == "caches") return Between::Caches;
  if (name == "branches") return Between::Branches;
  throw UsageError("--between: expected nothing, caches or branches, found " + name);
}

const char* betweenName(Between b) {
  switch (b) {
    case Between::Caches: return "caches";
    case Between::Branches: return "branches";
    case Between::Nothing: break;
  }
  return "nothing";
}

std::string describeBetween(Between b) {
  switch (b) {
    case Between::Caches:
      return "caches (" + std::to_string(kCacheBytes >> 20) + " MB written on every core, zbuf's threads asleep)";
    case Between::Branches:
      return "branches (" + std::to_string(kBranchSteps) +
             " pseudo-random branches on every core, zbuf's threads asleep)";
    case Between::Nothing: break;
  }
  return "nothing (redraws back to back)";
}

void prepareBetween(Between b) {
  if (b != Between::Caches || !cacheBuffer().empty()) return;
  cacheBuffer().assign(kCacheBytes, 0);
}

void runBetween(Between b) {
  if (b == Between::Nothing) return;
  const int threads = int(std::max(1u, std::thread::hardware_concurrency()));
  static std::uint32_t calls = 0;
  ++calls;
  std::vector<std::uint32_t> sums(std::size_t(threads), 0);
  const auto work = [&](int k) {
    if (b == Between::Caches) {
      std::vector<std::uint8_t>& bytes = cacheBuffer();
      const std::size_t share = bytes.size() / std::size_t(threads);
      std::uint8_t* begin = bytes.data() + share * std::size_t(k);
      writeLines(begin, begin + share, std::uint8_t(calls));
    } else {
      sums[std::size_t(k)] = branchNoise(calls * 2654435761u + std::uint32_t(k));
    }
  };
  std::vector<std::thread> helpers;
  for (int k = 1; k < threads; ++k) helpers.emplace_back(work, k);
  work(0);
  for (std::thread& t : helpers) t.join();
  static volatile std::uint32_t sink = 0;
  for (std::uint32_t s : sums) sink = sink + s;
}

}  // namespace zbuf::cli
