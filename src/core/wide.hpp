// The wide type of the batched pair loop, chosen at build time: the widest backend the
// compiler targets (AVX-512 where __AVX512F__ is defined, as -march=native gives on a machine
// that has it; else AVX2; else scalar), or the one the CMake option CRATER_WIDE names
// (auto | scalar | avx2 | avx512), which defines CRATER_WIDE_SCALAR, CRATER_WIDE_AVX2 or
// CRATER_WIDE_AVX512. The scalar backend is always built; every backend the compiler targets
// is built too, so that the tests hold each one to the scalar law's bits.
#pragma once

#include "core/wide_avx2.hpp"
#include "core/wide_avx512.hpp"
#include "core/wide_scalar.hpp"

namespace crater {

#if defined(CRATER_WIDE_SCALAR)
using WideBackend = ScalarBackend;
#elif defined(CRATER_WIDE_AVX2)
#if !defined(__AVX2__)
#error "CRATER_WIDE=avx2 needs a compiler targeting AVX2 (-mavx2 or -march=native)"
#endif
using WideBackend = Avx2Backend;
#elif defined(CRATER_WIDE_AVX512) || defined(__AVX512F__)
#if !defined(__AVX512F__)
#error "CRATER_WIDE=avx512 needs a compiler targeting AVX-512 (-mavx512f or -march=native)"
#endif
using WideBackend = Avx512Backend;
#elif defined(__AVX2__)
using WideBackend = Avx2Backend;
#else
using WideBackend = ScalarBackend;
#endif

}  // namespace crater
