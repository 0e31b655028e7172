/* quadsmc C API: the sliding-mode controller for C hosts (crazyflie-firmware, Betaflight, any C99
 * flight stack). Plain structs, storage the caller places in static memory, no heap, no
 * exceptions. Link src/c_api/quadsmc_c.cpp, compiled by the host's C++17 compiler (or CMake's
 * quadsmc::c target). docs/firmware.md shows it in use.
 *
 * Every type and function exists for float (suffix _f) and double (suffix _d), written out below
 * one after the other with the same fields. Units are SI and radians.
 *
 * Results. The quadsmc_result functions return QUADSMC_OK, QUADSMC_WARNING (the checks) or a
 * QUADSMC_ERROR_* code. Those with a `message` argument set *message (when message is not NULL)
 * on every failure and warning to a static string naming the value and its range or the rule, and
 * leave it untouched on QUADSMC_OK. update never fails: an uninitialised or invalid controller
 * outputs zeros with QUADSMC_STATUS_CONFIG_INVALID, a NULL or misaligned argument zeros with
 * QUADSMC_STATUS_ARGUMENT_INVALID, bad numbers give a finite, saturated output and status bits.
 *
 * Storage. quadsmc_controller_S is QUADSMC_CONTROLLER_S_SIZE bytes, aligned as long double (the
 * strictest alignment C99 offers: 16 bytes on x86-64 and AArch64, 8 on 32-bit ARM). A variable of
 * that type is aligned by the compiler; storage placed by hand (a byte buffer, memory from another
 * language) must start at a multiple of quadsmc_controller_alignment_S(), else every call refuses
 * it (QUADSMC_ERROR_ALIGNMENT, or QUADSMC_STATUS_ARGUMENT_INVALID from update) and writes nothing.
 * A host checks at start-up that quadsmc_abi_version() == QUADSMC_ABI_VERSION and
 * quadsmc_controller_size_S() == sizeof(quadsmc_controller_S).
 *
 * Frames. The frame convention chosen at init applies to the state, the setpoint and the torques:
 * world ENU with body FLU, or world NED with body FRD.
 *
 * Controllers. The storage holds the sliding-mode controller (quadsmc_init_S), the geometric
 * controller (quadsmc_init_geometric_S) or the cascaded PID (quadsmc_init_pid_S): the init that
 * built it chooses, update, reset and the status bits are the same for all three. quadsmc_c.cpp
 * compiled with QUADSMC_C_CONTROLLERS, the sum of 1 (sliding mode), 2 (geometric) and 4 (PID),
 * holds only those (default 7: all three): an init of another returns QUADSMC_ERROR_ARGUMENT. */
#ifndef QUADSMC_C_QUADSMC_H
#define QUADSMC_C_QUADSMC_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* The interface's version: raised whenever a struct's layout, a function's signature or a
   documented behaviour changes. */
#define QUADSMC_ABI_VERSION 4u

/* What a call returns. */
typedef enum {
  QUADSMC_OK = 0,
  QUADSMC_ERROR_NULL = 1,      /* a pointer argument is NULL */
  QUADSMC_ERROR_ARGUMENT = 2,  /* an enumeration value (preset, convention, model, ...) is unknown */
  QUADSMC_ERROR_VEHICLE = 3,   /* the vehicle fails validation: *message names the value */
  QUADSMC_ERROR_CONFIG = 4,    /* the configuration or the design fails: *message names the value or rule */
  QUADSMC_ERROR_ALIGNMENT = 5, /* the controller storage is not at quadsmc_controller_alignment_S() */
  QUADSMC_WARNING = 6,         /* valid, but a check found something to look at: *message says what */
  QUADSMC_RESULT_FORCE_INT32 = 0x7fffffff, /* this and the next: the type is int32, and every int32 value a valid
                                              one */
  QUADSMC_RESULT_FORCE_INT32_MIN = -0x7fffffff - 1
} quadsmc_result;

/* Vehicle presets (docs/model.md gives their sources). */
typedef enum {
  QUADSMC_PRESET_PAPER = 0,       /* the paper's vehicle (plus, DC motors) and gains */
  QUADSMC_PRESET_CRAZYFLIE = 1,   /* Crazyflie 2.x, X, first-order motors; designed gains */
  QUADSMC_PRESET_HUMMINGBIRD = 2, /* 0.68 kg X quadrotor; designed gains */
  QUADSMC_PRESET_FORCE_INT32 = 0x7fffffff, /* this and the next: the type is int32, and every int32 value a valid
                                              one */
  QUADSMC_PRESET_FORCE_INT32_MIN = -0x7fffffff - 1
} quadsmc_preset;

/* Frame conventions of the state, setpoint and torques. */
typedef enum {
  QUADSMC_FRAME_ENU_FLU = 0, /* world east-north-up, body forward-left-up (ROS, Crazyflie) */
  QUADSMC_FRAME_NED_FRD = 1, /* world north-east-down, body forward-right-down (PX4, ArduPilot) */
  QUADSMC_FRAME_FORCE_INT32 = 0x7fffffff, /* this and the next: the type is int32, and every int32 value a valid
                                             one */
  QUADSMC_FRAME_FORCE_INT32_MIN = -0x7fffffff - 1
} quadsmc_frame_convention;

/* quadsmc_rotor_S.model */
typedef enum {
  QUADSMC_ROTOR_IDEAL = 0,       /* the commanded speed at once, within speed_min and speed_max */
  QUADSMC_ROTOR_DC_MOTOR = 1,    /* the paper's DC motor, eq. (14), driven by a voltage */
  QUADSMC_ROTOR_FIRST_ORDER = 2, /* a first-order lag of time_constant, within speed_min and speed_max */
  QUADSMC_ROTOR_FORCE_INT32 = 0x7fffffff, /* this and the next: the type is int32, and every int32 value a valid
                                             one */
  QUADSMC_ROTOR_FORCE_INT32_MIN = -0x7fffffff - 1
} quadsmc_rotor_model;

/* quadsmc_airframe_S.layout: rotor numbering and spins (s = +1 counter-clockwise seen from above,
   -1 clockwise); docs/frames.md gives them with their sources. The rotor outputs
   (rotor_speed, voltage, motor_command) come in this numbering. */
