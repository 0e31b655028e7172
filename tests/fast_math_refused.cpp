// Compiled with fast-math by a test that expects the build to fail with quadsmc's message.
#include <quadsmc/firmware.hpp>
int main() { return 0; }
