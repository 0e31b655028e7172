/* The C tests' CHECK(condition, printf arguments...): counts and prints a failure, goes on. */
#ifndef QUADSMC_TESTS_C_API_CHECK_H
#define QUADSMC_TESTS_C_API_CHECK_H

#include <stdio.h>

static int g_failures = 0;

#define CHECK(cond, ...)            \
  do {                              \
    if (!(cond)) {                  \
      ++g_failures;                 \
      fprintf(stderr, "FAILED: ");  \
      fprintf(stderr, __VA_ARGS__); \
      fprintf(stderr, "\n");        \
    }                               \
  } while (0)

#endif /* QUADSMC_TESTS_C_API_CHECK_H */