typedef enum {
  QUADSMC_AIRFRAME_PLUS = 0,              /* 1 +x, 2 +y, 3 -x, 4 -y (body FLU); s = -1, +1, -1, +1 */
  QUADSMC_AIRFRAME_X = 1,                 /* the Crazyflie's: 1 FR, 2 BR, 3 BL, 4 FL; s = +1, -1, +1, -1 */
  QUADSMC_AIRFRAME_CUSTOM = 2,            /* rotor_x, rotor_y, spin as given */
  QUADSMC_AIRFRAME_PX4_QUAD_X = 3,        /* PX4's: 1 FR, 2 BL, 3 FL, 4 BR; s = +1, +1, -1, -1 */
  QUADSMC_AIRFRAME_BETAFLIGHT_QUAD_X = 4, /* Betaflight's, props in: 1 BR, 2 FR, 3 BL, 4 FL; s = -1, +1, +1, -1 */
  QUADSMC_AIRFRAME_FORCE_INT32 = 0x7fffffff, /* this and the next: the type is int32, and every int32 value a valid
                                                one */
  QUADSMC_AIRFRAME_FORCE_INT32_MIN = -0x7fffffff - 1
} quadsmc_airframe_layout;

/* quadsmc_config_S.switching: the switching function of eq. (25) */
typedef enum {
  QUADSMC_SWITCHING_SIGN = 0,       /* sign(S) */
  QUADSMC_SWITCHING_SATURATION = 1, /* sat(S / Phi) */
  QUADSMC_SWITCHING_TANH = 2,       /* tanh(S / Phi) */
  QUADSMC_SWITCHING_FORCE_INT32 = 0x7fffffff, /* this and the next: the type is int32, and every int32 value a
                                                 valid one */
  QUADSMC_SWITCHING_FORCE_INT32_MIN = -0x7fffffff - 1
} quadsmc_switching;

/* quadsmc_config_S.algorithm: the law on every surface (docs/gain-design.md) */
typedef enum {
  QUADSMC_ALGORITHM_FIRST_ORDER = 0,    /* eq. (25): k, Phi, switching, integral_gain */
  QUADSMC_ALGORITHM_SUPER_TWISTING = 1, /* super-twisting: twisting_root_gain, twisting_sign_gain */
  QUADSMC_ALGORITHM_FORCE_INT32 = 0x7fffffff, /* this and the next: the type is int32, and every int32 value a
                                                 valid one */
  QUADSMC_ALGORITHM_FORCE_INT32_MIN = -0x7fffffff - 1
} quadsmc_algorithm;

/* quadsmc_config_S.extraction: the desired roll and pitch from the position laws */
typedef enum {
  QUADSMC_EXTRACTION_PAPER_MODEL = 0, /* the paper's small-angle formula */
  QUADSMC_EXTRACTION_RIGID_BODY = 1,  /* the rigid body's exact one */
  QUADSMC_EXTRACTION_FORCE_INT32 = 0x7fffffff, /* this and the next: the type is int32, and every int32 value a
                                                  valid one */
  QUADSMC_EXTRACTION_FORCE_INT32_MIN = -0x7fffffff - 1
} quadsmc_extraction;

/* quadsmc_config_S.angle_derivatives: the desired roll and pitch rates */
typedef enum {
  QUADSMC_ANGLE_DERIVATIVES_ZERO = 0,           /* taken as zero, as the paper does */
  QUADSMC_ANGLE_DERIVATIVES_COMMAND_FILTER = 1, /* from a second-order command filter */
  QUADSMC_ANGLE_DERIVATIVES_FORCE_INT32 = 0x7fffffff, /* this and the next: the type is int32, and every int32
                                                         value a valid one */
  QUADSMC_ANGLE_DERIVATIVES_FORCE_INT32_MIN = -0x7fffffff - 1
} quadsmc_angle_derivatives;

/* Which controller a storage holds: chosen by the init that built it (docs/baselines.md). */
typedef enum {
  QUADSMC_CONTROLLER_NONE = 0,         /* none: never initialised, or its init was refused */
  QUADSMC_CONTROLLER_SLIDING_MODE = 1, /* quadsmc_init_S: the sliding-mode controller */
  QUADSMC_CONTROLLER_GEOMETRIC = 2,    /* quadsmc_init_geometric_S: Lee et al.'s tracking controller on SE(3) */
  QUADSMC_CONTROLLER_PID = 3,          /* quadsmc_init_pid_S: the cascaded PID of crazyflie-firmware's structure */
  QUADSMC_CONTROLLER_FORCE_INT32 = 0x7fffffff, /* this and the next: the type is int32, and every int32 value a
                                                  valid one */
  QUADSMC_CONTROLLER_FORCE_INT32_MIN = -0x7fffffff - 1
} quadsmc_controller_kind;

/* Status bits of quadsmc_output_S.status (quadsmc::ControlStatus, and the C API's own). */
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
#define QUADSMC_STATUS_FALLBACK_MASK                                                   \
  (QUADSMC_STATUS_CONFIG_INVALID | QUADSMC_STATUS_STATE_NONFINITE |                    \
   QUADSMC_STATUS_INTERNAL_NONFINITE | QUADSMC_STATUS_STATE_OUT_OF_RANGE)
/* Bits of quadsmc_output_S.conversion_status (the quaternion state's conversion). */
#define QUADSMC_CONVERSION_QUATERNION_INVALID (1u << 0) /* zero, non-finite or |q| beyond 1 +- 0.1 */
#define QUADSMC_CONVERSION_ATTITUDE_SINGULAR (1u << 1)  /* pitch within 1e-3 rad of +-90 degrees */

/* Storage sizes (bytes), checked against the C++ types when quadsmc_c.cpp compiles. */
#define QUADSMC_CONTROLLER_F_SIZE 1664
#define QUADSMC_CONTROLLER_D_SIZE 3328

/* ==== float ==== */

