#include "bed/random.hpp"

#include <bit>
#include <cmath>
#include <sstream>

#include "core/errors.hpp"

namespace crater {

namespace {

constexpr double kTwoToMinus53 = 0x1.0p-53;
constexpr std::uint64_t kFnvOffset = 14695981039346656037ull;
constexpr std::uint64_t kFnvPrime = 1099511628211ull;
constexpr const char* kSpareTag = "normal";  // separates the engine words from the kept normal

std::uint64_t fnvMix(std::uint64_t hash, std::uint64_t word) {
  for (int byte = 0; byte < 8; ++byte) {
    hash ^= (word >> (8 * byte)) & 0xffu;
    hash *= kFnvPrime;
  }
  return hash;
}

}  // namespace

Rng::Rng(std::uint64_t seed) : engine_(seed) {}

std::uint64_t Rng::nextU64() { return engine_(); }

double Rng::uniform() { return static_cast<double>(engine_() >> 11) * kTwoToMinus53; }

double Rng::uniform(double a, double b) { return a + (b - a) * uniform(); }

double Rng::normal() {
  if (has_spare_normal_) {
    has_spare_normal_ = false;
    return spare_normal_;
  }
  double u = 0.0, v = 0.0, s = 0.0;
  do {
    u = 2.0 * uniform() - 1.0;
    v = 2.0 * uniform() - 1.0;
    s = u * u + v * v;
  } while (s >= 1.0 || s == 0.0);
  const double m = std::sqrt(-2.0 * std::log(s) / s);
  spare_normal_ = v * m;
  has_spare_normal_ = true;
  return u * m;
}

double Rng::normal(double mean, double sigma) { return mean + sigma * normal(); }

std::uint64_t Rng::uniformIndex(std::uint64_t n) {
  // Words below 2^64 mod n would make the low residues one more likely; skip them.
  const std::uint64_t threshold = (0 - n) % n;
  for (;;) {
    const std::uint64_t word = engine_();
    if (word >= threshold) return word % n;
  }
}

std::string Rng::state() const {
  std::ostringstream out;
  out << engine_ << ' ' << kSpareTag << ' ' << (has_spare_normal_ ? 1 : 0) << ' '
      << std::bit_cast<std::uint64_t>(spare_normal_);
  return out.str();
}

void Rng::setState(const std::string& text) {
  std::istringstream in(text);
  std::mt19937_64 engine;
  std::string tag;
  int has_spare = 0;
  std::uint64_t spare_bits = 0;
  in >> engine >> tag >> has_spare >> spare_bits;
  if (!in || tag != kSpareTag || (has_spare != 0 && has_spare != 1)) {
    throw InputError("random state: not a state written by Rng::state() with this "
                     "standard library (" + std::to_string(text.size()) + " characters)");
  }
  engine_ = engine;
  has_spare_normal_ = has_spare == 1;
  spare_normal_ = std::bit_cast<double>(spare_bits);
}

std::uint64_t Rng::stateHash() const {
  std::mt19937_64 copy = engine_;
  std::uint64_t hash = kFnvOffset;
  for (int i = 0; i < 8; ++i) hash = fnvMix(hash, copy());
  if (has_spare_normal_) hash = fnvMix(hash, std::bit_cast<std::uint64_t>(spare_normal_));
  return hash;
}

bool Rng::operator==(const Rng& other) const {
  return engine_ == other.engine_ && has_spare_normal_ == other.has_spare_normal_ &&
         (!has_spare_normal_ || std::bit_cast<std::uint64_t>(spare_normal_) ==
                                    std::bit_cast<std::uint64_t>(other.spare_normal_));
}

}  // namespace crater
