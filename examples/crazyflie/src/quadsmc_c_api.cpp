// quadsmc's C API, compiled here with the firmware's C++ compiler and flags (Kbuild adds its
// directory, $(QUADSMC_ROOT)/src/c_api, to the include path).
#include "quadsmc_c.cpp"
