/* The C API's storage contract (include/quadsmc/c/quadsmc.h): the controller storage inside a
 * struct after a char, on the stack, and in a byte buffer at every offset from 0 to 15. Where it
 * meets quadsmc_controller_alignment_S() every call works; where it does not, init and retune
 * return QUADSMC_ERROR_ALIGNMENT with a message, update writes zeros with
 * QUADSMC_STATUS_ARGUMENT_INVALID, reset does nothing, and not one byte of the storage is
 * written; the same for every controller's init. The run-time queries match the header. The same source is compiled as C99 and as
 * C++ (c_api_storage.cpp includes it). Exit 0 when everything holds. */
#include <stddef.h>
#include <stdio.h>
#include <string.h>

#include "quadsmc/c/quadsmc.h"

#include "check.h"

#define QUADSMC_TEST_STORAGE(S, T, SIZE)                                                                        \
  /* the storage after a char: where the compiler places it, its alignment in C99 (no alignof) */             \
  struct char_then_##S {                                                                                       \
    char tag;                                                                                                  \
    quadsmc_controller_##S controller;                                                                         \
  };                                                                                                           \
  /* One use of the storage at `controller`: init, update, retune, reset, and what each gives. */              \
  static void use_##S(quadsmc_controller_##S* controller, int aligned, const char* where) {                    \
    quadsmc_vehicle_##S vehicle;                                                                               \
    quadsmc_config_##S config;                                                                                 \
    quadsmc_geometric_config_##S geometric;                                                                    \
    quadsmc_pid_config_##S pid;                                                                                \
    quadsmc_state_##S state;                                                                                   \
    quadsmc_setpoint_##S setpoint;                                                                             \
    quadsmc_output_##S out;                                                                                    \
    const char* message = "untouched";                                                                         \
    unsigned char before[SIZE];                                                                                \
    int code, i;                                                                                               \
    quadsmc_vehicle_preset_##S(&vehicle, QUADSMC_PRESET_CRAZYFLIE);                                             \
    quadsmc_config_preset_##S(&config, QUADSMC_PRESET_CRAZYFLIE, (T)500);                                       \
    memset(&state, 0, sizeof state);                                                                           \
    memset(&setpoint, 0, sizeof setpoint);                                                                     \
    state.quaternion[0] = (T)1;                                                                                \
    state.position[2] = (T)1;                                                                                  \
    setpoint.position[2] = (T)1;                                                                               \
    memcpy(before, (const void*)controller, SIZE);                                                             \
    code = quadsmc_init_##S(controller, &vehicle, &config, QUADSMC_FRAME_ENU_FLU, &message);                   \
    if (aligned) {                                                                                             \
      CHECK(code == QUADSMC_OK, #S " %s: init returned %d: %s", where, code, message);                        \
      CHECK(strcmp(message, "untouched") == 0, #S " %s: a successful init changed the message", where);       \
    } else {                                                                                                   \
      CHECK(code == QUADSMC_ERROR_ALIGNMENT, #S " %s: init of misaligned storage returned %d", where, code);   \
      CHECK(strstr(message, "quadsmc_controller_alignment") != NULL, #S " %s: message '%s'", where, message); \
    }                                                                                                          \
    memset(&out, 0xff, sizeof out);                                                                            \
    quadsmc_update_##S(controller, &state, &setpoint, (T)0.002, &out);                                         \
    if (aligned) {                                                                                             \
      CHECK((out.status & (QUADSMC_STATUS_ARGUMENT_INVALID | QUADSMC_STATUS_CONFIG_INVALID)) == 0 &&           \
                out.thrust > (T)0.2 && out.thrust < (T)0.4,                                                    \
            #S " %s: update: status %#lx, thrust %g N", where, (unsigned long)out.status, (double)out.thrust);  \
    } else {                                                                                                   \
      CHECK(out.status == QUADSMC_STATUS_ARGUMENT_INVALID, #S " %s: update status %#lx", where,                \
            (unsigned long)out.status);                                                                        \
      for (i = 0; i < 4; ++i) CHECK(out.motor_command[i] == (T)0, #S " %s: motor %d not off", where, i);       \
    }                                                                                                          \
    message = "untouched";                                                                                     \
    code = quadsmc_retune_##S(controller, &vehicle, &config, &message);                                        \
    CHECK(code == (aligned ? QUADSMC_OK : QUADSMC_ERROR_ALIGNMENT), #S " %s: retune returned %d", where,       \
          code);                                                                                               \
    quadsmc_reset_##S(controller);                                                                             \
    /* the baselines' inits, and the kind query, keep the same contract */                                   \
    quadsmc_geometric_config_default_##S(&geometric);                                                          \
    quadsmc_pid_config_default_##S(&pid);                                                                      \
    code = quadsmc_init_geometric_##S(controller, &vehicle, &geometric, QUADSMC_FRAME_ENU_FLU, &message);      \
    CHECK(code == (aligned ? QUADSMC_OK : QUADSMC_ERROR_ALIGNMENT), #S " %s: geometric init returned %d",     \
          where, code);                                                                                        \
    CHECK(quadsmc_controller_kind_##S(controller) ==                                                           \
              (aligned ? QUADSMC_CONTROLLER_GEOMETRIC : QUADSMC_CONTROLLER_NONE),                              \
          #S " %s: kind %d after the geometric init", where, (int)quadsmc_controller_kind_##S(controller));    \
    code = quadsmc_init_pid_##S(controller, &vehicle, &pid, QUADSMC_FRAME_ENU_FLU, &message);                  \
    CHECK(code == (aligned ? QUADSMC_OK : QUADSMC_ERROR_ALIGNMENT), #S " %s: PID init returned %d", where,     \
          code);                                                                                               \
    memset(&out, 0xff, sizeof out);                                                                            \
    quadsmc_update_##S(controller, &state, &setpoint, (T)0.002, &out);                                         \
    CHECK(aligned ? out.status == 0 && out.thrust > (T)0.2 && out.thrust < (T)0.4                              \
                  : out.status == QUADSMC_STATUS_ARGUMENT_INVALID,                                             \
          #S " %s: PID update: status %#lx, thrust %g N", where, (unsigned long)out.status, (double)out.thrust); \
    quadsmc_reset_##S(controller);                                                                             \
    if (!aligned) {                                                                                            \
      CHECK(memcmp(before, (const void*)controller, SIZE) == 0, #S " %s: a refused call wrote the storage",    \
            where);                                                                                            \
    }                                                                                                          \
  }                                                                                                            \
  static void storage_##S(void) {                                                                              \
    struct char_then_##S in_struct;                                                                            \
    quadsmc_controller_##S on_stack;                                                                           \
    /* a buffer whose start is aligned, so that offset k is misaligned exactly when k is */                    \
    static union {                                                                                             \
      quadsmc_controller_##S aligned_start;                                                                    \
      unsigned char bytes[SIZE + 16];                                                                          \
    } buffer;                                                                                                  \
    const size_t alignment = quadsmc_controller_alignment_##S();                                               \
    size_t offset;                                                                                             \
    int refused = 0;                                                                                           \
    CHECK(quadsmc_controller_size_##S() == sizeof(quadsmc_controller_##S) &&                                   \
              sizeof(quadsmc_controller_##S) == SIZE,                                                          \
          #S ": size %lu in the library, %lu here, %lu in the header",                                         \
          (unsigned long)quadsmc_controller_size_##S(), (unsigned long)sizeof(quadsmc_controller_##S),          \
          (unsigned long)SIZE);                                                                                \
    CHECK(alignment == offsetof(struct char_then_##S, controller) && alignment >= sizeof(T),               \
          #S ": alignment %lu in the library, %lu here", (unsigned long)alignment,                             \
          (unsigned long)offsetof(struct char_then_##S, controller));                                      \
    memset(&in_struct, 0, sizeof in_struct);                                                                   \
    memset(&on_stack, 0, sizeof on_stack);                                                                     \
    use_##S(&in_struct.controller, 1, "in a struct after a char");                                             \
    use_##S(&on_stack, 1, "on the stack");                                                                     \
    for (offset = 0; offset < 16; ++offset) {                                                                  \
      char where[64];                                                                                          \
      void* place = buffer.bytes + offset;                                                                     \
      const int aligned = offset % alignment == 0;                                                             \
      snprintf(where, sizeof where, "in a byte buffer at offset %lu", (unsigned long)offset);                  \
      memset(buffer.bytes, 0x5a, sizeof buffer.bytes);                                                         \
      use_##S((quadsmc_controller_##S*)place, aligned, where);                                                 \
      refused += !aligned;                                                                                     \
    }                                                                                                          \
    CHECK(refused == (int)(16 - 16 / alignment), #S ": %d misaligned offsets of 16", refused);                 \
  }

QUADSMC_TEST_STORAGE(f, float, QUADSMC_CONTROLLER_F_SIZE)
QUADSMC_TEST_STORAGE(d, double, QUADSMC_CONTROLLER_D_SIZE)

int main(void) {
  CHECK(quadsmc_abi_version() == QUADSMC_ABI_VERSION, "ABI %lu in the library, %lu in the header",
        (unsigned long)quadsmc_abi_version(), (unsigned long)QUADSMC_ABI_VERSION);
  storage_f();
  storage_d();
  printf("%s: %d failures\n", g_failures ? "FAILED" : "passed", g_failures);
  return g_failures ? 1 : 0;
}
