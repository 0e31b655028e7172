// quadsmc: build checks and the two inlining macros, shared by every header.
#pragma once

// The controller's safety rests on NaN and infinity checks (std::isfinite). Fast math
// lets the compiler assume they never happen and delete them, and reorders sums so the
// same run no longer gives the same bits. Refuse to build rather than fly without them.
#if defined(__FAST_MATH__) || (defined(__FINITE_MATH_ONLY__) && __FINITE_MATH_ONLY__)
#error \
    "quadsmc must not be compiled with fast-math or finite-math-only: they delete the NaN/infinity guards of the controller and break bit-reproducibility."
#endif

// Used only on the controller's hot path, where the firmware instruction count shows the
// gain (docs/performance.md).
#if defined(__GNUC__)
#define QUADSMC_ALWAYS_INLINE __attribute__((always_inline))
#define QUADSMC_NOINLINE __attribute__((noinline))
#define QUADSMC_UNROLL _Pragma("GCC unroll 8")
#else
#define QUADSMC_ALWAYS_INLINE
#define QUADSMC_NOINLINE
#define QUADSMC_UNROLL
#endif
