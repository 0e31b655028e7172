// The AVX2 kernels: 4 doubles or 8 floats per packet. Built with -mavx2 and without FMA.
#include "engine/lanes/packet_plant.hpp"

namespace quadsmc::lanes {

const Kernel<double>* avx2_kernel_double() {
  static const Kernel<double> k = make_kernel<double, 4, isa::avx2>("avx2");
  return &k;
}

const Kernel<float>* avx2_kernel_float() {
  static const Kernel<float> k = make_kernel<float, 8, isa::avx2>("avx2");
  return &k;
}

}  // namespace quadsmc::lanes
