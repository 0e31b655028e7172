// Fuzz target: quad_sim merge's shard reader, which takes files from anywhere. Property: any
// content gives exit 0 (a valid shard) or 2 (refused, with a message): no crash, no exit 1.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "campaign/campaign.hpp"
#include "cli/commands.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  char path[] = "/tmp/quadsmc_fuzz_merge_XXXXXX";
  const int fd = ::mkstemp(path);
  if (fd < 0) return 0;
  std::FILE* file = ::fdopen(fd, "w");
  if (size > 0) std::fwrite(data, 1, size, file);
  std::fclose(file);
  std::FILE* quiet = std::freopen("/dev/null", "w", stdout);  // the merge's summary
  static_cast<void>(quiet);
  const int rc = quadsmc::sim::merge_command({path});
  ::unlink(path);
  if (rc != 0 && rc != 2) std::abort();
  return 0;
}