/* One rotor and its motor (float). Defaults: quadsmc_vehicle_default_f(). */
typedef struct {
  float thrust_coeff;                   /* kf: thrust F = kf w^2 (N s^2); default 0: set it */
  float drag_coeff;                     /* kd: reaction torque kd w^2 (N m s^2); default 0: set it */
  float rotor_inertia;                  /* Jr (kg m^2); default 0 */
  float motor_gain;                     /* DC motor, eq. (14): b (rad/s^2/V); default 0 */
  float friction_const;                 /* DC motor: beta0 (rad/s^2); default 0 */
  float friction_lin;                   /* DC motor: beta1 (1/s); default 0 */
  float friction_quad;                  /* DC motor: beta2 (1/rad); default 0 */
  float voltage_max;                    /* DC motor: V_max (V); default 0 */
  quadsmc_rotor_model model;            /* default QUADSMC_ROTOR_DC_MOTOR */
  float time_constant;                  /* first order: tau (s); default 0 */
  float speed_min;                      /* first order, ideal: lowest speed, an ESC's idle (rad/s); default 0 */
  float speed_max;                      /* first order, ideal: highest speed (rad/s); default 0 */
  float thrust_curve;                   /* a of F / F_max = (1 - a) u + a u^2 for motor_command (-); default 1 */
  float rotor_drag_coeff;               /* H-force per rotor and rad/s (N s^2/m); default 0: none */
  float inflow_coeff;                   /* thrust lost in climb per rotor and rad/s (N s^2/m); default 0: none */
} quadsmc_rotor_f;

/* Where the rotors are and how they spin (float). */
typedef struct {
  quadsmc_airframe_layout layout;       /* default QUADSMC_AIRFRAME_PLUS */
  float rotor_x[4];                     /* custom: hub positions along the body's forward axis, FLU (m); default 0 */
  float rotor_y[4];                     /* custom: hub positions along the body's left axis, FLU (m); default 0 */
  float spin[4];                        /* custom: +1 counter-clockwise seen from above, -1 clockwise; default -1,
                                           +1, -1, +1 */
  float thrust_scale[4];                /* kf_i = thrust_scale_i kf (-); default 1 */
  float drag_scale[4];                  /* kd_i = drag_scale_i kd (-); default 1 */
  float rotor_height;                   /* hubs above the centre of mass (m); default 0 */
} quadsmc_airframe_f;

/* The vehicle the controller models (float). quadsmc_vehicle_default_f() gives the defaults below;
 * quadsmc_vehicle_preset_f() a whole vehicle.
 */
typedef struct {
  float mass;                           /* kg; default 0: set it */
  float arm_length;                     /* centre of mass to rotor axis (m); default 0: set it */
  float gravity;                        /* m/s^2; default 0: set it */
  float inertia[3];                     /* Ixx, Iyy, Izz about the FLU body axes (kg m^2); default 0: set them */
  float rotational_friction[3];         /* Kfa (N m s^2); default 0 */
  float translational_drag[3];          /* Kft (N s/m); default 0 */
  quadsmc_rotor_f rotor;                /* the four rotors' common parameters */
  quadsmc_airframe_f airframe;          /* their layout */
} quadsmc_vehicle_f;

/* The controller's gains, limits and choices (float); channels x, y, z, psi, theta, phi. quadsmc_config_default_f()
 * gives the defaults below (no gains: init names the first to set); quadsmc_config_preset_f() and
 * quadsmc_config_design_f() a whole configuration.
 */
typedef struct {
  float lambda[6];                      /* surface slopes (1/s); default 0: set them */
  float k[6];                           /* switching gains (m/s^2, rad/s^2); default 0: set them */
  float boundary_layer[6];              /* Phi of sat and tanh (m/s, rad/s); default 0: set them */
  float integral_gain[6];               /* lambda_I (1/s^2); default 0: no integral surface */
  quadsmc_switching switching;          /* default QUADSMC_SWITCHING_SATURATION */
  quadsmc_algorithm algorithm;          /* default QUADSMC_ALGORITHM_FIRST_ORDER */
  float twisting_root_gain[6];          /* super-twisting k1 ((m/s)^(1/2)/s, rad^(1/2)/s^(3/2)); default 0 */
  float twisting_sign_gain[6];          /* super-twisting k2, the rate of w (m/s^3, rad/s^3); default 0 */
  float command_filter_frequency;       /* rad/s; default 50 */
  float rotor_speed_gain;               /* rotor speed loop bandwidth with measured speeds (1/s); default 40 */
  float max_tilt;                       /* bound on the desired roll and pitch (rad); default 0.6 */
  float min_vertical_accel;             /* lower bound on U_z, against a commanded free fall (m/s^2); default 2 */
  float min_thrust_cosine;              /* below this cos(theta) cos(phi) the thrust ramps to 0 (-); default 0.5 */
  float max_dt;                         /* a longer controller period is refused (s); default 0.1 */
  float max_integral_accel;             /* anti-windup bound on |lambda_I int(e)| (m/s^2, rad/s^2); default 3 */
  float max_tracking_error;             /* tracking envelope: |setpoint - position| (m); default 2 */
  float max_tracking_tilt;              /* tracking envelope: tilt from the vertical (rad); default 1.2 */
  float max_position;                   /* plausible |x|, |y|, |z| of the state and setpoint (m); default 1e5 */
  float max_speed;                      /* plausible velocities (m/s) and setpoint accelerations (m/s^2); default
                                           1e3 */
  float max_angle;                      /* plausible |psi|, |theta|, |phi| and setpoint yaw (rad); default 1e4 */
  float max_rate;                       /* plausible body rates, setpoint yaw rate and acceleration (rad/s,
                                           rad/s^2); default 1e3 */
  quadsmc_extraction extraction;        /* default QUADSMC_EXTRACTION_RIGID_BODY */
  quadsmc_angle_derivatives angle_derivatives;
  /* default QUADSMC_ANGLE_DERIVATIVES_COMMAND_FILTER */
  bool rotor_drag_feedforward;          /* default false */
  bool command_filter_lead;             /* default false */
  bool integral_thrust_scaling;         /* default false */
  float reference_bandwidth;            /* position reference model, docs/gain-design.md (rad/s); default 0: off */
  float reference_max_accel;            /* its bound on the acceleration it adds (m/s^2); default 3 */
  float reference_max_speed;            /* its bound on the velocity it adds (m/s); default 1.2 */
  float reference_lead_time;            /* the setpoint's acceleration given this far ahead (s); default 0 */
  float drag_adaptation_gain;           /* gamma of the horizontal drag adaptation (1/m^2); default 0: off */
  float max_drag_adaptation;            /* bound on the learnt drag rate (1/s); default 1 */
} quadsmc_config_f;

