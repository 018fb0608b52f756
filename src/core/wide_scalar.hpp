// The scalar backend of the wide type: one lane, a double and a bool. The contact law
// (contact_law.hpp) and the pair geometry (pair_geometry.hpp) are templates on the number
// type; with double they are the pair-at-a-time code of the walls, the snapshot's force
// query, the kernel's tail, and the reference the wider backends are tested against.
//
// Every backend offers the same operations and nothing else: arithmetic (+ - * /, unary -,
// sqrtOf, minOf, maxOf, absOf, copySign), compare and select (< > ==, & | ! on masks,
// select, keep, anyLane, countLanes), load and store (of doubles and of the pairs' one-byte
// states), gather and scatter. Each operation gives, lane by lane, the bits of the scalar one
// here, which is what makes every backend give the scalar law's bits:
//   minOf(a, b) is std::min(a, b) = (b < a ? b : a); maxOf(a, b) is std::max(a, b) =
//   (a < b ? b : a), NaNs and signed zeros included; absOf clears the sign bit, copySign
//   joins one's magnitude to the other's sign, and -v flips the sign bit.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>

namespace crater {

inline double sqrtOf(double a) { return std::sqrt(a); }
inline double minOf(double a, double b) { return std::min(a, b); }
inline double maxOf(double a, double b) { return std::max(a, b); }
inline double absOf(double a) { return std::abs(a); }
inline double copySign(double magnitude, double sign) { return std::copysign(magnitude, sign); }
inline double select(bool m, double a, double b) { return m ? a : b; }  ///< m ? a : b
inline double keep(bool m, double a) { return m ? a : 0.0; }             ///< m ? a : +0.0
inline bool anyLane(bool m) { return m; }
inline int countLanes(bool m) { return m ? 1 : 0; }

/// One pair at a time. The law never branches on a lane's state with this backend
/// (kSkipsQuietLanes false): a loop of such pairs stays free of branches, which the compiler
/// may vectorise itself.
struct ScalarBackend {
  using V = double;
  using M = bool;
  static constexpr std::size_t kLanes = 1;
  static constexpr bool kSkipsQuietLanes = false;
  static constexpr bool kRecordGather = false;

  static M mask(bool all) { return all; }
  static V load(const double* p) { return *p; }
  static void store(double* p, V v) { *p = v; }
  /// A pair state (0, 1, 2) as a number, and back.
  static V loadStates(const std::uint8_t* p) { return static_cast<double>(*p); }
  static void storeStates(std::uint8_t* p, V v) { *p = static_cast<std::uint8_t>(v); }
  static V gather(const double* base, const std::uint32_t* index) { return base[*index]; }
  static void scatter(double* base, const std::uint32_t* index, V v) { base[*index] = v; }
};

}  // namespace crater
