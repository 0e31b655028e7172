// The baseline kernels, built with the program's own flags: SSE2 on x86-64 (every such
// processor), 2 doubles or 4 floats per packet; elsewhere the same widths in the platform's
// 128-bit vectors (NEON), or in plain scalars where it has none.
#include "engine/lanes/packet_plant.hpp"

namespace quadsmc::lanes {

namespace {
#if defined(__x86_64__) || defined(_M_X64)
constexpr const char* kBaselineIsa = "sse2";
#else
constexpr const char* kBaselineIsa = "baseline";
#endif
}  // namespace

const Kernel<double>* sse2_kernel_double() {
  static const Kernel<double> k = make_kernel<double, 2, isa::sse2>(kBaselineIsa);
  return &k;
}

const Kernel<float>* sse2_kernel_float() {
  static const Kernel<float> k = make_kernel<float, 4, isa::sse2>(kBaselineIsa);
  return &k;
}

}  // namespace quadsmc::lanes