/* The limits the baseline controllers share with the sliding-mode controller (float): the quadsmc_config_f fields
 * of the same names, meanings and defaults.
 */
typedef struct {
  float max_tilt;                       /* rad; default 0.6 */
  float min_vertical_accel;             /* m/s^2; default 2 */
  float max_dt;                         /* s; default 0.1 */
  float max_tracking_error;             /* m; default 2 */
  float max_tracking_tilt;              /* rad; default 1.2 */
  float max_position;                   /* m; default 1e5 */
  float max_speed;                      /* m/s, m/s^2; default 1e3 */
  float max_angle;                      /* rad; default 1e4 */
  float max_rate;                       /* rad/s, rad/s^2; default 1e3 */
} quadsmc_limits_f;

/* The geometric controller's gains (float), per unit mass and inertia (docs/baselines.md). quadsmc_geometric_config_
 * default_f() gives crazyflie-firmware's controller_lee gains on the Crazyflie's inertia; quadsmc_geometric_config_
 * design_f() the gains designed from a vehicle.
 */
typedef struct {
  float position_gain[3];               /* k_x / m, world x, y, z (1/s^2); default 7 */
  float velocity_gain[3];               /* k_v / m (1/s); default 4 */
  float attitude_gain[3];               /* k_R / J, body x, y, z (1/s^2) */
  float rate_gain[3];                   /* k_W / J, body x, y, z (1/s) */
  float rotor_speed_gain;               /* rotor speed loop bandwidth with measured speeds (1/s); default 40 */
  bool jerk_feedforward;                /* Omega_d from the change of the setpoint's acceleration; default false */
  quadsmc_limits_f limits;
} quadsmc_geometric_config_f;

/* The cascaded PID's gains (float), per unit mass and inertia (docs/baselines.md). quadsmc_pid_config_default_f()
 * gives its defaults, quadsmc_pid_config_design_f() the gains designed from a vehicle.
 */
typedef struct {
  float position_p[3];                  /* velocity command per position error, world x, y, z (1/s); default 1.5 */
  float velocity_p[3];                  /* acceleration per velocity error (1/s); default 6 */
  float velocity_i[3];                  /* ... per integrated velocity error (1/s^2); default 1 */
  float attitude_p[3];                  /* rate command per roll, pitch, yaw error (1/s); default 7, 7, 5 */
  float attitude_i[3];                  /* ... per integrated angle error (1/s^2); default 0 */
  float rate_p[3];                      /* angular acceleration per rate error, body x, y, z (1/s); default 28, 28, 20 */
  float rate_i[3];                      /* ... per integrated rate error (1/s^2); default 0 */
  float rate_d[3];                      /* ... per rate error's derivative (-); default 0 */
  float max_speed_offset;               /* bound on the velocity command's offset from the setpoint's (m/s); default 1 */
  float max_velocity_integral;          /* anti-windup bound of the velocity integral (m/s^2); default 3 */
  float max_attitude_integral;          /* ... of the attitude integrals (rad/s); default 2 */
  float max_rate_integral;              /* ... of the rate integrals (rad/s^2); default 50 */
  float rotor_speed_gain;               /* rotor speed loop bandwidth with measured speeds (1/s); default 40 */
  quadsmc_limits_f limits;
} quadsmc_pid_config_f;

/* The estimator's state in the host's frames (float). */
typedef struct {
  float position[3];                    /* world frame (m) */
  float velocity[3];                    /* world frame (m/s) */
  float quaternion[4];                  /* w, x, y, z: body to world (Hamilton) */
  float body_rate[3];                   /* body frame (rad/s): a gyro's rates */
  float rotor_speed[4];                 /* measured rotor speeds (rad/s), read when rotor_speed_valid */
  bool rotor_speed_valid;               /* true: close the DC motors' speed loop on rotor_speed; false: feed-
                                           forward */
} quadsmc_state_f;

/* Where the vehicle should be (float): world frame, yaw about the host's vertical axis. */
typedef struct {
  float position[3];                    /* m */
  float velocity[3];                    /* m/s */
  float acceleration[3];                /* m/s^2 */
  float yaw;                            /* heading of the body's forward axis, the host's yaw (rad) */
  float yaw_rate;                       /* rad/s */
  float yaw_accel;                      /* rad/s^2 */
} quadsmc_setpoint_f;

/* What one update gives (float). Rotor outputs come in the numbering of the vehicle's layout (QUADSMC_AIRFRAME_*). */
typedef struct {
  float thrust;                         /* N, along the body's up axis */
  float torque[3];                      /* N m, host body frame */
  float thrust_request;                 /* before the mixer (N) */
  float torque_request[3];              /* before the mixer, host body frame (N m) */
  float rotor_speed[4];                 /* rad/s */
  float voltage[4];                     /* V, 0 without a DC-motor model */
  float motor_command[4];               /* in [0, 1] through rotor.thrust_curve */
  float surface[6];                     /* S_x, S_y, S_z, S_psi, S_theta, S_phi (quadsmc's ENU/FLU) */
  uint32_t status;                      /* QUADSMC_STATUS_* bits */
  uint32_t conversion_status;           /* QUADSMC_CONVERSION_* bits */
} quadsmc_output_f;

/* The controller's storage (float): QUADSMC_CONTROLLER_F_SIZE bytes, aligned as long double. Place it in static
 * memory; storage placed by hand must start at a multiple of quadsmc_controller_alignment_f().
 */
typedef struct {
  union {
    unsigned char bytes[QUADSMC_CONTROLLER_F_SIZE];
    long double align_long_double; /* the strictest alignment C99 offers */
    void* align_pointer;
  } storage;
} quadsmc_controller_f;

/* Every field at its default (the comments above): the physical values 0, to be set before init, which names the
 * first one missing.
 */
quadsmc_result quadsmc_vehicle_default_f(quadsmc_vehicle_f* vehicle);

/* Every field at its default: no gains (init names the first to set), the C++ limits and choices. */
quadsmc_result quadsmc_config_default_f(quadsmc_config_f* config);

/* A preset's whole vehicle (QUADSMC_ERROR_ARGUMENT for an unknown preset). */
quadsmc_result quadsmc_vehicle_preset_f(quadsmc_vehicle_f* vehicle, quadsmc_preset preset);

/* A preset's configuration at control_rate_hz: the paper's gains, or the design for the Crazyflie and the 0.68 kg
 * quadrotor.
 */
