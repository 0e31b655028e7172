// Catch2's main with floating-point traps: an operation inside the library that makes a NaN
// or an infinity (invalid, divide-by-zero, overflow) stops the test that caused it (SIGFPE).
#define CATCH_CONFIG_RUNNER
#include <catch2/catch.hpp>

#include <cfenv>

int main(int argc, char* argv[]) {
  feenableexcept(FE_INVALID | FE_DIVBYZERO | FE_OVERFLOW);
  return Catch::Session().run(argc, argv);
}
