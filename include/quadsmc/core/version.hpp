// quadsmc: the library's version (the CMake project's, checked by a test).
#pragma once

#define QUADSMC_VERSION_MAJOR 0
#define QUADSMC_VERSION_MINOR 3
#define QUADSMC_VERSION_PATCH 0
#define QUADSMC_VERSION_STRING "0.3.0"
