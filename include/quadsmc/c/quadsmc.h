/* quadsmc C API: the sliding-mode controller for C hosts (crazyflie-firmware, Betaflight, any C99
 * flight stack). Plain structs, storage the caller places in static memory, no heap, no
 * exceptions. Link src/c_api/quadsmc_c.cpp, compiled by the host's C++17 compiler (or CMake's
 * quadsmc::c target).
 *
 * Every type and function exists for float (suffix _f) and double (suffix _d), with the same
 * fields; below, T is the scalar and S the suffix:
 *
 *   quadsmc_vehicle_S    mass, inertia, arm, rotors (quadsmc_rotor_S), airframe (quadsmc_airframe_S)
 *   quadsmc_config_S     gains, limits and choices of the controller
 *   quadsmc_state_S      the estimator's state in the host's frames: position and velocity in the
 *                        world frame, attitude quaternion (w, x, y, z, body to world), body rates;
 *                        optionally measured rotor speeds
 *   quadsmc_setpoint_S   position, velocity, acceleration (world frame), yaw, yaw rate, yaw
 *                        acceleration (about the world's vertical axis, as the host measures yaw)
 *   quadsmc_output_S     thrust and torques (host body frame), rotor speeds, voltages, normalised
 *                        motor commands, sliding surfaces, status bits
 *   quadsmc_controller_S storage of fixed size, QUADSMC_CONTROLLER_S_SIZE bytes
 *
 *   int  quadsmc_vehicle_preset_S(quadsmc_vehicle_S* vehicle, int preset);
 *   int  quadsmc_config_preset_S(quadsmc_config_S* config, int preset, T control_rate_hz);
 *   int  quadsmc_config_design_S(quadsmc_config_S* config, const quadsmc_vehicle_S* vehicle, T control_rate_hz,
 *                                T budget_mass, T budget_inertia, T budget_wind_speed, const char** message);
 *   int  quadsmc_init_S(quadsmc_controller_S* controller, const quadsmc_vehicle_S* vehicle,
 *                       const quadsmc_config_S* config, int frame_convention, const char** message);
 *   void quadsmc_update_S(quadsmc_controller_S* controller, const quadsmc_state_S* state,
 *                         const quadsmc_setpoint_S* setpoint, T dt, quadsmc_output_S* output);
 *   void quadsmc_reset_S(quadsmc_controller_S* controller);
 *
 *   uint32_t quadsmc_abi_version(void);          QUADSMC_ABI_VERSION of the library linked in
 *   size_t   quadsmc_controller_size_S(void);    sizeof(quadsmc_controller_S) in the library
 *   size_t   quadsmc_controller_alignment_S(void); the alignment it needs
 *
 * The int functions return QUADSMC_OK or a QUADSMC_ERROR_* code. Those with a `message`
 * argument set *message (when message is not NULL) on every failure to a static string naming
 * the bad value and its range, and leave it untouched on success. update never fails: an
 * uninitialised or invalid controller outputs zeros with QUADSMC_STATUS_CONFIG_INVALID, a NULL
 * or misaligned argument zeros with QUADSMC_STATUS_ARGUMENT_INVALID, bad numbers give a finite,
 * saturated output and status bits. Units are SI and radians.
 *
 * The controller's storage: quadsmc_controller_S is QUADSMC_CONTROLLER_S_SIZE bytes, aligned
 * as long double (the strictest alignment C99 offers: 16 bytes on x86-64 and AArch64, 8 on
 * 32-bit ARM). A variable of that type is aligned by the compiler; storage placed by hand (a
 * byte buffer, memory from another language) must start at a multiple of
 * quadsmc_controller_alignment_S(), else every call refuses it (QUADSMC_ERROR_ALIGNMENT, or
 * QUADSMC_STATUS_ARGUMENT_INVALID from update) and touches nothing. */
#ifndef QUADSMC_C_QUADSMC_H
#define QUADSMC_C_QUADSMC_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* The interface's version: raised whenever a struct's layout, a function's signature or a
   documented behaviour changes. A host built against this header checks at start-up that
   quadsmc_abi_version() == QUADSMC_ABI_VERSION and quadsmc_controller_size_S() ==
   sizeof(quadsmc_controller_S). */
#define QUADSMC_ABI_VERSION 2u

/* Return codes. */
#define QUADSMC_OK 0
#define QUADSMC_ERROR_NULL 1     /* a pointer argument is NULL */
#define QUADSMC_ERROR_ARGUMENT 2 /* an enumeration value (preset, convention, model, ...) is unknown */
#define QUADSMC_ERROR_VEHICLE 3  /* the vehicle fails validation: *message names the value */
#define QUADSMC_ERROR_CONFIG 4   /* the configuration fails validation: *message names the value */
#define QUADSMC_ERROR_ALIGNMENT 5 /* the controller storage is not at quadsmc_controller_alignment_S() */

