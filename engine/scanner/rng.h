// A portable, seedable random number generator.
//
// std::normal_distribution and friends differ between standard libraries, so scans
// made from the same seed would differ between machines. Rng uses std::mt19937_64,
// whose output sequence the C++ standard fixes, and derives every distribution from
// it with its own code: the same seed gives the same numbers everywhere.
#pragma once

#include <cstdint>
#include <random>

namespace fclass {

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : engine_(seed) {}

  /// Uniform in [0, 1) with 53 random bits.
  double uniform01();
  /// Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform01(); }
  /// Uniform integer in [lo, hi] (inclusive); lo ≤ hi.
  std::int64_t uniformInt(std::int64_t lo, std::int64_t hi);
  /// Standard normal N(0, 1) by the Box–Muller transform.
  double normal();
  /// N(mean, sigma²).
  double normal(double mean, double sigma) { return mean + sigma * normal(); }
  /// The next raw 64-bit output.
  std::uint64_t next() { return engine_(); }

 private:
  std::mt19937_64 engine_;
  bool has_spare_ = false;
  double spare_ = 0.0;
};

/// A well-mixed seed for sub-stream `stream` of `seed` (SplitMix64 finalizer), so that
/// e.g. scan k of recipe r gets its own reproducible stream independent of the others.
std::uint64_t deriveSeed(std::uint64_t seed, std::uint64_t stream);

}  // namespace fclass