quadsmc_result quadsmc_config_preset_f(quadsmc_config_f* config, quadsmc_preset preset, float control_rate_hz);

/* The gains designed from the vehicle for control_rate_hz and the uncertainty budget (relative mass and inertia
 * errors, steady wind in m/s; docs/gain-design.md). A vehicle, rate or budget it cannot design for is refused with
 * the rule in *message.
 */
quadsmc_result quadsmc_config_design_f(quadsmc_config_f* config, const quadsmc_vehicle_f* vehicle,
                                       float control_rate_hz, float budget_mass, float budget_inertia,
                                       float budget_wind_speed, const char** message);

/* The same for a law: QUADSMC_ALGORITHM_SUPER_TWISTING adds the super-twisting gains to the design
 * (docs/gain-design.md, "Super-twisting"); an algorithm that is not a QUADSMC_ALGORITHM_* value is refused
 * (QUADSMC_ERROR_ARGUMENT).
 */
quadsmc_result quadsmc_config_design_law_f(quadsmc_config_f* config, const quadsmc_vehicle_f* vehicle,
                                           float control_rate_hz, float budget_mass, float budget_inertia,
                                           float budget_wind_speed, quadsmc_algorithm algorithm,
                                           const char** message);

/* Why quadsmc_config_design_f refuses (or would refuse) these arguments: the rule or the vehicle's value, as a static
 * string; NULL when it designs.
 */
const char* quadsmc_design_problem_f(const quadsmc_vehicle_f* vehicle, float control_rate_hz, float budget_mass,
                                     float budget_inertia, float budget_wind_speed);

/* A valid vehicle that deserves a look (an inertia beyond the triangle inequality, ...): QUADSMC_WARNING with the
 * reason in *message; QUADSMC_OK when there is none; the refusal's code and message for an invalid one.
 */
quadsmc_result quadsmc_vehicle_check_f(const quadsmc_vehicle_f* vehicle, const char** message);

/* The design rules (docs/gain-design.md) checked on a configuration for this vehicle, rate and budget:
 * QUADSMC_WARNING with the rule it breaks in *message, QUADSMC_OK when it keeps them all, the refusal's code and
 * message for an invalid vehicle or configuration.
 */
quadsmc_result quadsmc_design_check_f(const quadsmc_vehicle_f* vehicle, const quadsmc_config_f* config,
                                      float control_rate_hz, float budget_mass, float budget_inertia,
                                      float budget_wind_speed, const char** message);

/* Builds the controller in the caller's storage for this vehicle, configuration and frame convention. A refused one
 * leaves no controller (update then gives zeros) and names the value and its range in *message.
 */
quadsmc_result quadsmc_init_f(quadsmc_controller_f* controller, const quadsmc_vehicle_f* vehicle,
                              const quadsmc_config_f* config, quadsmc_frame_convention frame_convention,
                              const char** message);

/* One control update dt seconds after the previous one. Never fails: see the status bits. */
void quadsmc_update_f(quadsmc_controller_f* controller, const quadsmc_state_f* state,
                      const quadsmc_setpoint_f* setpoint, float dt, quadsmc_output_f* output);

/* A new vehicle and configuration between two updates, the controller kept flying: integrals keep their acceleration,
 * the command filter its angles. A refused pair changes nothing; *message names the value.
 */
quadsmc_result quadsmc_retune_f(quadsmc_controller_f* controller, const quadsmc_vehicle_f* vehicle,
                                const quadsmc_config_f* config, const char** message);

/* Forgets the integrals, the command filter, the reference model and the held setpoint. */
void quadsmc_reset_f(quadsmc_controller_f* controller);

/* sizeof(quadsmc_controller_f) and its alignment in the library linked in. */
size_t quadsmc_controller_size_f(void);
size_t quadsmc_controller_alignment_f(void);

/* The baselines, behind the same storage, update, reset and status bits (docs/baselines.md). quadsmc_retune_f
 * refuses them: init again.
 */
/* The geometric controller's defaults (the comments above). */
quadsmc_result quadsmc_geometric_config_default_f(quadsmc_geometric_config_f* config);

/* Its gains designed from the vehicle, for control_rate_hz and the uncertainty budget, as quadsmc_config_design_f
 * (the same rules and refusals).
 */
quadsmc_result quadsmc_geometric_config_design_f(quadsmc_geometric_config_f* config, const quadsmc_vehicle_f* vehicle,
                                                 float control_rate_hz, float budget_mass, float budget_inertia,
                                                 float budget_wind_speed, const char** message);

/* Builds the geometric controller in the caller's storage, as quadsmc_init_f. */
quadsmc_result quadsmc_init_geometric_f(quadsmc_controller_f* controller, const quadsmc_vehicle_f* vehicle,
                                        const quadsmc_geometric_config_f* config,
                                        quadsmc_frame_convention frame_convention, const char** message);

/* The cascaded PID's defaults (the comments above). */
quadsmc_result quadsmc_pid_config_default_f(quadsmc_pid_config_f* config);

/* Its gains designed from the vehicle, as quadsmc_config_design_f. */
quadsmc_result quadsmc_pid_config_design_f(quadsmc_pid_config_f* config, const quadsmc_vehicle_f* vehicle,
                                           float control_rate_hz, float budget_mass, float budget_inertia,
                                           float budget_wind_speed, const char** message);

/* Builds the cascaded PID in the caller's storage, as quadsmc_init_f. */
quadsmc_result quadsmc_init_pid_f(quadsmc_controller_f* controller, const quadsmc_vehicle_f* vehicle,
                                  const quadsmc_pid_config_f* config, quadsmc_frame_convention frame_convention,
                                  const char** message);

/* Which controller the storage holds (QUADSMC_CONTROLLER_NONE for NULL, misaligned or uninitialised storage). */
quadsmc_controller_kind quadsmc_controller_kind_f(const quadsmc_controller_f* controller);

/* ==== double ==== */

