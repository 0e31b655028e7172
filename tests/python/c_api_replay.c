/* Replays recorded controller inputs through the C API and prints each output in hex floats, for
 * the Python bindings' bit-for-bit test (tests/python/test_controller.py). Everything is made in
 * double (the preset, the design) and, for float, narrowed field by field, as the bindings do.
 *   stdin, first line:  PRESET RATE FRAME PRECISION   (e.g. "1 100 0 f")
 *   then one line per update: 26 numbers (position 3, velocity 3, quaternion w x y z, body rate 3,
 *   setpoint position 3, velocity 3, acceleration 3, yaw, yaw rate, yaw acceleration, dt)
 *   stdout: thrust, torque 3, rotor speeds 4 (%a), status, conversion status */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <quadsmc/c/quadsmc.h>

#define N3(dst, src, f) for (i = 0; i < 3; ++i) (dst)->f[i] = (float)(src)->f[i]
#define N4(dst, src, f) for (i = 0; i < 4; ++i) (dst)->f[i] = (float)(src)->f[i]
#define N6(dst, src, f) for (i = 0; i < 6; ++i) (dst)->f[i] = (float)(src)->f[i]
#define N1(dst, src, f) (dst)->f = (float)(src)->f
#define I1(dst, src, f) (dst)->f = (src)->f

static void narrow_vehicle(quadsmc_vehicle_f* f, const quadsmc_vehicle_d* d) {
  int i;
  N1(f, d, mass); N1(f, d, arm_length); N1(f, d, gravity);
  N3(f, d, inertia); N3(f, d, rotational_friction); N3(f, d, translational_drag);
  N1(f, d, rotor.thrust_coeff); N1(f, d, rotor.drag_coeff); N1(f, d, rotor.rotor_inertia); N1(f, d, rotor.motor_gain);
  N1(f, d, rotor.friction_const); N1(f, d, rotor.friction_lin); N1(f, d, rotor.friction_quad);
  N1(f, d, rotor.voltage_max); I1(f, d, rotor.model); N1(f, d, rotor.time_constant); N1(f, d, rotor.speed_min);
  N1(f, d, rotor.speed_max); N1(f, d, rotor.thrust_curve); N1(f, d, rotor.rotor_drag_coeff);
  N1(f, d, rotor.inflow_coeff);
  I1(f, d, airframe.layout); N4(f, d, airframe.rotor_x); N4(f, d, airframe.rotor_y); N4(f, d, airframe.spin);
  N4(f, d, airframe.thrust_scale); N4(f, d, airframe.drag_scale); N1(f, d, airframe.rotor_height);
}

static void narrow_config(quadsmc_config_f* f, const quadsmc_config_d* d) {
  int i;
  N6(f, d, lambda); N6(f, d, k); N6(f, d, boundary_layer); N6(f, d, integral_gain);
  I1(f, d, switching); I1(f, d, algorithm); N6(f, d, twisting_root_gain); N6(f, d, twisting_sign_gain);
  N1(f, d, command_filter_frequency); N1(f, d, rotor_speed_gain);
  N1(f, d, max_tilt); N1(f, d, min_vertical_accel); N1(f, d, min_thrust_cosine); N1(f, d, max_dt);
  N1(f, d, max_integral_accel); N1(f, d, max_tracking_error); N1(f, d, max_tracking_tilt);
  N1(f, d, max_position); N1(f, d, max_speed); N1(f, d, max_angle); N1(f, d, max_rate);
  I1(f, d, extraction); I1(f, d, angle_derivatives); I1(f, d, rotor_drag_feedforward);
  I1(f, d, command_filter_lead); I1(f, d, integral_thrust_scaling);
  N1(f, d, reference_bandwidth); N1(f, d, reference_max_accel); N1(f, d, reference_max_speed);
  N1(f, d, reference_lead_time); N1(f, d, drag_adaptation_gain); N1(f, d, max_drag_adaptation);
}

#define RUN(S, T)                                                                                         \
  do {                                                                                                    \
    static quadsmc_controller_##S controller;                                                             \
    quadsmc_state_##S state;                                                                              \
    quadsmc_setpoint_##S sp;                                                                              \
    quadsmc_output_##S out;                                                                               \
    memset(&state, 0, sizeof state);                                                                      \
    memset(&sp, 0, sizeof sp);                                                                            \
    if (quadsmc_init_##S(&controller, &vehicle_##S, &config_##S, frame, &message) != QUADSMC_OK) {       \
      fprintf(stderr, "init: %s\n", message);                                                             \
      return 1;                                                                                           \
    }                                                                                                     \
    while (read_line(v)) {                                                                                \
      for (i = 0; i < 3; ++i) {                                                                           \
        state.position[i] = (T)v[i]; state.velocity[i] = (T)v[3 + i]; state.body_rate[i] = (T)v[10 + i]; \
        sp.position[i] = (T)v[13 + i]; sp.velocity[i] = (T)v[16 + i]; sp.acceleration[i] = (T)v[19 + i]; \
      }                                                                                                   \
      for (i = 0; i < 4; ++i) state.quaternion[i] = (T)v[6 + i];                                          \
      sp.yaw = (T)v[22]; sp.yaw_rate = (T)v[23]; sp.yaw_accel = (T)v[24];                                 \
      quadsmc_update_##S(&controller, &state, &sp, (T)v[25], &out);                                       \
      printf("%a %a %a %a", (double)out.thrust, (double)out.torque[0], (double)out.torque[1],             \
             (double)out.torque[2]);                                                                      \
      for (i = 0; i < 4; ++i) printf(" %a", (double)out.rotor_speed[i]);                                  \
      printf(" %u %u\n", (unsigned)out.status, (unsigned)out.conversion_status);                          \
    }                                                                                                     \
  } while (0)

static int read_line(double* v) {
  int i;
  for (i = 0; i < 26; ++i) {
    if (scanf("%la", &v[i]) != 1) return 0;
  }
  return 1;
}

int main(void) {
  int preset, frame, i;
  double rate, v[26];
  char precision;
  const char* message = "";
  quadsmc_vehicle_d vehicle_d;
  quadsmc_config_d config_d;
  quadsmc_vehicle_f vehicle_f;
  quadsmc_config_f config_f;
  if (scanf("%d %lf %d %c", &preset, &rate, &frame, &precision) != 4) return 2;
  if (quadsmc_vehicle_preset_d(&vehicle_d, preset) != QUADSMC_OK) return 2;
  if (quadsmc_config_design_d(&config_d, &vehicle_d, rate, 0.5, 0.3, 2.0, NULL) != QUADSMC_OK) return 2;
  narrow_vehicle(&vehicle_f, &vehicle_d);
  narrow_config(&config_f, &config_d);
  if (precision == 'f') {
    RUN(f, float);
  } else {
    RUN(d, double);
  }
  return 0;
}
