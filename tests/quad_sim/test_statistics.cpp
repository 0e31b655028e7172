// apps/quad_sim/campaign/statistics.hpp against published values.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "campaign/statistics.hpp"

using namespace quadsmc::sim;

TEST_CASE("The Wilson interval gives Newcombe's (1998) published 95 % intervals", "[quad_sim][statistics]") {
  // Newcombe, "Two-sided confidence intervals for the single proportion", Stat. Med. 17 (1998),
  // Table II, method 3 (score interval without continuity correction), to 4 decimals
  struct Case {
    long long failures, trials;
    double low, high;
  };
  for (const Case c : {Case{81, 263, 0.2553, 0.3662}, Case{15, 148, 0.0624, 0.1605}, Case{0, 20, 0.0, 0.1611},
                       Case{1, 29, 0.0061, 0.1718}}) {
    const auto [low, high] = wilson_interval(c.failures, c.trials);
    CHECK(low == Approx(c.low).margin(5e-5));
    CHECK(high == Approx(c.high).margin(5e-5));
  }
}

TEST_CASE("The Wilson interval stays in [0, 1] and is [0, 1] without trials", "[quad_sim][statistics]") {
  CHECK(wilson_interval(0, 0) == std::make_pair(0.0, 1.0));
  const auto [low, high] = wilson_interval(20, 20);
  CHECK(high == Approx(1.0).epsilon(0));
  CHECK(low == Approx(0.8389).margin(5e-5));  // mirror of 0 of 20
}

TEST_CASE("Nearest-rank percentiles pick a value of the data", "[quad_sim][statistics]") {
  // the nearest-rank method's textbook example: {15, 20, 35, 40, 50}
  const std::vector<double> v = {15, 20, 35, 40, 50};
  CHECK(percentile(v, 5) == Approx(15).epsilon(0));
  CHECK(percentile(v, 30) == Approx(20).epsilon(0));
  CHECK(percentile(v, 40) == Approx(20).epsilon(0));
  CHECK(percentile(v, 50) == Approx(35).epsilon(0));
  CHECK(percentile(v, 100) == Approx(50).epsilon(0));
  CHECK(std::isnan(percentile({}, 50)));
}

TEST_CASE("Tied values share their mean rank", "[quad_sim][statistics]") {
  CHECK(ranks({3, 1, 2, 2}) == std::vector<double>{3, 0, 1.5, 1.5});
  CHECK(ranks({5, 5, 5}) == std::vector<double>{1, 1, 1});
}

TEST_CASE("Spearman's rho gives the textbook value and is 1 for any increasing map", "[quad_sim][statistics]") {
  // IQ against hours of television a week, ten people: rho = -29/165 (no ties)
  const std::vector<double> iq = {106, 100, 86, 101, 99, 103, 97, 113, 112, 110};
  const std::vector<double> tv = {7, 27, 2, 50, 28, 29, 20, 12, 6, 17};
  CHECK(spearman(iq, tv) == Approx(-29.0 / 165.0).margin(1e-12));
  // 1 - 6 sum d^2 / (n (n^2 - 1)), the closed form without ties, as a second formulation
  const std::vector<double> ri = ranks(iq), rt = ranks(tv);
  double d2 = 0;
  for (std::size_t i = 0; i < ri.size(); ++i) d2 += (ri[i] - rt[i]) * (ri[i] - rt[i]);
  CHECK(spearman(iq, tv) == Approx(1 - 6 * d2 / (10.0 * 99.0)).margin(1e-12));
  std::vector<double> cubed;
  for (const double x : iq) cubed.push_back(x * x * x);
  CHECK(spearman(iq, cubed) == Approx(1.0).margin(1e-12));
  CHECK(pearson({1, 2}, {2, 1}) == Approx(0).margin(0));        // fewer than 3 pairs
  CHECK(pearson({1, 1, 1}, {1, 2, 3}) == Approx(0).margin(0));  // a constant side
}
