#pragma once
// Seeded random numbers. One root seed per run; every consumer draws from its
// own stream derived from (root, purpose, index), so adding a sensor or an
// agent never shifts the numbers another consumer sees.
#include <array>
#include <cstdint>
#include <string_view>

namespace ves::core {

class Rng {
 public:
  using result_type = std::uint64_t;
  explicit Rng(std::uint64_t seed);

  std::uint64_t next();
  double uniform();                      // [0, 1)
  double uniform(double lo, double hi);  // [lo, hi)
  std::uint64_t below(std::uint64_t n);  // [0, n), unbiased
  // Standard normal (Box-Muller on two uniforms; VES's own, so the same
  // numbers on every standard library).
  double normal();

  // The stream's whole state, for checkpoints.
  std::array<std::uint64_t, 4> state() const { return {s_[0], s_[1], s_[2], s_[3]}; }
  void setState(const std::array<std::uint64_t, 4>& s) { s_[0] = s[0], s_[1] = s[1], s_[2] = s[2], s_[3] = s[3]; }

  static constexpr result_type min() { return 0; }
  static constexpr result_type max() { return ~result_type(0); }
  result_type operator()() { return next(); }

 private:
  std::uint64_t s_[4];
};

class SeedSequence {
 public:
  explicit SeedSequence(std::uint64_t root) : root_(root) {}
  std::uint64_t root() const { return root_; }
  Rng stream(std::string_view purpose, std::uint64_t index = 0) const;

 private:
  std::uint64_t root_;
};

std::uint64_t splitmix64(std::uint64_t& state);
std::uint64_t hashString(std::string_view s);  // FNV-1a, stable across platforms

}  // namespace ves::core
