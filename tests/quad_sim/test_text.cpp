// apps/quad_sim/io/text.hpp: numbers read back from files quad_sim wrote, as untrusted input.
#include <catch2/catch.hpp>

#include <cstdint>
#include <string>

#include "io/text.hpp"

using namespace quadsmc::sim;

TEST_CASE("A whole number is read back only in the form quad_sim writes it, within its range", "[quad_sim][text]") {
  std::int64_t v = -1;
  CHECK(written_whole("42", 0, 100, v));
  CHECK(v == 42);
  CHECK(written_whole("-3", -5, 5, v));
  for (const char* bad : {"", "042", "+42", "42 ", " 42", "4.2", "0x2a", "1e2", "99999999999999999999"}) {
    INFO("'" << bad << "'");
    CHECK_FALSE(written_whole(bad, -1000, 1000, v));
  }
  CHECK_FALSE(written_whole("101", 0, 100, v));
  CHECK_FALSE(written_whole("-1", 0, 100, v));
}

TEST_CASE("A number is read back only in its shortest round-trip form", "[quad_sim][text]") {
  double v = 0;
  CHECK(written_number(format_number(0.1), 0, 1, v));
  CHECK_FALSE(written_number("0.10", 0, 1, v));  // reads as 0.1, but quad_sim writes "0.1"
  CHECK_FALSE(written_number("nan", -1, 1, v));
  CHECK_FALSE(written_number("2", 0, 1, v));
}

TEST_CASE("A temporary cut within its header is told from one with another header", "[quad_sim][text]") {
  const std::string header = "# quad_sim 1\n# command: quad_sim --batch 4\n# BEGIN\n# dt = 0.001\n# END\nflight,seed\n";
  const std::string free = "# command: ";
  SECTION("every start of the header is a cut header, the whole header is not") {
    for (std::size_t n = 0; n < header.size(); ++n) {
      INFO("the first " << n << " characters");
      CHECK(is_cut_header(header.substr(0, n), header, free));
    }
    CHECK_FALSE(is_cut_header(header, header, free));
    CHECK_FALSE(is_cut_header(header + "0,1\n", header, free));
  }
  SECTION("the free line may differ: a resume from another command line") {
    CHECK(is_cut_header("# quad_sim 1\n# command: quad_sim --batch 4 --threads 2\n# BEG", header, free));
    CHECK(is_cut_header("# quad_sim 1\n# comm", header, free));
    CHECK(is_cut_header("# quad_sim 1\n# command: quad_sim --resume", header, free));
    CHECK_FALSE(is_cut_header("# quad_sim 1\n# commander\n", header, free));
  }
  SECTION("any other difference is not a cut header") {
    CHECK_FALSE(is_cut_header("# quad_sim 2\n", header, free));
    CHECK_FALSE(is_cut_header("# quad_sim 1\n# command: x\n# BEGIN\n# dt = 0.002\n", header, free));
    CHECK_FALSE(is_cut_header("# quad_sim 1\n# command: x\n# BEGIN\n# dt = 0.0011", header, free));
    CHECK_FALSE(is_cut_header("garbage", header, free));
    CHECK_FALSE(is_cut_header("# quad_sim 1\n# command: x\n# BEGIN\n# dt = 0.001\n# END\nflight,seed,x", header, free));
  }
}
