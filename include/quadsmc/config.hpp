// quadsmc: build-configuration checks shared by every header.
#pragma once

// The controller's safety rests on NaN and infinity checks (std::isfinite). Fast math
// lets the compiler assume they never happen and delete them, and reorders sums so the
// same run no longer gives the same bits. Refuse to build rather than fly without them.
#if defined(__FAST_MATH__) || (defined(__FINITE_MATH_ONLY__) && __FINITE_MATH_ONLY__)
#error "quadsmc must not be compiled with fast-math or finite-math-only: they delete the NaN/infinity guards of the controller and break bit-reproducibility."
#endif

// Small functions of the controller's hot path that the compiler must not leave as calls at -O2
// (the call and its argument shuffling cost as much as the body on a Cortex-M4F).
#if defined(__GNUC__)
#define QUADSMC_ALWAYS_INLINE __attribute__((always_inline))
#else
#define QUADSMC_ALWAYS_INLINE
#endif

// Fixed-count loops of the hot path, unrolled whatever the optimisation flags.
#if defined(__GNUC__)
#define QUADSMC_UNROLL _Pragma("GCC unroll 8")
#else
#define QUADSMC_UNROLL
#endif

#define QUADSMC_VERSION_MAJOR 0
#define QUADSMC_VERSION_MINOR 1
#define QUADSMC_VERSION_PATCH 0
#define QUADSMC_VERSION_STRING "0.1.0"
