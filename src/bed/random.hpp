// A reproducible random number generator for bed preparation: the same seed gives the
// same beds with every compiler and standard library.
//
// std::mt19937_64's output sequence is fixed by the C++ standard ([rand.predef]: the
// 10000th output of a default-constructed engine is 9981545732273789042), but the
// standard distributions (uniform_real_distribution, normal_distribution, shuffle) are
// not, so every transformation of the raw 64-bit words is done here.
#pragma once

#include <cstdint>
#include <random>
#include <string>
#include <utility>
#include <vector>

namespace crater {

class Rng {
 public:
  static constexpr std::uint64_t kDefaultSeed = 5489u;  ///< std::mt19937_64's default seed

  explicit Rng(std::uint64_t seed = kDefaultSeed);

  /// The engine's next raw 64-bit word (the standard's sequence, untouched).
  std::uint64_t nextU64();

  /// Uniform in [0, 1): the top 53 bits of one word times 2^-53, so every value is an
  /// exact multiple of 2^-53 and 1 is never returned.
  double uniform();

  /// Uniform in [a, b): a + (b - a) * uniform(); rounding may give b itself when b - a is
  /// many ulps of a smaller than a, so callers get a value in the closed interval.
  double uniform(double a, double b);

  /// Standard normal N(0, 1) by the Marsaglia polar method: for (u, v) uniform in the unit
  /// disk, s = u^2 + v^2, both u*sqrt(-2 ln s / s) and v*sqrt(-2 ln s / s) are N(0, 1).
  /// The second one is kept for the next call. std::log is not correctly rounded on every
  /// platform, so normal() is bit-identical only where the libm's log agrees (uniform()
  /// always is); a difference moves a value by an ulp, not the sequence.
  double normal();

  /// N(mean, sigma^2).
  double normal(double mean, double sigma);

  /// Uniform integer in [0, n), n > 0, without modulo bias (rejection of the words below
  /// 2^64 mod n).
  std::uint64_t uniformIndex(std::uint64_t n);

  /// Fisher-Yates shuffle with uniformIndex, identical everywhere (std::shuffle is not).
  template <typename T>
  void shuffle(std::vector<T>& items) {
    for (std::size_t i = items.size(); i > 1; --i) {
      const std::size_t j = static_cast<std::size_t>(uniformIndex(i));
      std::swap(items[i - 1], items[j]);
    }
  }

  /// The full state as text, for checkpoints: the engine's operator<< text followed by the
  /// kept normal. The engine part follows the standard library's format, so a state is
  /// read back by a program built against the same standard library (libstdc++ here).
  std::string state() const;

  /// Restore a state written by state(); throws InputError when the text is not one.
  void setState(const std::string& text);

  /// A 64-bit fingerprint of the state, the same on every platform: FNV-1a over the next
  /// eight words of a copy of the engine and the kept normal, if any. Equal states give
  /// equal hashes; different ones differ with probability 1 - 2^-64.
  std::uint64_t stateHash() const;

  bool operator==(const Rng& other) const;

 private:
  std::mt19937_64 engine_;
  bool has_spare_normal_ = false;
  double spare_normal_ = 0.0;
};

}  // namespace crater
