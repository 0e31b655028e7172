// The benchmark's yardsticks (bench/reference_step.hpp) must compute the step they stand for:
// otherwise the ratio the benchmark prints compares different work.
//  - its two rotations (Euler-Lagrange with J^-1 and Christoffel C, and Newton-Euler) are two
//    formulations of the same dynamics (docs/model.md) and must fly the same 20 s to round-off;
//  - both must fly the same loop as quadsmc's step (bench/full_step.hpp) once the start-up
//    transient is over: quadsmc's command filter starts at the measured attitude, the
//    reference's at zero, so the first seconds differ and the loops then converge.
#include <catch2/catch.hpp>

#include <cmath>

#include "full_step.hpp"
#include "lean_step.hpp"
#include "reference_step.hpp"

using namespace quadsmc;
using quadsmc_bench::ReferenceStep;
using quadsmc_bench::Rotation;

namespace {

struct Gaps {
  double lagrange_vs_newton = 0;  // whole flight
  double reference_vs_ours = 0;   // t >= 5 s
};

Gaps fly(PlantModel kind) {
  const bool paper = kind == PlantModel::paper;
  quadsmc_bench::FullStep<double> ours(kind);
  ReferenceStep lagrange(paper, Rotation::euler_lagrange), newton(paper, Rotation::newton_euler);
  Gaps gaps;
  for (std::int64_t k = 0; k < 20000; ++k) {
    ours.step(k);
    lagrange.step(k);
    newton.step(k);
    for (int i = 0; i < StateIndex::body_size; ++i) {
      gaps.lagrange_vs_newton = std::max(gaps.lagrange_vs_newton, std::abs(lagrange.x[i] - newton.x[i]));
      if (k >= 5000) gaps.reference_vs_ours = std::max(gaps.reference_vs_ours, std::abs(newton.x[i] - ours.x[i]));
    }
  }
  return gaps;
}

}  // namespace

TEST_CASE("benchmark reference step: both rotations and quadsmc fly the same circle", "[bench][reference]") {
  for (const PlantModel kind : {PlantModel::paper, PlantModel::rigid_body}) {
    INFO((kind == PlantModel::paper ? "paper model" : "rigid body"));
    const Gaps gaps = fly(kind);
    CHECK(gaps.lagrange_vs_newton < 1e-9);
    CHECK(gaps.reference_vs_ours < 1e-5);
  }
}

// The lean yardstick (bench/lean_step.hpp) flies the same loop as the Newton-Euler reference: the
// same formulas written out, so the same flight to round-off in double.
TEST_CASE("benchmark lean step: the same flight as the reference step", "[bench][reference]") {
  for (const bool paper : {true, false}) {
    INFO((paper ? "paper model" : "rigid body"));
    quadsmc_bench::LeanStep<double> lean(paper);
    quadsmc_bench::LeanStep<float> lean_float(paper);
    ReferenceStep reference(paper, Rotation::newton_euler);
    double gap = 0, gap_float = 0;
    for (std::int64_t k = 0; k < 20000; ++k) {
      lean.step(k);
      lean_float.step(k);
      reference.step(k);
      for (int i = 0; i < StateIndex::body_size; ++i) {
        gap = std::max(gap, std::abs(lean.x[i] - reference.x[i]));
        gap_float = std::max(gap_float, std::abs(double(lean_float.x[i]) - reference.x[i]));
      }
    }
    CHECK(gap < 1e-12);       // measured 0 to 4e-15, depending on the compiler's flags
    CHECK(gap_float < 1e-4);  // float's round-off over 20 s: measured 3.2e-5
  }
}