/* Presets. */
#define QUADSMC_PRESET_PAPER 0       /* the paper's vehicle (plus, DC motors) and gains */
#define QUADSMC_PRESET_CRAZYFLIE 1   /* Crazyflie 2.x, X, first-order motors; designed gains */
#define QUADSMC_PRESET_HUMMINGBIRD 2 /* 0.68 kg X quadrotor; designed gains */

/* Frame conventions of the state, setpoint and torques. */
#define QUADSMC_FRAME_ENU_FLU 0 /* world east-north-up, body forward-left-up (ROS, Crazyflie) */
#define QUADSMC_FRAME_NED_FRD 1 /* world north-east-down, body forward-right-down (PX4, ArduPilot) */

/* quadsmc_rotor_S.model */
#define QUADSMC_ROTOR_IDEAL 0
#define QUADSMC_ROTOR_DC_MOTOR 1
#define QUADSMC_ROTOR_FIRST_ORDER 2
/* quadsmc_airframe_S.layout; rotor numbering and spins (s = +1 counter-clockwise seen from above,
   -1 clockwise), in docs/frames.md. Every X layout: front right and back left +1, the others -1. */
#define QUADSMC_AIRFRAME_PLUS 0              /* 1 +x, 2 +y, 3 -x, 4 -y (body FLU); s = -1, +1, -1, +1 */
#define QUADSMC_AIRFRAME_X 1                 /* the Crazyflie's: 1 FR, 2 BR, 3 BL, 4 FL; s = +1, -1, +1, -1 */
#define QUADSMC_AIRFRAME_CUSTOM 2            /* rotor_x, rotor_y, spin given */
#define QUADSMC_AIRFRAME_PX4_QUAD_X 3        /* PX4's: 1 FR, 2 BL, 3 FL, 4 BR; s = +1, +1, -1, -1 */
#define QUADSMC_AIRFRAME_BETAFLIGHT_QUAD_X 4 /* Betaflight's, props in: 1 BR, 2 FR, 3 BL, 4 FL; s = -1, +1, +1, -1 */
/* quadsmc_config_S.switching */
#define QUADSMC_SWITCHING_SIGN 0
#define QUADSMC_SWITCHING_SATURATION 1
#define QUADSMC_SWITCHING_TANH 2
/* quadsmc_config_S.extraction */
#define QUADSMC_EXTRACTION_PAPER_MODEL 0
#define QUADSMC_EXTRACTION_RIGID_BODY 1
/* quadsmc_config_S.angle_derivatives */
#define QUADSMC_ANGLE_DERIVATIVES_ZERO 0
#define QUADSMC_ANGLE_DERIVATIVES_COMMAND_FILTER 1

/* Status bits of quadsmc_output_S.status (quadsmc::ControlStatus). */
#define QUADSMC_STATUS_CONFIG_INVALID (1u << 0)
#define QUADSMC_STATUS_STATE_NONFINITE (1u << 1)
#define QUADSMC_STATUS_SETPOINT_NONFINITE (1u << 2)
#define QUADSMC_STATUS_DT_INVALID (1u << 3)
#define QUADSMC_STATUS_TILT_LIMITED (1u << 4)
#define QUADSMC_STATUS_VERTICAL_ACCEL_LIMITED (1u << 5)
#define QUADSMC_STATUS_THRUST_TILT_LIMITED (1u << 6)
#define QUADSMC_STATUS_ATTITUDE_SINGULAR (1u << 7)
#define QUADSMC_STATUS_THRUST_SATURATED (1u << 8)
#define QUADSMC_STATUS_ROLL_PITCH_SATURATED (1u << 9)
#define QUADSMC_STATUS_YAW_SATURATED (1u << 10)
#define QUADSMC_STATUS_ROTOR_FEEDBACK_INVALID (1u << 11)
#define QUADSMC_STATUS_INTERNAL_NONFINITE (1u << 12)
#define QUADSMC_STATUS_STATE_OUT_OF_RANGE (1u << 13)
#define QUADSMC_STATUS_SETPOINT_OUT_OF_RANGE (1u << 14)
#define QUADSMC_STATUS_TRACKING_LOST (1u << 15)
/* the C API's own: update got a NULL state, setpoint or controller, or a misaligned controller;
   the output is zeros */
#define QUADSMC_STATUS_ARGUMENT_INVALID (1u << 16)
/* the output is the safe fallback, not the laws' result */
#define QUADSMC_STATUS_FALLBACK_MASK                                                        \
  (QUADSMC_STATUS_CONFIG_INVALID | QUADSMC_STATUS_STATE_NONFINITE | QUADSMC_STATUS_INTERNAL_NONFINITE | \
   QUADSMC_STATUS_STATE_OUT_OF_RANGE)
