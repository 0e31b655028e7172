// RK4: convergence order on a problem with an exact solution, and exactness on polynomials.
#include <catch2/catch.hpp>

#include <cmath>

#include <quadsmc/sim/rk4.hpp>

#include "support.hpp"

namespace {

using Vec2d = Eigen::Matrix<double, 2, 1>;

// Harmonic oscillator x'' = -w^2 x, x(0) = 1, x'(0) = 0: x(t) = cos(w t).
template <class Scalar>
Scalar oscillator_error(Scalar dt, int steps, Scalar w) {
  using Vec2 = Eigen::Matrix<Scalar, 2, 1>;
  const auto f = [w](Scalar, const Vec2& x) -> Vec2 { return Vec2(x[1], -w * w * x[0]); };
  Vec2 x(Scalar(1), Scalar(0));
  for (int k = 0; k < steps; ++k) x = quadsmc::rk4_step(f, Scalar(k) * dt, x, dt);
  const Scalar t_end = Scalar(steps) * dt;
  return std::hypot(x[0] - std::cos(w * t_end), x[1] + w * std::sin(w * t_end));
}

// Step sizes where the truncation error dominates rounding: larger steps for float.
template <class Scalar>
struct OrderCase;
template <>
struct OrderCase<double> {
  static constexpr double dt = 0.1;
};
template <>
struct OrderCase<float> {
  static constexpr float dt = 0.4f;
};

}  // namespace

TEMPLATE_TEST_CASE("RK4 converges with order 4 on the harmonic oscillator", "[rk4]", float, double) {
  using Scalar = TestType;
  const Scalar w = Scalar(1);
  const Scalar t_end = Scalar(8);
  Scalar dt = OrderCase<Scalar>::dt;
  Scalar previous = Scalar(0);
  for (int level = 0; level < 3; ++level, dt /= Scalar(2)) {
    const int steps = static_cast<int>(std::lround(double(t_end / dt)));
    const Scalar error = oscillator_error(dt, steps, w);
    REQUIRE(error > Scalar(0));
    if (level > 0) {
      const double order = std::log2(double(previous) / double(error));
      INFO("dt = " << dt << ", error = " << error << ", measured order = " << order);
      CHECK(order >= 3.8);
      CHECK(order <= 4.3);
    }
    previous = error;
  }
}

TEMPLATE_TEST_CASE("RK4 is exact in one step when the solution is a cubic or a quartic", "[rk4]", float, double) {
  using Scalar = TestType;
  // x' = 3 t^2 - 4 t + 1 -> x = t^3 - 2 t^2 + t + c; x' = 4 t^3 -> x = t^4 + c
  const auto cubic = [](Scalar t, const Scalar&) { return Scalar(3) * t * t - Scalar(4) * t + Scalar(1); };
  const auto quartic = [](Scalar t, const Scalar&) { return Scalar(4) * t * t * t; };
  const auto cubic_solution = [](Scalar t) { return t * t * t - Scalar(2) * t * t + t + Scalar(0.5); };
  const Scalar t0 = Scalar(0.75), dt = Scalar(1.25);
  const Scalar x1 = quadsmc::rk4_step(cubic, t0, cubic_solution(t0), dt);
  CHECK(x1 == Approx(cubic_solution(t0 + dt)).epsilon(double(quadsmc_test::Tol<Scalar>::relative)));
  const Scalar q1 = quadsmc::rk4_step(quartic, t0, Scalar(std::pow(t0, 4)), dt);
  CHECK(q1 == Approx(std::pow(t0 + dt, 4)).epsilon(double(quadsmc_test::Tol<Scalar>::relative)));
  // A quintic is not integrated exactly: the check above can fail.
  const auto quintic = [](Scalar t, const Scalar&) { return Scalar(5) * t * t * t * t; };
  const Scalar p1 = quadsmc::rk4_step(quintic, t0, Scalar(std::pow(t0, 5)), dt);
  CHECK(std::abs(double(p1) - std::pow(double(t0 + dt), 5)) > 1e-3);
}
