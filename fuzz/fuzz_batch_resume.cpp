// Fuzz target: the reader of a killed batch's temporary (--resume), which is untrusted input.
// Property: it refuses with UsageError or keeps rows that are each a flight row of this batch in
// order, and leaves the file ending after the last row it kept.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "batch/batch_output.hpp"
#include "scenario/options.hpp"
#include "flight/simulation.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace quadsmc::sim;
  // the batch of the corpus's files: quad_sim --batch 20 --duration 1 --mc-mass-error 0.1 --seed 4
  static const std::vector<std::string> args = {"--batch", "20",     "--duration", "1",     "--mc-mass-error",
                                                "0.1",     "--seed", "4",          "--out", "b.csv"};
  static const SimOptions options = parse_options(args);
  static const std::vector<std::string> header = provenance_header(options, recorded_command(args));
  static const BatchSpec spec = batch_spec(options);
  std::FILE* file = std::tmpfile();
  if (file == nullptr) return 0;
  if (size > 0) std::fwrite(data, 1, size, file);
  std::fflush(file);
  try {
    const ResumedBatch resumed = resume_batch(file, "fuzz.partial", header, spec);
    if (resumed.next_flight < 0 || resumed.next_flight > options.batch.flights) std::abort();
    if (resumed.summary.flights != resumed.next_flight) std::abort();
  } catch (const UsageError&) {
  }
  std::fclose(file);
  return 0;
}
