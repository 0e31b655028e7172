// The SSE2 kernels (every x86-64 processor): 2 doubles or 4 floats per packet.
#include "packet_plant.hpp"

namespace quadsmc::lanes {

const Kernel<double>* sse2_kernel_double() {
  static const Kernel<double> k = make_kernel<double, 2, isa::sse2>("sse2");
  return &k;
}

const Kernel<float>* sse2_kernel_float() {
  static const Kernel<float> k = make_kernel<float, 4, isa::sse2>("sse2");
  return &k;
}

}  // namespace quadsmc::lanes
