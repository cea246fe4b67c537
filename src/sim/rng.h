// A small, portable random stream for the simulator's noise: xoshiro256** (Blackman and
// Vigna, "Scrambled Linear Pseudorandom Number Generators", 2018) seeded through SplitMix64,
// with Box-Muller Gaussians. Unlike std::normal_distribution its output is the same on every
// standard library, so seeded simulations are reproducible everywhere.
#pragma once

#include <cstdint>
#include <string>

namespace manifold::sim {

class Rng {
 public:
  explicit Rng(std::uint64_t seed = 0);

  std::uint64_t NextU64();
  // Uniform in [0, 1).
  double Uniform();
  // Standard normal.
  double Gaussian();
  double Gaussian(double sigma) { return sigma > 0.0 ? sigma * Gaussian() : 0.0; }

 private:
  std::uint64_t s_[4];
  double spare_ = 0.0;
  bool has_spare_ = false;
};

// SplitMix64 finaliser: a well-mixed 64-bit function of x.
std::uint64_t Mix64(std::uint64_t x);
// The seed of a robot's noise stream: depends only on the global seed and the robot's name.
std::uint64_t RobotSeed(std::uint64_t seed, const std::string& name);

}  // namespace manifold::sim
