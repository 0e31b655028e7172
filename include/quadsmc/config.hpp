// quadsmc: build-configuration checks shared by every header.
#pragma once

// The controller's safety rests on NaN and infinity checks (std::isfinite). Fast math
// lets the compiler assume they never happen and delete them, and reorders sums so the
// same run no longer gives the same bits. Refuse to build rather than fly without them.
#if defined(__FAST_MATH__) || (defined(__FINITE_MATH_ONLY__) && __FINITE_MATH_ONLY__)
#error "quadsmc must not be compiled with fast-math or finite-math-only: they delete the NaN/infinity guards of the controller and break bit-reproducibility."
#endif

#define QUADSMC_VERSION_MAJOR 0
#define QUADSMC_VERSION_MINOR 1
#define QUADSMC_VERSION_PATCH 0
#define QUADSMC_VERSION_STRING "0.1.0"