/* One rotor and its motor (double). Defaults: quadsmc_vehicle_default_d(). */
typedef struct {
  double thrust_coeff;                  /* kf: thrust F = kf w^2 (N s^2); default 0: set it */
  double drag_coeff;                    /* kd: reaction torque kd w^2 (N m s^2); default 0: set it */
  double rotor_inertia;                 /* Jr (kg m^2); default 0 */
  double motor_gain;                    /* DC motor, eq. (14): b (rad/s^2/V); default 0 */
  double friction_const;                /* DC motor: beta0 (rad/s^2); default 0 */
  double friction_lin;                  /* DC motor: beta1 (1/s); default 0 */
  double friction_quad;                 /* DC motor: beta2 (1/rad); default 0 */
  double voltage_max;                   /* DC motor: V_max (V); default 0 */
  quadsmc_rotor_model model;            /* default QUADSMC_ROTOR_DC_MOTOR */
  double time_constant;                 /* first order: tau (s); default 0 */
  double speed_min;                     /* first order, ideal: lowest speed, an ESC's idle (rad/s); default 0 */
  double speed_max;                     /* first order, ideal: highest speed (rad/s); default 0 */
  double thrust_curve;                  /* a of F / F_max = (1 - a) u + a u^2 for motor_command (-); default 1 */
  double rotor_drag_coeff;              /* H-force per rotor and rad/s (N s^2/m); default 0: none */
  double inflow_coeff;                  /* thrust lost in climb per rotor and rad/s (N s^2/m); default 0: none */
} quadsmc_rotor_d;

/* Where the rotors are and how they spin (double). */
typedef struct {
  quadsmc_airframe_layout layout;       /* default QUADSMC_AIRFRAME_PLUS */
  double rotor_x[4];                    /* custom: hub positions along the body's forward axis, FLU (m); default 0 */
  double rotor_y[4];                    /* custom: hub positions along the body's left axis, FLU (m); default 0 */
  double spin[4];                       /* custom: +1 counter-clockwise seen from above, -1 clockwise; default -1,
                                           +1, -1, +1 */
  double thrust_scale[4];               /* kf_i = thrust_scale_i kf (-); default 1 */
  double drag_scale[4];                 /* kd_i = drag_scale_i kd (-); default 1 */
  double rotor_height;                  /* hubs above the centre of mass (m); default 0 */
} quadsmc_airframe_d;

/* The vehicle the controller models (double). quadsmc_vehicle_default_d() gives the defaults below;
 * quadsmc_vehicle_preset_d() a whole vehicle.
 */
typedef struct {
  double mass;                          /* kg; default 0: set it */
  double arm_length;                    /* centre of mass to rotor axis (m); default 0: set it */
  double gravity;                       /* m/s^2; default 0: set it */
  double inertia[3];                    /* Ixx, Iyy, Izz about the FLU body axes (kg m^2); default 0: set them */
  double rotational_friction[3];        /* Kfa (N m s^2); default 0 */
  double translational_drag[3];         /* Kft (N s/m); default 0 */
  quadsmc_rotor_d rotor;                /* the four rotors' common parameters */
  quadsmc_airframe_d airframe;          /* their layout */
} quadsmc_vehicle_d;

/* The controller's gains, limits and choices (double); channels x, y, z, psi, theta, phi. quadsmc_config_default_d()
 * gives the defaults below (no gains: init names the first to set); quadsmc_config_preset_d() and
 * quadsmc_config_design_d() a whole configuration.
 */
typedef struct {
  double lambda[6];                     /* surface slopes (1/s); default 0: set them */
  double k[6];                          /* switching gains (m/s^2, rad/s^2); default 0: set them */
  double boundary_layer[6];             /* Phi of sat and tanh (m/s, rad/s); default 0: set them */
  double integral_gain[6];              /* lambda_I (1/s^2); default 0: no integral surface */
  quadsmc_switching switching;          /* default QUADSMC_SWITCHING_SATURATION */
  quadsmc_algorithm algorithm;          /* default QUADSMC_ALGORITHM_FIRST_ORDER */
  double twisting_root_gain[6];         /* super-twisting k1 ((m/s)^(1/2)/s, rad^(1/2)/s^(3/2)); default 0 */
  double twisting_sign_gain[6];         /* super-twisting k2, the rate of w (m/s^3, rad/s^3); default 0 */
  double command_filter_frequency;      /* rad/s; default 50 */
  double rotor_speed_gain;              /* rotor speed loop bandwidth with measured speeds (1/s); default 40 */
  double max_tilt;                      /* bound on the desired roll and pitch (rad); default 0.6 */
  double min_vertical_accel;            /* lower bound on U_z, against a commanded free fall (m/s^2); default 2 */
  double min_thrust_cosine;             /* below this cos(theta) cos(phi) the thrust ramps to 0 (-); default 0.5 */
  double max_dt;                        /* a longer controller period is refused (s); default 0.1 */
  double max_integral_accel;            /* anti-windup bound on |lambda_I int(e)| (m/s^2, rad/s^2); default 3 */
  double max_tracking_error;            /* tracking envelope: |setpoint - position| (m); default 2 */
  double max_tracking_tilt;             /* tracking envelope: tilt from the vertical (rad); default 1.2 */
  double max_position;                  /* plausible |x|, |y|, |z| of the state and setpoint (m); default 1e5 */
  double max_speed;                     /* plausible velocities (m/s) and setpoint accelerations (m/s^2); default
                                           1e3 */
  double max_angle;                     /* plausible |psi|, |theta|, |phi| and setpoint yaw (rad); default 1e4 */
  double max_rate;                      /* plausible body rates, setpoint yaw rate and acceleration (rad/s,
                                           rad/s^2); default 1e3 */
  quadsmc_extraction extraction;        /* default QUADSMC_EXTRACTION_RIGID_BODY */
  quadsmc_angle_derivatives angle_derivatives;
  /* default QUADSMC_ANGLE_DERIVATIVES_COMMAND_FILTER */
  bool rotor_drag_feedforward;          /* default false */
  bool command_filter_lead;             /* default false */
  bool integral_thrust_scaling;         /* default false */
  double reference_bandwidth;           /* position reference model, docs/gain-design.md (rad/s); default 0: off */
  double reference_max_accel;           /* its bound on the acceleration it adds (m/s^2); default 3 */
  double reference_max_speed;           /* its bound on the velocity it adds (m/s); default 1.2 */
  double reference_lead_time;           /* the setpoint's acceleration given this far ahead (s); default 0 */
  double drag_adaptation_gain;          /* gamma of the horizontal drag adaptation (1/m^2); default 0: off */
  double max_drag_adaptation;           /* bound on the learnt drag rate (1/s); default 1 */
} quadsmc_config_d;

