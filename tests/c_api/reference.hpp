/* The C test's yardstick: the same updates through the C++ API directly (reference.cpp), its
 * vehicle and configuration built from the C++ presets, not from the C structs. */
#ifndef QUADSMC_TESTS_C_API_REFERENCE_H
#define QUADSMC_TESTS_C_API_REFERENCE_H

#include "quadsmc/c/quadsmc.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The controllers the reference builds: the sliding-mode law's QUADSMC_ALGORITHM_* values, and
 * the baselines. */
#define REFERENCE_LAW_GEOMETRIC 2
#define REFERENCE_LAW_PID 3

/* (Re)builds the reference controller of `preset` (QUADSMC_PRESET_*) for `frame_convention`:
 * with QUADSMC_ALGORITHM_FIRST_ORDER the preset configuration at control_rate_hz; with
 * QUADSMC_ALGORITHM_SUPER_TWISTING, REFERENCE_LAW_GEOMETRIC or REFERENCE_LAW_PID the design of
 * that controller for the vehicle with the default budget. */
void reference_init_f(int preset, float control_rate_hz, int frame_convention, int law);
void reference_update_f(const quadsmc_state_f* state, const quadsmc_setpoint_f* setpoint, float dt,
                        quadsmc_output_f* output);
void reference_init_d(int preset, double control_rate_hz, int frame_convention, int law);
void reference_update_d(const quadsmc_state_d* state, const quadsmc_setpoint_d* setpoint, double dt,
                        quadsmc_output_d* output);
/* What validate() says of the preset vehicle with mass set to `mass`. */
const char* reference_vehicle_error_f(int preset, float mass);

#ifdef __cplusplus
}
#endif

#endif
