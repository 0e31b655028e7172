// Fuzz target: the reader of a killed campaign shard's temporary (campaign --resume), which is
// untrusted input. Property: any temporary is refused (exit 2) or resumed to a shard that is an
// uninterrupted run's in everything the reader can check without flying again: its header (the
// "# file:" line aside, which may name the campaign file by another path), its columns, its row
// count and, in every row, the flight, the grid point, the swept values and the draws. A kept
// row's results (RMS, tilt, steps, outcome) need only be in range and in quad_sim's form.
#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include "campaign/campaign.hpp"
#include "cli/commands.hpp"

namespace {

// The corpus's campaign: tests/quad_sim/small_campaign.toml (30 flights of 1 s), shard 1 of 2.
const char* const kCampaign = R"([scenario]
traj = "circle"
duration = 1.0
initial_position = [1.0, 0.0, 1.0]
[plant]
model = "rigid"
[output]
settle_time = 0.5
[campaign]
flights = 5
seed = 11
[campaign.criteria]
max_rms_position = 0.01
[[campaign.uncertain]]
key = "plant.mass_error"
distribution = "uniform"
low = -0.2
high = 0.2
[[campaign.uncertain]]
key = "plant.wind_velocity[0]"
distribution = "normal"
mean = 0.0
sigma = 1.0
[[campaign.sweep]]
name = "lambda_xyz"
keys = ["gains.lambda[0]", "gains.lambda[1]", "gains.lambda[2]"]
values = [2.0, 3.0, 4.0]
[[campaign.sweep]]
keys = ["gains.k[2]"]
values = [2.0, 4.0]
)";

std::vector<std::string> lines_of(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// A row up to its results: flight, point, swept values and draws.
std::string identity_of(const std::string& row, std::size_t fields) {
  std::size_t at = 0;
  for (std::size_t i = 0; i < fields && at != std::string::npos; ++i) at = row.find(',', at + 1);
  return row.substr(0, at);
}

bool same_as_checked(const std::vector<std::string>& got, const std::vector<std::string>& want) {
  if (got.size() != want.size()) return false;
  std::size_t identity_fields = 0;
  for (std::size_t i = 0; i < want.size(); ++i) {
    const std::string& w = want[i];
    if (w.rfind("# file: ", 0) == 0) {
      if (got[i].rfind("# file: ", 0) != 0) return false;
    } else if (w.empty() || w[0] == '#' || w.rfind("flight,", 0) == 0) {
      if (got[i] != w) return false;
      if (w.rfind("flight,", 0) == 0) {
        identity_fields =
            std::size_t(std::count(w.begin(), w.begin() + std::ptrdiff_t(w.find(",rms_position")), ',')) + 1;
      }
    } else if (identity_of(got[i], identity_fields) != identity_of(w, identity_fields)) {
      return false;
    }
  }
  return true;
}

// quad_sim campaign with its summary on stderr sent to /dev/null
int run_quietly(const std::vector<std::string>& args) {
  const int saved = ::dup(2), null = ::open("/dev/null", O_WRONLY);
  ::dup2(null, 2);
  const int rc = quadsmc::sim::campaign_command(args);
  ::dup2(saved, 2);
  ::close(null);
  ::close(saved);
  return rc;
}

const std::vector<std::string>& reference() {  // an uninterrupted run of the shard, in a directory of its own
  static const std::vector<std::string> lines = [] {
    char dir[] = "/tmp/quadsmc_fuzz_campaign_resume_XXXXXX";
    if (::mkdtemp(dir) == nullptr || ::chdir(dir) != 0) std::abort();
    static std::string made = dir;
    std::atexit([] {  // what the target made goes with it
      for (const char* f : {"small.toml", "whole.csv", "s.csv", "s.csv.partial", "s.csv.partial.writer"})
        std::remove(f);
      ::rmdir(made.c_str());
    });
    std::ofstream("small.toml") << kCampaign;
    if (run_quietly({"small.toml", "--shard", "1/2", "--threads", "1", "--out", "whole.csv"}) != 0) std::abort();
    return lines_of("whole.csv");
  }();
  return lines;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::vector<std::string>& whole = reference();
  std::remove("s.csv");
  {
    std::ofstream partial("s.csv.partial", std::ios::binary | std::ios::trunc);
    partial.write(reinterpret_cast<const char*>(data), std::streamsize(size));
  }
  const int rc = run_quietly({"small.toml", "--shard", "1/2", "--threads", "1", "--out", "s.csv", "--resume"});
  if (rc != 0 && rc != 2) std::abort();
  if (rc == 0 && !same_as_checked(lines_of("s.csv"), whole)) std::abort();  // a row kept the campaign never wrote
  std::remove("s.csv");
  std::remove("s.csv.partial");
  return 0;
}
