// The statistics of a campaign's report: a failure rate's confidence interval, percentiles of the
// errors, and the rank correlation that names the parameter the error follows most.
#pragma once
#include <cstdint>
#include <utility>
#include <vector>

namespace quadsmc::sim {

/// The 95 % Wilson score interval of a proportion, `failures` of `trials` (Wilson 1927; Agresti
/// and Coull 1998): {0, 1} for no trials.
std::pair<double, double> wilson_interval(std::int64_t failures, std::int64_t trials);

/// The nearest-rank percentile `p` (0 to 100] of ascending `sorted` values: the smallest value
/// with at least p % of the values at or below it. NaN for no values.
double percentile(const std::vector<double>& sorted, double p);

/// The rank of each value (0 for the smallest); tied values share the mean of their ranks.
std::vector<double> ranks(const std::vector<double>& values);

/// Pearson's correlation coefficient of paired values; 0 for fewer than 3 pairs or a constant side.
double pearson(const std::vector<double>& a, const std::vector<double>& b);

/// Spearman's rank correlation: Pearson's of the ranks (ties at their mean rank).
double spearman(const std::vector<double>& a, const std::vector<double>& b);

}  // namespace quadsmc::sim
