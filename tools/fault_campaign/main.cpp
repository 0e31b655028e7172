// quadsmc_fault_campaign: seeded random scenarios that attack the controller; see
// tools/fault_campaign/fault_campaign.hpp. Exit 0 when no check broke in any update, 1 otherwise.
//   quadsmc_fault_campaign [--scenarios N] [--updates N] [--seed N] [--threads N]
#include <chrono>
#include <cinttypes>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "fault_campaign.hpp"
#include "io/text.hpp"

int main(int argc, char** argv) {
  using namespace quadsmc::sim;
  CampaignSpec spec;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help") {
      std::puts(
          "usage: quadsmc_fault_campaign [--scenarios N (1000)] [--updates N (2000)] [--seed N (1)] [--threads N (0: all)]");
      return 0;
    }
    if (i + 1 >= argc) {
      std::fprintf(stderr, "quadsmc_fault_campaign: %s: missing value\n", a.c_str());
      return 2;
    }
    double v = 0;
    try {
      v = parse_number(argv[++i]);
    } catch (const std::exception&) {
      v = -1;
    }
    if (!(v >= 0 && v <= 1e12) || v - double(std::int64_t(v)) > 0) {
      std::fprintf(stderr, "quadsmc_fault_campaign: %s: expected a whole number in [0, 1e12], got '%s'\n", a.c_str(),
                   argv[i]);
      return 2;
    }
    if (a == "--scenarios")
      spec.scenarios = std::int64_t(v);
    else if (a == "--updates")
      spec.updates = std::int64_t(v);
    else if (a == "--seed")
      spec.seed = std::uint64_t(v);
    else if (a == "--threads")
      spec.threads = unsigned(v);
    else {
      std::fprintf(stderr, "quadsmc_fault_campaign: %s: unknown option (see --help)\n", a.c_str());
      return 2;
    }
  }
  const auto start = std::chrono::steady_clock::now();
  const CampaignResult r = run_campaign(spec);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::int64_t broken = 0;
  std::printf("fault campaign: %" PRId64 " scenarios x %" PRId64 " updates = %" PRId64
              " controller updates, seed %" PRIu64 ", %.1f s\n",
              r.scenarios, spec.updates, r.updates, spec.seed, seconds);
  std::printf("faults injected:\n");
  for (int f = 0; f < fault_count; ++f) std::printf("  %10" PRId64 "  %s\n", r.injected[std::size_t(f)], fault_name(f));
  std::printf("checks (updates that broke each):\n");
  for (int c = 0; c < check_count; ++c) {
    std::printf("  %10" PRId64 "  %s\n", r.violations[std::size_t(c)], check_name(c));
    broken += r.violations[std::size_t(c)];
  }
  if (broken > 0) {
    std::printf("FAILED: first in scenario %" PRId64 " (%s); rerun it with --seed %" PRIu64 "\n",
                r.first_failing_scenario, r.first_failure.c_str(), spec.seed);
    return 1;
  }
  std::printf("%" PRId64 " passed, 0 failed\n", r.updates);
  return 0;
}
