// sin_cos and arctan against a reference of higher precision: long double (x87, 64-bit
// mantissa) for double, double for float. Errors in units of the last place of the result.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>

#include <quadsmc/core/trig.hpp>

#include "support.hpp"

namespace {

using quadsmc_test::same_bits;

// ulp of the Scalar nearest to `reference`
template <class Scalar>
long double ulp_at(long double reference) {
  const Scalar a = static_cast<Scalar>(std::fabs(reference));
  return static_cast<long double>(std::nextafter(a, std::numeric_limits<Scalar>::infinity()) - a);
}

struct Worst {
  long double sin_ulp = 0, cos_ulp = 0, sin_abs = 0, cos_abs = 0;
};

template <class Scalar>
Worst sin_cos_errors(double range, int samples, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> uniform(-range, range);
  Worst w;
  for (int i = 0; i < samples; ++i) {
    const Scalar x = static_cast<Scalar>(uniform(rng));
    const quadsmc::SinCos<Scalar> sc = quadsmc::sin_cos(x);
    const long double rs = std::sin(static_cast<long double>(x)), rc = std::cos(static_cast<long double>(x));
    const long double es = std::fabs(static_cast<long double>(sc.sin) - rs);
    const long double ec = std::fabs(static_cast<long double>(sc.cos) - rc);
    w.sin_ulp = std::fmax(w.sin_ulp, es / ulp_at<Scalar>(rs));
    w.cos_ulp = std::fmax(w.cos_ulp, ec / ulp_at<Scalar>(rc));
    w.sin_abs = std::fmax(w.sin_abs, es);
    w.cos_abs = std::fmax(w.cos_abs, ec);
  }
  return w;
}

template <class Scalar>
long double arctan_error(double range, int samples, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  long double worst = 0;
  for (int i = 0; i < samples; ++i) {
    const double u = uniform(rng);
    const Scalar x = static_cast<Scalar>(range * u * u * u);  // dense near 0, reaching |x| = range
    const long double reference = std::atan(static_cast<long double>(x));
    const long double e = std::fabs(static_cast<long double>(quadsmc::arctan(x)) - reference);
    worst = std::fmax(worst, e / ulp_at<Scalar>(reference));
  }
  return worst;
}

}  // namespace

TEST_CASE("sin_cos in double: within 1.5 ulp on [-pi, pi], 2.5 ulp and 2^-52 absolute to 1e5", "[trig]") {
  const Worst near = sin_cos_errors<double>(M_PI, 400000, 1);
  CHECK(near.sin_ulp <= 1.5L);
  CHECK(near.cos_ulp <= 1.5L);
  const Worst far = sin_cos_errors<double>(1e5, 400000, 2);
  CHECK(far.sin_ulp <= 2.5L);
  CHECK(far.cos_ulp <= 2.5L);
  CHECK(far.sin_abs <= std::ldexp(1.0L, -52));
  CHECK(far.cos_abs <= std::ldexp(1.0L, -52));
}

TEST_CASE("sin_cos in float: within 2 ulp on [-pi, pi], 1.5 * 2^-24 absolute to 1e4", "[trig]") {
  const Worst near = sin_cos_errors<float>(M_PI, 400000, 3);
  CHECK(near.sin_ulp <= 2.0L);
  CHECK(near.cos_ulp <= 2.0L);
  // near the zeros of sin and cos far from 0, the error relative to the tiny result grows
  // (the reduction's rounding is absolute), so the far range is held in absolute terms
  const Worst far = sin_cos_errors<float>(1e4, 400000, 4);
  CHECK(far.sin_abs <= 1.5L * std::ldexp(1.0L, -24));
  CHECK(far.cos_abs <= 1.5L * std::ldexp(1.0L, -24));
}

TEST_CASE("sin_cos: exact values, symmetry, quadrant boundaries, the slow path, non-finite input", "[trig]") {
  for (const double x : {0.0, -0.0}) {
    const auto sc = quadsmc::sin_cos(x);
    CHECK(same_bits(sc.sin, x));  // sin(+-0) = +-0
    CHECK(same_bits(sc.cos, 1.0));
  }
  // odd sine, even cosine, bit for bit (the reduction is symmetric)
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> uniform(0.0, 50.0);
  for (int i = 0; i < 1000; ++i) {
    const double x = uniform(rng);
    const auto p = quadsmc::sin_cos(x), m = quadsmc::sin_cos(-x);
    CHECK(same_bits(m.sin, -p.sin));
    CHECK(same_bits(m.cos, p.cos));
  }
  // on both sides of the quadrant boundaries x = k pi/4 (odd k), where the reduction switches
  for (int k = -15; k <= 15; k += 2) {
    const double b = k * M_PI / 4;
    const long double bound = std::fabs(b) <= M_PI ? 1.5L : 2.5L;
    for (const double x : {std::nextafter(b, -1e9), b, std::nextafter(b, 1e9)}) {
      const auto sc = quadsmc::sin_cos(x);
      const long double rs = std::sin(static_cast<long double>(x)), rc = std::cos(static_cast<long double>(x));
      CHECK(std::fabs(sc.sin - rs) / ulp_at<double>(rs) <= bound);
      CHECK(std::fabs(sc.cos - rc) / ulp_at<double>(rc) <= bound);
    }
  }
  // beyond the fast range: the standard library's values exactly
  for (const double x : {1.5e5, -3e7, 1e300}) {
    CHECK(same_bits(quadsmc::sin_cos(x).sin, std::sin(x)));
    CHECK(same_bits(quadsmc::sin_cos(x).cos, std::cos(x)));
  }
  CHECK(same_bits(quadsmc::sin_cos(2e4f).sin, std::sin(2e4f)));
  // NaN and infinity give NaN, with no FP exception (the test runner traps invalid)
  for (const double x : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
                         -std::numeric_limits<double>::infinity()}) {
    CHECK(std::isnan(quadsmc::sin_cos(x).sin));
    CHECK(std::isnan(quadsmc::sin_cos(x).cos));
    CHECK(std::isnan(quadsmc::sin_cos(static_cast<float>(x)).sin));
  }
}

TEST_CASE("arctan: within 1 ulp in double and 3 ulp in float, limits and signs", "[trig]") {
  CHECK(arctan_error<double>(1e3, 400000, 6) <= 1.0L);
  CHECK(arctan_error<double>(1e12, 100000, 7) <= 1.0L);
  CHECK(arctan_error<float>(1e3, 400000, 8) <= 3.0L);
  CHECK(arctan_error<float>(1e12, 100000, 9) <= 3.0L);
  CHECK(same_bits(quadsmc::arctan(-0.0), -0.0));
  CHECK(same_bits(quadsmc::arctan(0.0f), 0.0f));
  const double inf = std::numeric_limits<double>::infinity();
  CHECK(quadsmc::arctan(inf) == Approx(M_PI / 2).epsilon(1e-16));
  CHECK(quadsmc::arctan(-inf) == Approx(-M_PI / 2).epsilon(1e-16));
  CHECK(std::isnan(quadsmc::arctan(std::numeric_limits<double>::quiet_NaN())));
  CHECK(std::isnan(quadsmc::arctan(std::numeric_limits<float>::quiet_NaN())));
  // odd, bit for bit
  for (const double x : {1e-300, 0.3, 0.5, 0.9, 1.0, 1.3, 2.0, 2.5, 1e5}) {
    CHECK(same_bits(quadsmc::arctan(-x), -quadsmc::arctan(x)));
  }
}