/* The limits the baseline controllers share with the sliding-mode controller (double): the quadsmc_config_d fields
 * of the same names, meanings and defaults.
 */
typedef struct {
  double max_tilt;                       /* rad; default 0.6 */
  double min_vertical_accel;             /* m/s^2; default 2 */
  double max_dt;                         /* s; default 0.1 */
  double max_tracking_error;             /* m; default 2 */
  double max_tracking_tilt;              /* rad; default 1.2 */
  double max_position;                   /* m; default 1e5 */
  double max_speed;                      /* m/s, m/s^2; default 1e3 */
  double max_angle;                      /* rad; default 1e4 */
  double max_rate;                       /* rad/s, rad/s^2; default 1e3 */
} quadsmc_limits_d;

/* The geometric controller's gains (double), per unit mass and inertia (docs/baselines.md). quadsmc_geometric_config_
 * default_d() gives crazyflie-firmware's controller_lee gains on the Crazyflie's inertia; quadsmc_geometric_config_
 * design_d() the gains designed from a vehicle.
 */
typedef struct {
  double position_gain[3];               /* k_x / m, world x, y, z (1/s^2); default 7 */
  double velocity_gain[3];               /* k_v / m (1/s); default 4 */
  double attitude_gain[3];               /* k_R / J, body x, y, z (1/s^2) */
  double rate_gain[3];                   /* k_W / J, body x, y, z (1/s) */
  double rotor_speed_gain;               /* rotor speed loop bandwidth with measured speeds (1/s); default 40 */
  bool jerk_feedforward;                /* Omega_d from the change of the setpoint's acceleration; default false */
  quadsmc_limits_d limits;
} quadsmc_geometric_config_d;

/* The cascaded PID's gains (double), per unit mass and inertia (docs/baselines.md). quadsmc_pid_config_default_d()
 * gives its defaults, quadsmc_pid_config_design_d() the gains designed from a vehicle.
 */
typedef struct {
  double position_p[3];                  /* velocity command per position error, world x, y, z (1/s); default 1.5 */
  double velocity_p[3];                  /* acceleration per velocity error (1/s); default 6 */
  double velocity_i[3];                  /* ... per integrated velocity error (1/s^2); default 1 */
  double attitude_p[3];                  /* rate command per roll, pitch, yaw error (1/s); default 7, 7, 5 */
  double attitude_i[3];                  /* ... per integrated angle error (1/s^2); default 0 */
  double rate_p[3];                      /* angular acceleration per rate error, body x, y, z (1/s); default 28, 28, 20 */
  double rate_i[3];                      /* ... per integrated rate error (1/s^2); default 0 */
  double rate_d[3];                      /* ... per rate error's derivative (-); default 0 */
  double max_speed_offset;               /* bound on the velocity command's offset from the setpoint's (m/s); default 1 */
  double max_velocity_integral;          /* anti-windup bound of the velocity integral (m/s^2); default 3 */
  double max_attitude_integral;          /* ... of the attitude integrals (rad/s); default 2 */
  double max_rate_integral;              /* ... of the rate integrals (rad/s^2); default 50 */
  double rotor_speed_gain;               /* rotor speed loop bandwidth with measured speeds (1/s); default 40 */
  quadsmc_limits_d limits;
} quadsmc_pid_config_d;

/* The estimator's state in the host's frames (double). */
typedef struct {
  double position[3];                   /* world frame (m) */
  double velocity[3];                   /* world frame (m/s) */
  double quaternion[4];                 /* w, x, y, z: body to world (Hamilton) */
  double body_rate[3];                  /* body frame (rad/s): a gyro's rates */
  double rotor_speed[4];                /* measured rotor speeds (rad/s), read when rotor_speed_valid */
  bool rotor_speed_valid;               /* true: close the DC motors' speed loop on rotor_speed; false: feed-
                                           forward */
} quadsmc_state_d;

/* Where the vehicle should be (double): world frame, yaw about the host's vertical axis. */
typedef struct {
  double position[3];                   /* m */
  double velocity[3];                   /* m/s */
  double acceleration[3];               /* m/s^2 */
  double yaw;                           /* heading of the body's forward axis, the host's yaw (rad) */
  double yaw_rate;                      /* rad/s */
  double yaw_accel;                     /* rad/s^2 */
} quadsmc_setpoint_d;

/* What one update gives (double). Rotor outputs come in the numbering of the vehicle's layout (QUADSMC_AIRFRAME_*).
 */
typedef struct {
  double thrust;                        /* N, along the body's up axis */
  double torque[3];                     /* N m, host body frame */
  double thrust_request;                /* before the mixer (N) */
  double torque_request[3];             /* before the mixer, host body frame (N m) */
  double rotor_speed[4];                /* rad/s */
  double voltage[4];                    /* V, 0 without a DC-motor model */
  double motor_command[4];              /* in [0, 1] through rotor.thrust_curve */
  double surface[6];                    /* S_x, S_y, S_z, S_psi, S_theta, S_phi (quadsmc's ENU/FLU) */
  uint32_t status;                      /* QUADSMC_STATUS_* bits */
  uint32_t conversion_status;           /* QUADSMC_CONVERSION_* bits */
} quadsmc_output_d;

/* The controller's storage (double): QUADSMC_CONTROLLER_D_SIZE bytes, aligned as long double. Place it in static
 * memory; storage placed by hand must start at a multiple of quadsmc_controller_alignment_d().
 */
typedef struct {
  union {
    unsigned char bytes[QUADSMC_CONTROLLER_D_SIZE];
    long double align_long_double; /* the strictest alignment C99 offers */
    void* align_pointer;
  } storage;
} quadsmc_controller_d;

/* Every field at its default (the comments above): the physical values 0, to be set before init, which names the
 * first one missing.
 */
quadsmc_result quadsmc_vehicle_default_d(quadsmc_vehicle_d* vehicle);

/* Every field at its default: no gains (init names the first to set), the C++ limits and choices. */
quadsmc_result quadsmc_config_default_d(quadsmc_config_d* config);

/* A preset's whole vehicle (QUADSMC_ERROR_ARGUMENT for an unknown preset). */
quadsmc_result quadsmc_vehicle_preset_d(quadsmc_vehicle_d* vehicle, quadsmc_preset preset);

