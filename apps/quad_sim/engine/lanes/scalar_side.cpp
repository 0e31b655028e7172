// The baseline side of the kernels: the scalar sine and cosine the packs fall back to, the
// processor test, and empty entries for kernels this build leaves out.
#include "engine/lanes/kernel.hpp"
#include "engine/lanes/pack.hpp"

namespace quadsmc::lanes {

SinCos<double> scalar_sin_cos(double x) { return quadsmc::sin_cos(x); }
SinCos<float> scalar_sin_cos(float x) { return quadsmc::sin_cos(x); }

bool processor_has_avx2() {
#if defined(QUADSMC_LANES_AVX2) && (defined(__GNUC__) || defined(__clang__))
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx2");
#else
  return false;
#endif
}

#if !defined(QUADSMC_LANES_AVX2)
const Kernel<double>* avx2_kernel_double() { return nullptr; }
const Kernel<float>* avx2_kernel_float() { return nullptr; }
#endif

}  // namespace quadsmc::lanes
