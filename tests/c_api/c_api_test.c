/* The C API from C99: flies a closed loop through quadsmc_update_f/_d, in ENU/FLU and in NED/FRD,
 * and checks every output bit for bit against the C++ API on the same inputs (reference.cpp);
 * then feeds the bad inputs of the C++ tests and checks that the status is the C++ one. Exit 0
 * when everything matches. Compiled as C99 with -Wall -Wextra -pedantic -Werror. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "quadsmc/c/quadsmc.h"
#include "reference.hpp"

#include "check.h"

/* A rigid body in the host's frames, flown on the controller's thrust and torques (ideal
 * rotors), Euler steps of 1 ms: it only has to give the controller realistic inputs. */
#define QUADSMC_TEST_FLIGHT(S, T)                                                                        \
  static int same_##S(const quadsmc_output_##S* a, const quadsmc_output_##S* b) {                         \
    return memcmp(a, b, sizeof *a) == 0;                                                                  \
  }                                                                                                       \
  static void quaternion_rotate_##S(const T q[4], const T v[3], T out[3]) {                                \
    const T w = q[0], x = q[1], y = q[2], z = q[3];                                                       \
    out[0] = (1 - 2 * (y * y + z * z)) * v[0] + 2 * (x * y - w * z) * v[1] + 2 * (x * z + w * y) * v[2];  \
    out[1] = 2 * (x * y + w * z) * v[0] + (1 - 2 * (x * x + z * z)) * v[1] + 2 * (y * z - w * x) * v[2];  \
    out[2] = 2 * (x * z - w * y) * v[0] + 2 * (y * z + w * x) * v[1] + (1 - 2 * (x * x + y * y)) * v[2];  \
  }                                                                                                       \
  static void fly_##S(int convention, int algorithm) {                                                    \
    quadsmc_vehicle_##S vehicle;                                                                          \
    quadsmc_config_##S config;                                                                            \
    quadsmc_geometric_config_##S geometric;                                                               \
    quadsmc_pid_config_##S pid;                                                                           \
    int expected_kind = QUADSMC_CONTROLLER_SLIDING_MODE;                                                  \
    quadsmc_controller_##S controller;                                                                    \
    quadsmc_state_##S state;                                                                              \
    quadsmc_setpoint_##S setpoint;                                                                        \
    quadsmc_output_##S out, expected;                                                                     \
    const char* message = NULL;                                                                           \
    const T up = convention == QUADSMC_FRAME_ENU_FLU ? (T)1 : (T)-1, dt = (T)0.001;                      \
    const T rate = (T)500, path_rate = (T)1.2566370614359172;                                             \
    long k, updates = 0, mismatches = 0;                                                                  \
    T error = 0;                                                                                          \
    CHECK(quadsmc_vehicle_preset_##S(&vehicle, QUADSMC_PRESET_CRAZYFLIE) == QUADSMC_OK, "preset");        \
    if (algorithm == REFERENCE_LAW_GEOMETRIC) {                                                           \
      expected_kind = QUADSMC_CONTROLLER_GEOMETRIC;                                                       \
      CHECK(quadsmc_geometric_config_design_##S(&geometric, &vehicle, rate, (T)0.5, (T)0.3, (T)2, &message) == \
                QUADSMC_OK, "geometric design: %s", message ? message : "");                              \
      CHECK(quadsmc_init_geometric_##S(&controller, &vehicle, &geometric, convention, &message) == QUADSMC_OK, \
            "geometric init: %s", message);                                                               \
    } else if (algorithm == REFERENCE_LAW_PID) {                                                          \
      expected_kind = QUADSMC_CONTROLLER_PID;                                                             \
      CHECK(quadsmc_pid_config_design_##S(&pid, &vehicle, rate, (T)0.5, (T)0.3, (T)2, &message) == QUADSMC_OK, \
            "PID design: %s", message ? message : "");                                                    \
      CHECK(quadsmc_init_pid_##S(&controller, &vehicle, &pid, convention, &message) == QUADSMC_OK,        \
            "PID init: %s", message);                                                                     \
    } else if (algorithm == QUADSMC_ALGORITHM_FIRST_ORDER) {                                              \
      CHECK(quadsmc_config_preset_##S(&config, QUADSMC_PRESET_CRAZYFLIE, rate) == QUADSMC_OK, "config");  \
    } else {                                                                                              \
      CHECK(quadsmc_config_design_law_##S(&config, &vehicle, rate, (T)0.5, (T)0.3, (T)2,                  \
                                          (quadsmc_algorithm)algorithm, &message) == QUADSMC_OK &&        \
                config.algorithm == QUADSMC_ALGORITHM_SUPER_TWISTING && config.twisting_sign_gain[3] > 0, \
            "super-twisting design: %s", message ? message : "");                                         \
    }                                                                                                     \
    if (expected_kind == QUADSMC_CONTROLLER_SLIDING_MODE) {                                               \
      CHECK(quadsmc_init_##S(&controller, &vehicle, &config, convention, &message) == QUADSMC_OK, "init: %s", \
            message);                                                                                     \
    }                                                                                                     \
    CHECK((int)quadsmc_controller_kind_##S(&controller) == expected_kind, "kind %d, not %d",               \
          (int)quadsmc_controller_kind_##S(&controller), expected_kind);                                  \
    reference_init_##S(QUADSMC_PRESET_CRAZYFLIE, rate, convention, algorithm);                            \
    memset(&state, 0, sizeof state);                                                                      \
    state.quaternion[0] = 1;                                                                              \
    state.position[0] = 1; /* on the circle's start, 1 m up */                                           \
    state.position[2] = up;                                                                               \
    for (k = 0; k < 6000; ++k) {                                                                          \
      const T t = (T)k * dt;                                                                              \
      T force_body[3], accel[3], w_dot[3];                                                                \
      int i;                                                                                              \
      if (k % 2 == 0) { /* 500 Hz */                                                                      \
        memset(&setpoint, 0, sizeof setpoint);                                                            \
        setpoint.position[0] = (T)cos(path_rate * t);                                                     \
        setpoint.position[1] = (T)sin(path_rate * t);                                                     \
        setpoint.position[2] = up;                                                                        \
        setpoint.velocity[0] = -path_rate * (T)sin(path_rate * t);                                        \
        setpoint.velocity[1] = path_rate * (T)cos(path_rate * t);                                         \
        setpoint.acceleration[0] = -path_rate * path_rate * (T)cos(path_rate * t);                        \
        setpoint.acceleration[1] = -path_rate * path_rate * (T)sin(path_rate * t);                        \
        setpoint.yaw = (T)0.3;                                                                            \
        quadsmc_update_##S(&controller, &state, &setpoint, (T)2 * dt, &out);                              \
        memset(&expected, 0, sizeof expected);                                                            \
        reference_update_##S(&state, &setpoint, (T)2 * dt, &expected);                                    \
        ++updates;                                                                                        \
        if (!same_##S(&out, &expected)) ++mismatches;                                                     \
      }                                                                                                   \
      force_body[0] = 0;                                                                                  \
      force_body[1] = 0;                                                                                  \
      force_body[2] = up * out.thrust / vehicle.mass;                                                     \
      quaternion_rotate_##S(state.quaternion, force_body, accel);                                         \
      accel[2] -= up * vehicle.gravity;                                                                   \
      for (i = 0; i < 3; ++i) {                                                                           \
        const int j = (i + 1) % 3, l = (i + 2) % 3;                                                      \
        const T* w = state.body_rate;                                                                     \
        const T* in = vehicle.inertia;                                                                    \
        w_dot[i] = (out.torque[i] - (w[j] * in[l] * w[l] - w[l] * in[j] * w[j])) / in[i];                 \
      }                                                                                                   \
      {                                                                                                   \
        const T* q = state.quaternion;                                                                    \
        const T* w = state.body_rate;                                                                     \
        const T q_dot[4] = {(T)0.5 * (-q[1] * w[0] - q[2] * w[1] - q[3] * w[2]),                          \
                            (T)0.5 * (q[0] * w[0] + q[2] * w[2] - q[3] * w[1]),                           \
                            (T)0.5 * (q[0] * w[1] - q[1] * w[2] + q[3] * w[0]),                           \
                            (T)0.5 * (q[0] * w[2] + q[1] * w[1] - q[2] * w[0])};                          \
        T norm = 0;                                                                                       \
        for (i = 0; i < 4; ++i) {                                                                         \
          state.quaternion[i] += dt * q_dot[i];                                                           \
          norm += state.quaternion[i] * state.quaternion[i];                                              \
        }                                                                                                 \
        norm = (T)sqrt(norm);                                                                             \
        for (i = 0; i < 4; ++i) state.quaternion[i] /= norm;                                              \
      }                                                                                                   \
      for (i = 0; i < 3; ++i) {                                                                           \
        state.position[i] += dt * state.velocity[i];                                                      \
        state.velocity[i] += dt * accel[i];                                                               \
        state.body_rate[i] += dt * w_dot[i];                                                              \
      }                                                                                                   \
    }                                                                                                     \
    for (k = 0; k < 3; ++k) error += (state.position[k] - setpoint.position[k]) * (state.position[k] - setpoint.position[k]); \
    error = (T)sqrt(error);                                                                               \
    printf(#T " %s, %s: %ld updates, %ld differ from the C++ API; final error %.4f m\n",                  \
           convention == QUADSMC_FRAME_ENU_FLU ? "ENU/FLU" : "NED/FRD",                                   \
           law_name(algorithm), updates,                                                                  \
           mismatches, (double)error);                                                                    \
    CHECK(mismatches == 0, #T ": outputs differ from the C++ API");                                       \
    /* 6 s from hover on the circle: the baselines' start transient has not yet decayed (4.8 cm) */       \
    CHECK(error < (expected_kind == QUADSMC_CONTROLLER_SLIDING_MODE ? (T)0.015 : (T)0.1),                  \
          #T ": the closed loop does not track (frames mixed up?)");                                      \
  }                                                                                                       \
  /* One bad input: the C API's output, status included, equals the C++ API's. */                       \
  static void bad_input_##S(int law, const char* what, quadsmc_state_##S state, quadsmc_setpoint_##S setpoint, \
                            T dt) {                                                                       \
    quadsmc_vehicle_##S vehicle;                                                                          \
    quadsmc_config_##S config;                                                                            \
    quadsmc_geometric_config_##S geometric;                                                               \
    quadsmc_pid_config_##S pid;                                                                           \
    quadsmc_controller_##S controller;                                                                    \
    quadsmc_output_##S out, expected;                                                                     \
    quadsmc_vehicle_preset_##S(&vehicle, QUADSMC_PRESET_CRAZYFLIE);                                       \
    if (law == REFERENCE_LAW_GEOMETRIC) {                                                                 \
      quadsmc_geometric_config_design_##S(&geometric, &vehicle, (T)500, (T)0.5, (T)0.3, (T)2, NULL);      \
      quadsmc_init_geometric_##S(&controller, &vehicle, &geometric, QUADSMC_FRAME_NED_FRD, NULL);         \
    } else if (law == REFERENCE_LAW_PID) {                                                                \
      quadsmc_pid_config_design_##S(&pid, &vehicle, (T)500, (T)0.5, (T)0.3, (T)2, NULL);                  \
      quadsmc_init_pid_##S(&controller, &vehicle, &pid, QUADSMC_FRAME_NED_FRD, NULL);                     \
    } else {                                                                                              \
      quadsmc_config_preset_##S(&config, QUADSMC_PRESET_CRAZYFLIE, (T)500);                               \
      quadsmc_init_##S(&controller, &vehicle, &config, QUADSMC_FRAME_NED_FRD, NULL);                      \
    }                                                                                                     \
    reference_init_##S(QUADSMC_PRESET_CRAZYFLIE, (T)500, QUADSMC_FRAME_NED_FRD, law);                     \
    memset(&expected, 0, sizeof expected);                                                                \
    quadsmc_update_##S(&controller, &state, &setpoint, dt, &out);                                         \
    reference_update_##S(&state, &setpoint, dt, &expected);                                               \
    CHECK(out.status == expected.status, #T " %s: status %#lx, C++ %#lx", what, (unsigned long)out.status, \
          (unsigned long)expected.status);                                                                \
    CHECK(out.status != 0 || out.conversion_status != 0, #T " %s: no status bit set", what);             \
    CHECK(same_##S(&out, &expected), #T " %s: outputs differ from the C++ API", what);                    \
    CHECK(out.thrust == out.thrust && out.rotor_speed[0] == out.rotor_speed[0], #T " %s: NaN output", what); \
  }                                                                                                       \
  static void bad_inputs_##S(int law) {                                                                   \
    quadsmc_state_##S good, s;                                                                            \
    quadsmc_setpoint_##S sp_good, sp;                                                                     \
    const T nan = (T)NAN;                                                                                 \
    memset(&good, 0, sizeof good);                                                                        \
    good.quaternion[0] = 1;                                                                               \
    good.position[2] = -1;                                                                                \
    memset(&sp_good, 0, sizeof sp_good);                                                                  \
    sp_good.position[2] = -1;                                                                             \
    s = good; s.position[0] = nan; bad_input_##S(law, "NaN position", s, sp_good, (T)0.002);                   \
    s = good; s.velocity[2] = (T)INFINITY; bad_input_##S(law, "infinite velocity", s, sp_good, (T)0.002);      \
    s = good; s.quaternion[0] = 0; bad_input_##S(law, "zero quaternion", s, sp_good, (T)0.002);                \
    s = good; s.quaternion[2] = nan; bad_input_##S(law, "NaN quaternion", s, sp_good, (T)0.002);              \
    s = good; s.body_rate[1] = nan; bad_input_##S(law, "NaN body rate", s, sp_good, (T)0.002);                 \
    s = good; s.position[1] = (T)1e6; bad_input_##S(law, "position beyond max_position", s, sp_good, (T)0.002); \
    s = good; s.quaternion[0] = (T)0.70710678; s.quaternion[2] = (T)0.70710678;                          \
    bad_input_##S(law, "pitch of 90 degrees", s, sp_good, (T)0.002);                                           \
    sp = sp_good; sp.yaw = nan; bad_input_##S(law, "NaN setpoint yaw", good, sp, (T)0.002);                    \
    sp = sp_good; sp.velocity[0] = (T)1e7; bad_input_##S(law, "setpoint beyond max_speed", good, sp, (T)0.002); \
    sp = sp_good; sp.position[2] = -10; bad_input_##S(law, "beyond the tracking envelope", good, sp, (T)0.002); \
    bad_input_##S(law, "dt = 0", good, sp_good, 0);                                                            \
    bad_input_##S(law, "negative dt", good, sp_good, (T)-0.002);                                               \
    bad_input_##S(law, "NaN dt", good, sp_good, nan);                                                          \
    bad_input_##S(law, "dt beyond max_dt", good, sp_good, (T)1);                                               \
  }

static const char* law_name(int law) {
  return law == QUADSMC_ALGORITHM_FIRST_ORDER      ? "first-order"
         : law == QUADSMC_ALGORITHM_SUPER_TWISTING ? "super-twisting"
         : law == REFERENCE_LAW_GEOMETRIC          ? "geometric"
                                                   : "PID";
}

QUADSMC_TEST_FLIGHT(f, float)
QUADSMC_TEST_FLIGHT(d, double)

static void init_errors(void) {
  quadsmc_vehicle_f vehicle;
  quadsmc_config_f config;
  quadsmc_controller_f controller;
  quadsmc_state_f state;
  quadsmc_setpoint_f setpoint;
  quadsmc_output_f out;
  const char* message = NULL;
  const char* expected = reference_vehicle_error_f(QUADSMC_PRESET_CRAZYFLIE, -1.0f);
  quadsmc_vehicle_preset_f(&vehicle, QUADSMC_PRESET_CRAZYFLIE);
  quadsmc_config_preset_f(&config, QUADSMC_PRESET_CRAZYFLIE, 500.0f);
  vehicle.mass = -1.0f;
  CHECK(quadsmc_init_f(&controller, &vehicle, &config, QUADSMC_FRAME_ENU_FLU, &message) == QUADSMC_ERROR_VEHICLE,
        "negative mass: not refused");
  CHECK(expected != NULL && strcmp(message, expected) == 0, "negative mass: message '%s', C++ '%s'", message,
        expected ? expected : "(none)");
  /* a refused init leaves a controller that outputs zeros, motors off */
  memset(&state, 0, sizeof state);
  memset(&setpoint, 0, sizeof setpoint);
  state.quaternion[0] = 1.0f;
  quadsmc_update_f(&controller, &state, &setpoint, 0.002f, &out);
  CHECK(out.status == QUADSMC_STATUS_CONFIG_INVALID && out.thrust == 0.0f && out.rotor_speed[0] == 0.0f,
        "refused init: output not the zero fallback");
  quadsmc_vehicle_preset_f(&vehicle, QUADSMC_PRESET_CRAZYFLIE);
  config.lambda[3] = -1.0f;
  CHECK(quadsmc_init_f(&controller, &vehicle, &config, QUADSMC_FRAME_ENU_FLU, &message) == QUADSMC_ERROR_CONFIG &&
            strcmp(message, "gains.lambda must be in (0, 1e4]") == 0,
        "negative lambda: %s", message);
  quadsmc_config_preset_f(&config, QUADSMC_PRESET_CRAZYFLIE, 500.0f);
  CHECK(quadsmc_init_f(&controller, &vehicle, &config, 7, &message) == QUADSMC_ERROR_ARGUMENT, "frame convention 7");
  vehicle.rotor.model = 9;
  CHECK(quadsmc_init_f(&controller, &vehicle, &config, QUADSMC_FRAME_ENU_FLU, &message) == QUADSMC_ERROR_ARGUMENT,
        "rotor model 9");
  CHECK(quadsmc_init_f(NULL, &vehicle, &config, QUADSMC_FRAME_ENU_FLU, &message) == QUADSMC_ERROR_NULL, "NULL storage");
  CHECK(quadsmc_vehicle_preset_f(&vehicle, 42) == QUADSMC_ERROR_ARGUMENT, "preset 42");
  quadsmc_vehicle_preset_f(&vehicle, QUADSMC_PRESET_CRAZYFLIE);
  message = NULL;
  CHECK(quadsmc_config_design_f(&config, &vehicle, 500.0f, 0.9f, 0.3f, 2.0f, &message) == QUADSMC_ERROR_ARGUMENT &&
            message != NULL && strstr(message, "budget") != NULL,
        "budget 0.9: %s", message ? message : "(no message)");
  quadsmc_update_f(NULL, &state, &setpoint, 0.002f, &out);
  CHECK(out.status == QUADSMC_STATUS_ARGUMENT_INVALID, "NULL controller: status %#lx", (unsigned long)out.status);
  quadsmc_update_f(&controller, NULL, &setpoint, 0.002f, &out);
  CHECK(out.status == QUADSMC_STATUS_ARGUMENT_INVALID, "NULL state: status %#lx", (unsigned long)out.status);
  quadsmc_update_f(&controller, &state, &setpoint, 0.002f, &out); /* its init was refused above */
  CHECK(out.status == QUADSMC_STATUS_CONFIG_INVALID, "refused init: status %#lx", (unsigned long)out.status);
}

/* The defaults: a vehicle and a configuration at their defaults are refused by init naming the
 * first value to set; the checks return the C++ warnings as QUADSMC_WARNING with their text. */
static void defaults_and_checks(void) {
  quadsmc_vehicle_f vehicle;
  quadsmc_config_f config;
  static quadsmc_controller_f controller;
  const char* message = NULL;
  CHECK(quadsmc_vehicle_default_f(&vehicle) == QUADSMC_OK && quadsmc_config_default_f(&config) == QUADSMC_OK,
        "defaults");
  CHECK(vehicle.mass == 0.0f && vehicle.rotor.thrust_curve == 1.0f && vehicle.airframe.layout == QUADSMC_AIRFRAME_PLUS &&
            vehicle.rotor.model == QUADSMC_ROTOR_DC_MOTOR,
        "vehicle defaults");
  CHECK(config.max_tilt == 0.6f && config.command_filter_frequency == 50.0f && config.lambda[0] == 0.0f &&
            config.switching == QUADSMC_SWITCHING_SATURATION && !config.command_filter_lead,
        "config defaults");
  CHECK(quadsmc_init_f(&controller, &vehicle, &config, QUADSMC_FRAME_ENU_FLU, &message) == QUADSMC_ERROR_VEHICLE &&
            strstr(message, "mass must be in (0, 1e9]") == message,
        "a default vehicle: %s", message);
  quadsmc_vehicle_preset_f(&vehicle, QUADSMC_PRESET_CRAZYFLIE);
  CHECK(quadsmc_init_f(&controller, &vehicle, &config, QUADSMC_FRAME_ENU_FLU, &message) == QUADSMC_ERROR_CONFIG &&
            strstr(message, "gains.lambda") != NULL,
        "a default configuration: %s", message);

  message = "untouched";
  CHECK(quadsmc_vehicle_check_f(&vehicle, &message) == QUADSMC_OK && strcmp(message, "untouched") == 0,
        "the Crazyflie deserves no warning: %s", message);
  vehicle.inertia[2] = 1.03f * (vehicle.inertia[0] + vehicle.inertia[1]); /* 3 % beyond the triangle inequality */
  CHECK(quadsmc_vehicle_check_f(&vehicle, &message) == QUADSMC_WARNING && strstr(message, "triangle") != NULL,
        "an inertia beyond the triangle inequality: %s", message);
  vehicle.mass = 0.0f;
  CHECK(quadsmc_vehicle_check_f(&vehicle, &message) == QUADSMC_ERROR_VEHICLE, "mass 0: %s", message);

  quadsmc_vehicle_preset_f(&vehicle, QUADSMC_PRESET_CRAZYFLIE);
  quadsmc_config_design_f(&config, &vehicle, 500.0f, 0.5f, 0.3f, 2.0f, &message);
  message = "untouched";
  CHECK(quadsmc_design_check_f(&vehicle, &config, 500.0f, 0.5f, 0.3f, 2.0f, &message) == QUADSMC_OK &&
            strcmp(message, "untouched") == 0,
        "the design keeps its own rules: %s", message);
  quadsmc_config_preset_f(&config, QUADSMC_PRESET_PAPER, 500.0f); /* the paper's gains on the Crazyflie */
  CHECK(quadsmc_design_check_f(&vehicle, &config, 500.0f, 0.5f, 0.3f, 2.0f, &message) == QUADSMC_WARNING &&
            strlen(message) > 10,
        "the paper's gains on the Crazyflie break a rule: %s", message);
}

/* The design's rules reach C: a refused design names its rule, and a refused retune changes
 * nothing the controller flies. */
static void design_and_retune(void) {
  quadsmc_vehicle_f vehicle, bad_vehicle;
  quadsmc_config_f config;
  static quadsmc_controller_f flown, retuned;
  quadsmc_state_f state;
  quadsmc_setpoint_f setpoint;
  quadsmc_output_f a, b;
  const char* message = NULL;
  const char* rule;
  int k;
  quadsmc_vehicle_preset_f(&vehicle, QUADSMC_PRESET_CRAZYFLIE);
  message = NULL;
  CHECK(quadsmc_config_design_f(&config, &vehicle, 5.0f, 0.5f, 0.3f, 2.0f, &message) == QUADSMC_ERROR_CONFIG &&
            message != NULL && strstr(message, "at least 9.55 Hz") != NULL,
        "design at 5 Hz: %s", message ? message : "(no message)");
  rule = quadsmc_design_problem_f(&vehicle, 5.0f, 0.5f, 0.3f, 2.0f);
  CHECK(rule != NULL && strstr(rule, "at least 9.55 Hz") != NULL, "design at 5 Hz: rule '%s'", rule ? rule : "(none)");
  rule = quadsmc_design_problem_f(&vehicle, 500.0f, 0.5f, 0.3f, 50.0f);
  CHECK(rule != NULL && strstr(rule, "wind budget") != NULL, "50 m/s wind budget: rule '%s'", rule ? rule : "(none)");
  CHECK(quadsmc_design_problem_f(&vehicle, 500.0f, 0.5f, 0.3f, 2.0f) == NULL, "the preset's design refused");
  message = "untouched";
  CHECK(quadsmc_config_design_f(&config, &vehicle, 500.0f, 0.5f, 0.3f, 2.0f, &message) == QUADSMC_OK &&
            strcmp(message, "untouched") == 0,
        "design at 500 Hz, message left as it was");

  {
    /* the law's design: first-order is quadsmc_config_design_f's, an unknown law is refused, and a
       configuration naming an unknown law too */
    quadsmc_config_f first_order, designed, twisting;
    static quadsmc_controller_f refused;
    memset(&first_order, 0xA5, sizeof first_order); /* the padding the same on both sides */
    memset(&designed, 0xA5, sizeof designed);
    quadsmc_config_design_f(&designed, &vehicle, 500.0f, 0.5f, 0.3f, 2.0f, &message);
    CHECK(quadsmc_config_design_law_f(&first_order, &vehicle, 500.0f, 0.5f, 0.3f, 2.0f, QUADSMC_ALGORITHM_FIRST_ORDER,
                                      &message) == QUADSMC_OK &&
              memcmp(&first_order, &designed, sizeof designed) == 0,
          "the first-order law's design is not quadsmc_config_design_f's");
    message = NULL;
    CHECK(quadsmc_config_design_law_f(&twisting, &vehicle, 500.0f, 0.5f, 0.3f, 2.0f, (quadsmc_algorithm)2, &message) ==
                  QUADSMC_ERROR_ARGUMENT &&
              message != NULL && strstr(message, "algorithm") != NULL,
          "law 2: %s", message ? message : "(no message)");
    twisting = config;
    twisting.algorithm = (quadsmc_algorithm)-1;
    message = NULL;
    CHECK(quadsmc_init_f(&refused, &vehicle, &twisting, QUADSMC_FRAME_ENU_FLU, &message) == QUADSMC_ERROR_ARGUMENT &&
              message != NULL && strstr(message, "algorithm") != NULL,
          "init with law -1: %s", message ? message : "(no message)");
    twisting.algorithm = QUADSMC_ALGORITHM_SUPER_TWISTING; /* with the first-order design's integral surfaces */
    message = NULL;
    CHECK(quadsmc_init_f(&refused, &vehicle, &twisting, QUADSMC_FRAME_ENU_FLU, &message) == QUADSMC_ERROR_CONFIG &&
              message != NULL && strstr(message, "gains.integral_gain") != NULL,
          "super-twisting with integral surfaces: %s", message ? message : "(no message)");
  }

  CHECK(quadsmc_retune_f(&flown, &vehicle, &config, &message) == QUADSMC_ERROR_ARGUMENT, "retune before init");
  CHECK(quadsmc_init_f(&flown, &vehicle, &config, QUADSMC_FRAME_ENU_FLU, &message) == QUADSMC_OK, "init");
  CHECK(quadsmc_init_f(&retuned, &vehicle, &config, QUADSMC_FRAME_ENU_FLU, &message) == QUADSMC_OK, "init");
  memset(&state, 0, sizeof state);
  memset(&setpoint, 0, sizeof setpoint);
  state.quaternion[0] = 1.0f;
  setpoint.position[0] = 0.3f;
  for (k = 0; k < 500; ++k) {
    quadsmc_update_f(&flown, &state, &setpoint, 0.002f, &a);
    quadsmc_update_f(&retuned, &state, &setpoint, 0.002f, &b);
  }
  bad_vehicle = vehicle;
  bad_vehicle.mass = 0.0f;
  message = NULL;
  CHECK(quadsmc_retune_f(&retuned, &bad_vehicle, &config, &message) == QUADSMC_ERROR_VEHICLE && message != NULL &&
            strstr(message, "mass") != NULL,
        "retune with mass 0: %s", message ? message : "(no message)");
  CHECK(quadsmc_retune_f(&retuned, &vehicle, &config, &message) == QUADSMC_OK, "retune with the same values");
  quadsmc_update_f(&flown, &state, &setpoint, 0.002f, &a);
  quadsmc_update_f(&retuned, &state, &setpoint, 0.002f, &b);
  CHECK(same_f(&a, &b), "a refused and a same-value retune changed the output");
  CHECK(a.thrust > 0.1f, "not flying: thrust %g", (double)a.thrust);
}

/* The baselines behind the same storage: their defaults are the C++ ones and fly, a bad gain or
 * vehicle is refused naming it and leaves no controller, the design refuses what the sliding-mode
 * design refuses, retune refuses them, reset forgets their integrals, init again changes the kind. */
static void baselines(void) {
  quadsmc_vehicle_f vehicle;
  quadsmc_config_f config;
  quadsmc_geometric_config_f geometric;
  quadsmc_pid_config_f pid;
  static quadsmc_controller_f controller, fresh;
  quadsmc_state_f state;
  quadsmc_setpoint_f setpoint;
  quadsmc_output_f out, out_fresh;
  const char* message = NULL;
  int k;
  quadsmc_vehicle_preset_f(&vehicle, QUADSMC_PRESET_CRAZYFLIE);
  memset(&state, 0, sizeof state);
  memset(&setpoint, 0, sizeof setpoint);
  state.quaternion[0] = 1.0f;
  setpoint.position[0] = 0.2f;

  CHECK(quadsmc_controller_kind_f(NULL) == QUADSMC_CONTROLLER_NONE, "kind of NULL");
  CHECK(quadsmc_geometric_config_default_f(&geometric) == QUADSMC_OK && quadsmc_pid_config_default_f(&pid) == QUADSMC_OK,
        "baseline defaults");
  CHECK(quadsmc_geometric_config_default_f(NULL) == QUADSMC_ERROR_NULL && quadsmc_pid_config_default_f(NULL) ==
                                                                              QUADSMC_ERROR_NULL,
        "NULL defaults");
  CHECK(geometric.position_gain[0] == 7.0f && geometric.velocity_gain[2] == 4.0f && !geometric.jerk_feedforward &&
            geometric.limits.max_tilt == 0.6f && geometric.limits.max_dt == 0.1f,
        "geometric defaults (crazyflie-firmware's controller_lee gains)");
  CHECK(pid.position_p[0] == 1.5f && pid.rate_p[2] == 20.0f && pid.max_speed_offset == 1.0f &&
            pid.limits.max_tracking_error == 2.0f,
        "PID defaults");
  CHECK(quadsmc_init_geometric_f(&controller, &vehicle, &geometric, QUADSMC_FRAME_ENU_FLU, &message) == QUADSMC_OK &&
            quadsmc_controller_kind_f(&controller) == QUADSMC_CONTROLLER_GEOMETRIC,
        "geometric defaults on the Crazyflie: %s", message);
  for (k = 0; k < 1000; ++k) quadsmc_update_f(&controller, &state, &setpoint, 0.002f, &out);
  CHECK(out.status == 0 && out.thrust > 0.2f && out.thrust < 0.4f, "geometric at hover: status %#lx, thrust %g",
        (unsigned long)out.status, (double)out.thrust);

  /* retune takes only the sliding-mode controller; a refused one changes nothing */
  quadsmc_config_preset_f(&config, QUADSMC_PRESET_CRAZYFLIE, 500.0f);
  message = NULL;
  CHECK(quadsmc_retune_f(&controller, &vehicle, &config, &message) == QUADSMC_ERROR_ARGUMENT && message != NULL &&
            strstr(message, "geometric or PID") != NULL && quadsmc_controller_kind_f(&controller) == QUADSMC_CONTROLLER_GEOMETRIC,
        "retune of a geometric controller: %s", message ? message : "(no message)");

  /* reset: the PID's integrals forgotten, its output that of a fresh one */
  CHECK(quadsmc_init_pid_f(&controller, &vehicle, &pid, QUADSMC_FRAME_ENU_FLU, &message) == QUADSMC_OK &&
            quadsmc_init_pid_f(&fresh, &vehicle, &pid, QUADSMC_FRAME_ENU_FLU, &message) == QUADSMC_OK &&
            quadsmc_controller_kind_f(&controller) == QUADSMC_CONTROLLER_PID,
        "PID init: %s", message);
  for (k = 0; k < 200; ++k) quadsmc_update_f(&controller, &state, &setpoint, 0.002f, &out);
  quadsmc_update_f(&controller, &state, &setpoint, 0.002f, &out);
  quadsmc_update_f(&fresh, &state, &setpoint, 0.002f, &out_fresh);
  CHECK(!same_f(&out, &out_fresh), "200 updates of the PID changed nothing");
  quadsmc_reset_f(&controller);
  quadsmc_reset_f(&fresh);
  quadsmc_update_f(&controller, &state, &setpoint, 0.002f, &out);
  quadsmc_update_f(&fresh, &state, &setpoint, 0.002f, &out_fresh);
  CHECK(same_f(&out, &out_fresh), "reset did not bring the PID back to a fresh one");

  /* refusals: the value named, no controller left */
  geometric.attitude_gain[1] = -1.0f;
  message = NULL;
  CHECK(quadsmc_init_geometric_f(&controller, &vehicle, &geometric, QUADSMC_FRAME_ENU_FLU, &message) ==
                QUADSMC_ERROR_CONFIG &&
            message != NULL && strstr(message, "gains.attitude") == message &&
            quadsmc_controller_kind_f(&controller) == QUADSMC_CONTROLLER_NONE,
        "negative geometric attitude gain: %s", message ? message : "(no message)");
  quadsmc_update_f(&controller, &state, &setpoint, 0.002f, &out);
  CHECK(out.status == QUADSMC_STATUS_CONFIG_INVALID && out.thrust == 0.0f, "refused geometric init: not the zeros");
  quadsmc_geometric_config_default_f(&geometric);
  geometric.limits.max_tilt = 2.0f;
  message = NULL;
  CHECK(quadsmc_init_geometric_f(&controller, &vehicle, &geometric, QUADSMC_FRAME_ENU_FLU, &message) ==
                QUADSMC_ERROR_CONFIG &&
            message != NULL && strstr(message, "max_tilt") != NULL,
        "geometric max_tilt 2: %s", message ? message : "(no message)");
  pid.max_rate_integral = -1.0f;
  message = NULL;
  CHECK(quadsmc_init_pid_f(&controller, &vehicle, &pid, QUADSMC_FRAME_ENU_FLU, &message) == QUADSMC_ERROR_CONFIG &&
            message != NULL && strstr(message, "max_rate_integral") != NULL,
        "negative PID rate integral bound: %s", message ? message : "(no message)");
  quadsmc_pid_config_default_f(&pid);
  vehicle.mass = -1.0f;
  CHECK(quadsmc_init_pid_f(&controller, &vehicle, &pid, QUADSMC_FRAME_ENU_FLU, &message) == QUADSMC_ERROR_VEHICLE &&
            strstr(message, "mass") != NULL,
        "PID with mass -1: %s", message);
  CHECK(quadsmc_pid_config_design_f(&pid, &vehicle, 500.0f, 0.5f, 0.3f, 2.0f, &message) == QUADSMC_ERROR_VEHICLE,
        "PID design with mass -1: %s", message);
  quadsmc_vehicle_preset_f(&vehicle, QUADSMC_PRESET_CRAZYFLIE);
  CHECK(quadsmc_init_pid_f(&controller, &vehicle, &pid, 5, &message) == QUADSMC_ERROR_ARGUMENT, "frame convention 5");
  CHECK(quadsmc_init_geometric_f(NULL, &vehicle, &geometric, QUADSMC_FRAME_ENU_FLU, &message) == QUADSMC_ERROR_NULL &&
            quadsmc_init_pid_f(&controller, &vehicle, NULL, QUADSMC_FRAME_ENU_FLU, &message) == QUADSMC_ERROR_NULL,
        "NULL arguments");
  message = NULL;
  CHECK(quadsmc_geometric_config_design_f(&geometric, &vehicle, 5.0f, 0.5f, 0.3f, 2.0f, &message) ==
                QUADSMC_ERROR_CONFIG &&
            message != NULL && strstr(message, "at least 9.55 Hz") != NULL,
        "geometric design at 5 Hz: %s", message ? message : "(no message)");
  message = NULL;
  CHECK(quadsmc_pid_config_design_f(&pid, &vehicle, 500.0f, 0.9f, 0.3f, 2.0f, &message) == QUADSMC_ERROR_ARGUMENT &&
            message != NULL && strstr(message, "budget") != NULL,
        "PID design with budget 0.9: %s", message ? message : "(no message)");
  CHECK(quadsmc_pid_config_design_f(NULL, &vehicle, 500.0f, 0.5f, 0.3f, 2.0f, &message) == QUADSMC_ERROR_NULL,
        "PID design into NULL");

  /* init again: the same storage now holds the sliding-mode controller, and retune takes it */
  CHECK(quadsmc_init_f(&controller, &vehicle, &config, QUADSMC_FRAME_ENU_FLU, &message) == QUADSMC_OK &&
            quadsmc_controller_kind_f(&controller) == QUADSMC_CONTROLLER_SLIDING_MODE &&
            quadsmc_retune_f(&controller, &vehicle, &config, &message) == QUADSMC_OK,
        "the sliding-mode controller after a baseline: %s", message);
}

int main(void) {
  int law;
  fly_f(QUADSMC_FRAME_ENU_FLU, QUADSMC_ALGORITHM_FIRST_ORDER);
  fly_f(QUADSMC_FRAME_NED_FRD, QUADSMC_ALGORITHM_FIRST_ORDER);
  fly_d(QUADSMC_FRAME_ENU_FLU, QUADSMC_ALGORITHM_FIRST_ORDER);
  fly_d(QUADSMC_FRAME_NED_FRD, QUADSMC_ALGORITHM_FIRST_ORDER);
  fly_f(QUADSMC_FRAME_ENU_FLU, QUADSMC_ALGORITHM_SUPER_TWISTING);
  fly_f(QUADSMC_FRAME_NED_FRD, QUADSMC_ALGORITHM_SUPER_TWISTING);
  fly_d(QUADSMC_FRAME_ENU_FLU, QUADSMC_ALGORITHM_SUPER_TWISTING);
  fly_d(QUADSMC_FRAME_NED_FRD, QUADSMC_ALGORITHM_SUPER_TWISTING);
  for (law = QUADSMC_ALGORITHM_FIRST_ORDER; law <= REFERENCE_LAW_PID; ++law) {
    if (law == QUADSMC_ALGORITHM_SUPER_TWISTING) continue; /* the first-order law's guards */
    bad_inputs_f(law);
    bad_inputs_d(law);
  }
  for (law = REFERENCE_LAW_GEOMETRIC; law <= REFERENCE_LAW_PID; ++law) {
    fly_f(QUADSMC_FRAME_ENU_FLU, law);
    fly_f(QUADSMC_FRAME_NED_FRD, law);
    fly_d(QUADSMC_FRAME_ENU_FLU, law);
    fly_d(QUADSMC_FRAME_NED_FRD, law);
  }
  baselines();
  init_errors();
  design_and_retune();
  defaults_and_checks();
  printf("%s: %d failures\n", g_failures ? "FAILED" : "passed", g_failures);
  return g_failures ? 1 : 0;
}