/* Bits of quadsmc_output_S.conversion_status (the quaternion state's conversion). */
#define QUADSMC_CONVERSION_QUATERNION_INVALID (1u << 0) /* zero, non-finite or |q| beyond 1 +- 0.1 */
#define QUADSMC_CONVERSION_ATTITUDE_SINGULAR (1u << 1)  /* pitch within 1e-3 rad of +-90 degrees */

/* Storage sizes (bytes), checked against the C++ types when quadsmc_c.cpp compiles. */
#define QUADSMC_CONTROLLER_F_SIZE 1664
#define QUADSMC_CONTROLLER_D_SIZE 3328

#define QUADSMC_C_TYPES(S, T, SIZE)                                                                     \
  typedef struct {                                                                                      \
    T thrust_coeff;      /* kf: F = kf w^2 (N s^2) */                                                  \
    T drag_coeff;        /* kd: reaction torque kd w^2 (N m s^2) */                                    \
    T rotor_inertia;     /* Jr (kg m^2) */                                                             \
    T motor_gain;        /* DC motor, eq. (14): b (rad/s^2/V) */                                       \
    T friction_const;    /* beta0 (rad/s^2) */                                                          \
    T friction_lin;      /* beta1 (1/s) */                                                              \
    T friction_quad;     /* beta2 (1/rad) */                                                            \
    T voltage_max;       /* V_max (V) */                                                               \
    int model;           /* QUADSMC_ROTOR_* */                                                          \
    T time_constant;     /* first order: tau (s) */                                                     \
    T speed_min;         /* first order, ideal: lowest speed (rad/s) */                                \
    T speed_max;         /* first order, ideal: highest speed (rad/s) */                               \
    T thrust_curve;      /* a of F / F_max = (1 - a) u + a u^2 for motor_command (-) */               \
    T rotor_drag_coeff;  /* H-force per rotor and rad/s (N s^2/m) */                                    \
    T inflow_coeff;      /* thrust lost in climb per rotor and rad/s (N s^2/m) */                       \
  } quadsmc_rotor_##S;                                                                                  \
  typedef struct {                                                                                      \
    int layout;          /* QUADSMC_AIRFRAME_* */                                                       \
    T rotor_x[4];        /* custom: hub positions, quadsmc's body frame FLU (m) */                      \
    T rotor_y[4];                                                                                       \
    T spin[4];           /* custom: +1 counter-clockwise seen from above, -1 clockwise */              \
    T thrust_scale[4];   /* kf_i = thrust_scale_i kf (-) */                                             \
    T drag_scale[4];     /* kd_i = drag_scale_i kd (-) */                                               \
    T rotor_height;      /* hubs above the centre of mass (m) */                                        \
  } quadsmc_airframe_##S;                                                                               \
  typedef struct {                                                                                      \
    T mass;                    /* kg */                                                                 \
    T arm_length;              /* centre of mass to rotor axis (m) */                                   \
    T gravity;                 /* m/s^2 */                                                              \
    T inertia[3];              /* Ixx, Iyy, Izz, FLU body axes (kg m^2) */                              \
    T rotational_friction[3];  /* Kfa (N m s^2) */                                                      \
    T translational_drag[3];   /* Kft (N s/m) */                                                        \
    quadsmc_rotor_##S rotor;                                                                            \
    quadsmc_airframe_##S airframe;                                                                      \
  } quadsmc_vehicle_##S;                                                                                \
  typedef struct {                                                                                      \
    /* channels x, y, z, psi, theta, phi */                                                            \
    T lambda[6];               /* surface slopes (1/s) */                                               \
    T k[6];                    /* switching gains (m/s^2, rad/s^2) */                                   \
    T boundary_layer[6];       /* Phi (m/s, rad/s) */                                                   \
    T integral_gain[6];        /* lambda_I (1/s^2) */                                                   \
    int switching;             /* QUADSMC_SWITCHING_* */                                                \
    T command_filter_frequency; /* rad/s */                                                            \
    T rotor_speed_gain;        /* 1/s */                                                                \
    T max_tilt, min_vertical_accel, min_thrust_cosine, max_dt, max_integral_accel;                      \
    T max_tracking_error, max_tracking_tilt;                                                            \
    T max_position, max_speed, max_angle, max_rate;                                                     \
    int extraction;            /* QUADSMC_EXTRACTION_* */                                               \
    int angle_derivatives;     /* QUADSMC_ANGLE_DERIVATIVES_* */                                        \
    int rotor_drag_feedforward, command_filter_lead, integral_thrust_scaling; /* 0 or 1 */             \
    /* the position reference model (docs/gain-design.md); reference_bandwidth 0: off */               \
    T reference_bandwidth;     /* rad/s */                                                              \
    T reference_max_accel;     /* m/s^2 */                                                              \
    T reference_max_speed;     /* m/s */                                                                \
    T reference_lead_time;     /* s */                                                                  \
    T drag_adaptation_gain;    /* 1/m^2; 0: off */                                                      \
    T max_drag_adaptation;     /* 1/s */                                                                \
  } quadsmc_config_##S;                                                                                 \
  typedef struct {                                                                                      \
    T position[3];             /* world frame (m) */                                                   \
    T velocity[3];             /* world frame (m/s) */                                                 \
    T quaternion[4];           /* w, x, y, z: body to world (Hamilton) */                               \
    T body_rate[3];            /* body frame (rad/s): a gyro's rates */                                 \
    T rotor_speed[4];          /* measured rotor speeds (rad/s), when rotor_speed_valid is 1 */         \
    int rotor_speed_valid;     /* 1: close the DC motors' speed loop on rotor_speed; 0: feed-forward */ \
  } quadsmc_state_##S;                                                                                  \
  typedef struct {                                                                                      \
    T position[3];             /* world frame (m) */                                                   \
    T velocity[3];             /* m/s */                                                                \
    T acceleration[3];         /* m/s^2 */                                                              \
    T yaw;                     /* heading of the body x axis, the host's yaw (rad) */                  \
    T yaw_rate;                /* rad/s */                                                              \
    T yaw_accel;               /* rad/s^2 */                                                            \
  } quadsmc_setpoint_##S;                                                                               \
  typedef struct {                                                                                      \
    T thrust;                  /* N, along the body's up axis */                                       \
    T torque[3];               /* N m, host body frame */                                               \
    T thrust_request;          /* before the mixer (N) */                                               \
    T torque_request[3];       /* before the mixer, host body frame (N m) */                            \
    T rotor_speed[4];          /* rad/s */                                                              \
    T voltage[4];              /* V, 0 without a DC-motor model */                                     \
    T motor_command[4];        /* in [0, 1] through rotor.thrust_curve */                               \
    T surface[6];              /* S_x, S_y, S_z, S_psi, S_theta, S_phi (quadsmc's ENU/FLU) */           \
    uint32_t status;           /* QUADSMC_STATUS_* bits */                                              \
    uint32_t conversion_status; /* QUADSMC_CONVERSION_* bits */                                        \
  } quadsmc_output_##S;                                                                                 \
  typedef struct {                                                                                      \
    union {                                                                                             \
      unsigned char bytes[SIZE];                                                                        \
      long double align_long_double; /* the strictest alignment C99 offers */                          \
      void* align_pointer;                                                                              \
    } storage;                                                                                          \
  } quadsmc_controller_##S;                                                                             \
  int quadsmc_vehicle_preset_##S(quadsmc_vehicle_##S* vehicle, int preset);                            \
  int quadsmc_config_preset_##S(quadsmc_config_##S* config, int preset, T control_rate_hz);            \
  int quadsmc_config_design_##S(quadsmc_config_##S* config, const quadsmc_vehicle_##S* vehicle,        \
                                T control_rate_hz, T budget_mass, T budget_inertia, T budget_wind_speed, \
                                const char** message);                                                 \
  /* Why quadsmc_config_design_S refuses (QUADSMC_ERROR_CONFIG) or would refuse these arguments:   \
     the design rule or the vehicle's value, as a static string; NULL when it designs. */           \
  const char* quadsmc_design_problem_##S(const quadsmc_vehicle_##S* vehicle, T control_rate_hz,       \
                                         T budget_mass, T budget_inertia, T budget_wind_speed);        \
  int quadsmc_init_##S(quadsmc_controller_##S* controller, const quadsmc_vehicle_##S* vehicle,          \
                       const quadsmc_config_##S* config, int frame_convention, const char** message);  \
  void quadsmc_update_##S(quadsmc_controller_##S* controller, const quadsmc_state_##S* state,           \
                          const quadsmc_setpoint_##S* setpoint, T dt, quadsmc_output_##S* output);     \
  /* A new vehicle and configuration between two updates, the controller kept flying: integrals  \
     keep their acceleration, the command filter its angles. A refused pair changes nothing;       \
     *message names the value (set only on failure). */                                            \
  int quadsmc_retune_##S(quadsmc_controller_##S* controller, const quadsmc_vehicle_##S* vehicle,        \
                         const quadsmc_config_##S* config, const char** message);                      \
  void quadsmc_reset_##S(quadsmc_controller_##S* controller);                                          \
  size_t quadsmc_controller_size_##S(void);                                                            \
  size_t quadsmc_controller_alignment_##S(void);

QUADSMC_C_TYPES(f, float, QUADSMC_CONTROLLER_F_SIZE)
QUADSMC_C_TYPES(d, double, QUADSMC_CONTROLLER_D_SIZE)

uint32_t quadsmc_abi_version(void);

#ifdef __cplusplus
}
#endif

#endif /* QUADSMC_C_QUADSMC_H */