/* A preset's configuration at control_rate_hz: the paper's gains, or the design for the Crazyflie and the 0.68 kg
 * quadrotor.
 */
quadsmc_result quadsmc_config_preset_d(quadsmc_config_d* config, quadsmc_preset preset, double control_rate_hz);

/* The gains designed from the vehicle for control_rate_hz and the uncertainty budget (relative mass and inertia
 * errors, steady wind in m/s; docs/gain-design.md). A vehicle, rate or budget it cannot design for is refused with
 * the rule in *message.
 */
quadsmc_result quadsmc_config_design_d(quadsmc_config_d* config, const quadsmc_vehicle_d* vehicle,
                                       double control_rate_hz, double budget_mass, double budget_inertia,
                                       double budget_wind_speed, const char** message);

/* The same for a law: QUADSMC_ALGORITHM_SUPER_TWISTING adds the super-twisting gains to the design
 * (docs/gain-design.md, "Super-twisting"); an algorithm that is not a QUADSMC_ALGORITHM_* value is refused
 * (QUADSMC_ERROR_ARGUMENT).
 */
quadsmc_result quadsmc_config_design_law_d(quadsmc_config_d* config, const quadsmc_vehicle_d* vehicle,
                                           double control_rate_hz, double budget_mass, double budget_inertia,
                                           double budget_wind_speed, quadsmc_algorithm algorithm,
                                           const char** message);

/* Why quadsmc_config_design_d refuses (or would refuse) these arguments: the rule or the vehicle's value, as a static
 * string; NULL when it designs.
 */
const char* quadsmc_design_problem_d(const quadsmc_vehicle_d* vehicle, double control_rate_hz, double budget_mass,
                                     double budget_inertia, double budget_wind_speed);

/* A valid vehicle that deserves a look (an inertia beyond the triangle inequality, ...): QUADSMC_WARNING with the
 * reason in *message; QUADSMC_OK when there is none; the refusal's code and message for an invalid one.
 */
quadsmc_result quadsmc_vehicle_check_d(const quadsmc_vehicle_d* vehicle, const char** message);

/* The design rules (docs/gain-design.md) checked on a configuration for this vehicle, rate and budget:
 * QUADSMC_WARNING with the rule it breaks in *message, QUADSMC_OK when it keeps them all, the refusal's code and
 * message for an invalid vehicle or configuration.
 */
quadsmc_result quadsmc_design_check_d(const quadsmc_vehicle_d* vehicle, const quadsmc_config_d* config,
                                      double control_rate_hz, double budget_mass, double budget_inertia,
                                      double budget_wind_speed, const char** message);

/* Builds the controller in the caller's storage for this vehicle, configuration and frame convention. A refused one
 * leaves no controller (update then gives zeros) and names the value and its range in *message.
 */
quadsmc_result quadsmc_init_d(quadsmc_controller_d* controller, const quadsmc_vehicle_d* vehicle,
                              const quadsmc_config_d* config, quadsmc_frame_convention frame_convention,
                              const char** message);

/* One control update dt seconds after the previous one. Never fails: see the status bits. */
void quadsmc_update_d(quadsmc_controller_d* controller, const quadsmc_state_d* state,
                      const quadsmc_setpoint_d* setpoint, double dt, quadsmc_output_d* output);

/* A new vehicle and configuration between two updates, the controller kept flying: integrals keep their acceleration,
 * the command filter its angles. A refused pair changes nothing; *message names the value.
 */
quadsmc_result quadsmc_retune_d(quadsmc_controller_d* controller, const quadsmc_vehicle_d* vehicle,
                                const quadsmc_config_d* config, const char** message);

/* Forgets the integrals, the command filter, the reference model and the held setpoint. */
void quadsmc_reset_d(quadsmc_controller_d* controller);

/* sizeof(quadsmc_controller_d) and its alignment in the library linked in. */
size_t quadsmc_controller_size_d(void);
size_t quadsmc_controller_alignment_d(void);

/* The baselines, behind the same storage, update, reset and status bits (docs/baselines.md). quadsmc_retune_d
 * refuses them: init again.
 */
/* The geometric controller's defaults (the comments above). */
quadsmc_result quadsmc_geometric_config_default_d(quadsmc_geometric_config_d* config);

/* Its gains designed from the vehicle, for control_rate_hz and the uncertainty budget, as quadsmc_config_design_d
 * (the same rules and refusals).
 */
quadsmc_result quadsmc_geometric_config_design_d(quadsmc_geometric_config_d* config, const quadsmc_vehicle_d* vehicle,
                                                 double control_rate_hz, double budget_mass, double budget_inertia,
                                                 double budget_wind_speed, const char** message);

/* Builds the geometric controller in the caller's storage, as quadsmc_init_d. */
quadsmc_result quadsmc_init_geometric_d(quadsmc_controller_d* controller, const quadsmc_vehicle_d* vehicle,
                                        const quadsmc_geometric_config_d* config,
                                        quadsmc_frame_convention frame_convention, const char** message);

/* The cascaded PID's defaults (the comments above). */
quadsmc_result quadsmc_pid_config_default_d(quadsmc_pid_config_d* config);

/* Its gains designed from the vehicle, as quadsmc_config_design_d. */
quadsmc_result quadsmc_pid_config_design_d(quadsmc_pid_config_d* config, const quadsmc_vehicle_d* vehicle,
                                           double control_rate_hz, double budget_mass, double budget_inertia,
                                           double budget_wind_speed, const char** message);

/* Builds the cascaded PID in the caller's storage, as quadsmc_init_d. */
quadsmc_result quadsmc_init_pid_d(quadsmc_controller_d* controller, const quadsmc_vehicle_d* vehicle,
                                  const quadsmc_pid_config_d* config, quadsmc_frame_convention frame_convention,
                                  const char** message);

/* Which controller the storage holds (QUADSMC_CONTROLLER_NONE for NULL, misaligned or uninitialised storage). */
quadsmc_controller_kind quadsmc_controller_kind_d(const quadsmc_controller_d* controller);

/* QUADSMC_ABI_VERSION of the library linked in. */
uint32_t quadsmc_abi_version(void);

#ifdef __cplusplus
}
#endif

#endif /* QUADSMC_C_QUADSMC_H */
