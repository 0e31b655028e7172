// quadsmc C API (include/quadsmc/c/quadsmc.h): plain C structs in and out of the C++ controller.
// Compile this one file with the host's C++17 compiler; it uses only the firmware-facing headers,
// allocates nothing (the controller is built in the caller's storage) and lets no exception out.
#include "quadsmc/c/quadsmc.h"

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <new>
#include <type_traits>

#include "quadsmc/firmware.hpp"

// A firmware that counts the controller's own instructions (firmware/) defines
// QUADSMC_C_PROFILE_HOOKS and the two functions, called just around the C++ update.
#ifdef QUADSMC_C_PROFILE_HOOKS
extern "C" void quadsmc_c_profile_begin(void);
extern "C" void quadsmc_c_profile_end(void);
#define QUADSMC_C_PROFILE(call) call
#else
#define QUADSMC_C_PROFILE(call)
#endif

namespace {

using namespace quadsmc;

static_assert(QUADSMC_STATUS_CONFIG_INVALID == status_config_invalid &&
                  QUADSMC_STATUS_STATE_NONFINITE == status_state_nonfinite &&
                  QUADSMC_STATUS_SETPOINT_NONFINITE == status_setpoint_nonfinite &&
                  QUADSMC_STATUS_DT_INVALID == status_dt_invalid &&
                  QUADSMC_STATUS_TILT_LIMITED == status_tilt_limited &&
                  QUADSMC_STATUS_VERTICAL_ACCEL_LIMITED == status_vertical_accel_limited &&
                  QUADSMC_STATUS_THRUST_TILT_LIMITED == status_thrust_tilt_limited &&
                  QUADSMC_STATUS_ATTITUDE_SINGULAR == status_attitude_singular &&
                  QUADSMC_STATUS_THRUST_SATURATED == status_thrust_saturated &&
                  QUADSMC_STATUS_ROLL_PITCH_SATURATED == status_roll_pitch_saturated &&
                  QUADSMC_STATUS_YAW_SATURATED == status_yaw_saturated &&
                  QUADSMC_STATUS_ROTOR_FEEDBACK_INVALID == status_rotor_feedback_invalid &&
                  QUADSMC_STATUS_INTERNAL_NONFINITE == status_internal_nonfinite &&
                  QUADSMC_STATUS_STATE_OUT_OF_RANGE == status_state_out_of_range &&
                  QUADSMC_STATUS_SETPOINT_OUT_OF_RANGE == status_setpoint_out_of_range &&
                  QUADSMC_STATUS_TRACKING_LOST == status_tracking_lost &&
                  QUADSMC_STATUS_FALLBACK_MASK == status_fallback_mask,
              "the C status bits are the C++ ones");
static_assert(QUADSMC_CONVERSION_QUATERNION_INVALID == conversion_quaternion_invalid &&
                  QUADSMC_CONVERSION_ATTITUDE_SINGULAR == conversion_attitude_singular,
              "the C conversion bits are the C++ ones");

constexpr std::uint32_t kMagic = 0x51534D43u;  // "QSMC": the storage holds an initialised controller

// What the caller's storage holds: which controller, the update's working values (so that they
// live in the caller's static memory rather than on the stack) and the controller. magic and kind
// come first, where instance_of reads them as bytes.
template <class Controller>
struct Instance {
  using Scalar = typename Controller::Scalar;
  std::uint32_t magic;
  std::uint32_t kind;  // quadsmc_controller_kind
  FrameConvention convention;
  EstimatorState<Scalar> estimate;
  ConvertedState<Scalar> converted;
  Setpoint<Scalar> setpoint;
  ControlOutput<Scalar> output;
  Vector4<Scalar> measured;
  Controller controller;

  template <class Config>
  Instance(std::uint32_t kind_of_controller, FrameConvention frames, const VehicleParams<Scalar>& v, const Config& c)
      : magic(0),
        kind(kind_of_controller),
        convention(frames),
        estimate(),
        converted(),
        setpoint(),
        output(),
        measured(Vector4<Scalar>::Zero()),
        controller(v, c) {}
};

// The kind of each controller.
template <class Controller>
struct KindOf;
template <class Scalar>
struct KindOf<SlidingModeController<Scalar>> {
  static constexpr std::uint32_t value = QUADSMC_CONTROLLER_SLIDING_MODE;
};
template <class Scalar>
struct KindOf<GeometricController<Scalar>> {
  static constexpr std::uint32_t value = QUADSMC_CONTROLLER_GEOMETRIC;
};
template <class Scalar>
struct KindOf<PidController<Scalar>> {
  static constexpr std::uint32_t value = QUADSMC_CONTROLLER_PID;
};

// The controllers this build holds (QUADSMC_C_CONTROLLERS, quadsmc.h): bit k - 1 for kind k. A
// firmware that flies one controller leaves the others' code out of its image.
#ifndef QUADSMC_C_CONTROLLERS
#define QUADSMC_C_CONTROLLERS 7u
#endif
static_assert((QUADSMC_C_CONTROLLERS) > 0u && (QUADSMC_C_CONTROLLERS) <= 7u,
              "QUADSMC_C_CONTROLLERS: a non-empty set of 1 (sliding mode), 2 (geometric) and 4 (PID)");
template <class Controller>
constexpr bool built_in() {
  return ((unsigned(QUADSMC_C_CONTROLLERS) >> (KindOf<Controller>::value - 1u)) & 1u) != 0u;
}

// The C types of one scalar.
template <class Scalar>
struct CTypes;
template <>
struct CTypes<float> {
  using Vehicle = quadsmc_vehicle_f;
  using Config = quadsmc_config_f;
  using State = quadsmc_state_f;
  using SetpointC = quadsmc_setpoint_f;
  using Output = quadsmc_output_f;
  using Storage = quadsmc_controller_f;
  using Limits = quadsmc_limits_f;
  using GeometricConfigC = quadsmc_geometric_config_f;
  using PidConfigC = quadsmc_pid_config_f;
};
template <>
struct CTypes<double> {
  using Vehicle = quadsmc_vehicle_d;
  using Config = quadsmc_config_d;
  using State = quadsmc_state_d;
  using SetpointC = quadsmc_setpoint_d;
  using Output = quadsmc_output_d;
  using Storage = quadsmc_controller_d;
  using Limits = quadsmc_limits_d;
  using GeometricConfigC = quadsmc_geometric_config_d;
  using PidConfigC = quadsmc_pid_config_d;
};
// Every controller fits the storage, and its header is where instance_of reads it.
template <class Controller>
constexpr bool fits() {
  using Storage = typename CTypes<typename Controller::Scalar>::Storage;
  return sizeof(Instance<Controller>) <= sizeof(Storage) && alignof(Instance<Controller>) <= alignof(Storage) &&
         std::is_standard_layout<Instance<Controller>>::value && offsetof(Instance<Controller>, magic) == 0 &&
         offsetof(Instance<Controller>, kind) == sizeof(std::uint32_t);
}
static_assert(fits<SlidingModeController<float>>() && fits<GeometricController<float>>() &&
                  fits<PidController<float>>(),
              "QUADSMC_CONTROLLER_F_SIZE is too small for this build: raise it in quadsmc.h");
static_assert(fits<SlidingModeController<double>>() && fits<GeometricController<double>>() &&
                  fits<PidController<double>>(),
              "QUADSMC_CONTROLLER_D_SIZE is too small for this build: raise it in quadsmc.h");

template <class Scalar, std::size_t N>
Eigen::Matrix<Scalar, int(N), 1> vector_of(const Scalar (&a)[N]) {
  Eigen::Matrix<Scalar, int(N), 1> v;
  for (std::size_t i = 0; i < N; ++i) v[Eigen::Index(i)] = a[i];
  return v;
}
template <class Scalar, std::size_t N>
void copy_to(Scalar (&a)[N], const Eigen::Matrix<Scalar, int(N), 1>& v) {
  for (std::size_t i = 0; i < N; ++i) a[i] = v[Eigen::Index(i)];
}

// ---- enumerations: C ints to C++ enums, refusing unknown values ----

template <class Enum>
bool enum_of(int value, int count, Enum& out) {
  if (value < 0 || value >= count) return false;
  out = static_cast<Enum>(value);
  return true;
}
bool rotor_model_of(int v, RotorModel& out) {  // the C numbering is the C++ enum's
  return enum_of(v, 3, out);
}
quadsmc_rotor_model c_rotor_model(RotorModel m) { return static_cast<quadsmc_rotor_model>(m); }
static_assert(static_cast<int>(RotorModel::ideal) == QUADSMC_ROTOR_IDEAL &&
                  static_cast<int>(RotorModel::dc_motor) == QUADSMC_ROTOR_DC_MOTOR &&
                  static_cast<int>(RotorModel::first_order) == QUADSMC_ROTOR_FIRST_ORDER &&
                  static_cast<int>(AirframeLayout::plus) == QUADSMC_AIRFRAME_PLUS &&
                  static_cast<int>(AirframeLayout::x) == QUADSMC_AIRFRAME_X &&
                  static_cast<int>(AirframeLayout::custom) == QUADSMC_AIRFRAME_CUSTOM &&
                  static_cast<int>(AirframeLayout::px4_quad_x) == QUADSMC_AIRFRAME_PX4_QUAD_X &&
                  static_cast<int>(AirframeLayout::betaflight_quad_x) == QUADSMC_AIRFRAME_BETAFLIGHT_QUAD_X &&
                  static_cast<int>(SwitchingFunction::sign) == QUADSMC_SWITCHING_SIGN &&
                  static_cast<int>(SwitchingFunction::saturation) == QUADSMC_SWITCHING_SATURATION &&
                  static_cast<int>(SwitchingFunction::tanh) == QUADSMC_SWITCHING_TANH &&
                  static_cast<int>(AttitudeExtraction::paper_model) == QUADSMC_EXTRACTION_PAPER_MODEL &&
                  static_cast<int>(AttitudeExtraction::rigid_body) == QUADSMC_EXTRACTION_RIGID_BODY &&
                  static_cast<int>(DesiredAngleDerivatives::zero) == QUADSMC_ANGLE_DERIVATIVES_ZERO &&
                  static_cast<int>(DesiredAngleDerivatives::command_filter) == QUADSMC_ANGLE_DERIVATIVES_COMMAND_FILTER,
              "the C enumeration values are the C++ ones");

// ---- vehicle ----

template <class Scalar>
void to_c(const VehicleParams<Scalar>& v, typename CTypes<Scalar>::Vehicle& c) {
  c.mass = v.mass;
  c.arm_length = v.arm_length;
  c.gravity = v.gravity;
  copy_to(c.inertia, v.inertia);
  copy_to(c.rotational_friction, v.rotational_friction);
  copy_to(c.translational_drag, v.translational_drag);
  const RotorParams<Scalar>& r = v.rotor;
  c.rotor = {r.thrust_coeff, r.drag_coeff,    r.rotor_inertia, r.motor_gain,           r.friction_const,
             r.friction_lin, r.friction_quad, r.voltage_max,   c_rotor_model(r.model), r.time_constant,
             r.speed_min,    r.speed_max,     r.thrust_curve,  r.rotor_drag_coeff,     r.inflow_coeff};
  c.airframe.layout = static_cast<quadsmc_airframe_layout>(v.airframe.layout);
  copy_to(c.airframe.rotor_x, v.airframe.rotor_x);
  copy_to(c.airframe.rotor_y, v.airframe.rotor_y);
  copy_to(c.airframe.spin, v.airframe.spin);
  copy_to(c.airframe.thrust_scale, v.airframe.thrust_scale);
  copy_to(c.airframe.drag_scale, v.airframe.drag_scale);
  c.airframe.rotor_height = v.airframe.rotor_height;
}

template <class Scalar>
bool from_c(const typename CTypes<Scalar>::Vehicle& c, VehicleParams<Scalar>& v) {
  v.mass = c.mass;
  v.arm_length = c.arm_length;
  v.gravity = c.gravity;
  v.inertia = vector_of(c.inertia);
  v.rotational_friction = vector_of(c.rotational_friction);
  v.translational_drag = vector_of(c.translational_drag);
  RotorParams<Scalar>& r = v.rotor;
  r.thrust_coeff = c.rotor.thrust_coeff;
  r.drag_coeff = c.rotor.drag_coeff;
  r.rotor_inertia = c.rotor.rotor_inertia;
  r.motor_gain = c.rotor.motor_gain;
  r.friction_const = c.rotor.friction_const;
  r.friction_lin = c.rotor.friction_lin;
  r.friction_quad = c.rotor.friction_quad;
  r.voltage_max = c.rotor.voltage_max;
  r.time_constant = c.rotor.time_constant;
  r.speed_min = c.rotor.speed_min;
  r.speed_max = c.rotor.speed_max;
  r.thrust_curve = c.rotor.thrust_curve;
  r.rotor_drag_coeff = c.rotor.rotor_drag_coeff;
  r.inflow_coeff = c.rotor.inflow_coeff;
  v.airframe.rotor_x = vector_of(c.airframe.rotor_x);
  v.airframe.rotor_y = vector_of(c.airframe.rotor_y);
  v.airframe.spin = vector_of(c.airframe.spin);
  v.airframe.thrust_scale = vector_of(c.airframe.thrust_scale);
  v.airframe.drag_scale = vector_of(c.airframe.drag_scale);
  v.airframe.rotor_height = c.airframe.rotor_height;
  return rotor_model_of(static_cast<int>(c.rotor.model), r.model) &&
         enum_of(static_cast<int>(c.airframe.layout), airframe_layout_count, v.airframe.layout);
}

// ---- configuration ----

template <class Scalar>
void to_c(const SmcConfig<Scalar>& s, typename CTypes<Scalar>::Config& c) {
  const SmcGains<Scalar>& g = s.gains;
  copy_to(c.lambda, g.lambda);
  copy_to(c.k, g.k);
  copy_to(c.boundary_layer, g.boundary_layer);
  copy_to(c.integral_gain, g.integral_gain);
  c.switching = static_cast<quadsmc_switching>(g.switching);
  c.algorithm = static_cast<quadsmc_algorithm>(g.algorithm);
  copy_to(c.twisting_root_gain, g.twisting_root_gain);
  copy_to(c.twisting_sign_gain, g.twisting_sign_gain);
  c.command_filter_frequency = g.command_filter_frequency;
  c.rotor_speed_gain = g.rotor_speed_gain;
  const SmcLimits<Scalar>& l = s.limits;
  c.max_tilt = l.max_tilt;
  c.min_vertical_accel = l.min_vertical_accel;
  c.min_thrust_cosine = l.min_thrust_cosine;
  c.max_dt = l.max_dt;
  c.max_integral_accel = l.max_integral_accel;
  c.max_tracking_error = l.max_tracking_error;
  c.max_tracking_tilt = l.max_tracking_tilt;
  c.max_position = l.max_position;
  c.max_speed = l.max_speed;
  c.max_angle = l.max_angle;
  c.max_rate = l.max_rate;
  c.extraction = static_cast<quadsmc_extraction>(s.extraction);
  c.angle_derivatives = static_cast<quadsmc_angle_derivatives>(s.angle_derivatives);
  c.rotor_drag_feedforward = s.rotor_drag_feedforward;
  c.command_filter_lead = s.command_filter_lead;
  c.integral_thrust_scaling = s.integral_thrust_scaling;
  c.reference_bandwidth = s.reference_model.bandwidth;
  c.reference_max_accel = s.reference_model.max_accel;
  c.reference_max_speed = s.reference_model.max_speed;
  c.reference_lead_time = s.reference_model.lead_time;
  c.drag_adaptation_gain = s.drag_adaptation_gain;
  c.max_drag_adaptation = s.max_drag_adaptation;
}

template <class Scalar>
bool from_c(const typename CTypes<Scalar>::Config& c, SmcConfig<Scalar>& s) {
  SmcGains<Scalar>& g = s.gains;
  g.lambda = vector_of(c.lambda);
  g.k = vector_of(c.k);
  g.boundary_layer = vector_of(c.boundary_layer);
  g.integral_gain = vector_of(c.integral_gain);
  g.twisting_root_gain = vector_of(c.twisting_root_gain);
  g.twisting_sign_gain = vector_of(c.twisting_sign_gain);
  g.command_filter_frequency = c.command_filter_frequency;
  g.rotor_speed_gain = c.rotor_speed_gain;
  SmcLimits<Scalar>& l = s.limits;
  l.max_tilt = c.max_tilt;
  l.min_vertical_accel = c.min_vertical_accel;
  l.min_thrust_cosine = c.min_thrust_cosine;
  l.max_dt = c.max_dt;
  l.max_integral_accel = c.max_integral_accel;
  l.max_tracking_error = c.max_tracking_error;
  l.max_tracking_tilt = c.max_tracking_tilt;
  l.max_position = c.max_position;
  l.max_speed = c.max_speed;
  l.max_angle = c.max_angle;
  l.max_rate = c.max_rate;
  s.rotor_drag_feedforward = c.rotor_drag_feedforward;
  s.command_filter_lead = c.command_filter_lead;
  s.integral_thrust_scaling = c.integral_thrust_scaling;
  s.reference_model.bandwidth = c.reference_bandwidth;
  s.reference_model.max_accel = c.reference_max_accel;
  s.reference_model.max_speed = c.reference_max_speed;
  s.reference_model.lead_time = c.reference_lead_time;
  s.drag_adaptation_gain = c.drag_adaptation_gain;
  s.max_drag_adaptation = c.max_drag_adaptation;
  return enum_of(static_cast<int>(c.switching), 3, g.switching) &&
         enum_of(static_cast<int>(c.algorithm), 2, g.algorithm) &&
         enum_of(static_cast<int>(c.extraction), 2, s.extraction) &&
         enum_of(static_cast<int>(c.angle_derivatives), 2, s.angle_derivatives);
}

// ---- the baselines' configurations ----

template <class Scalar>
void to_c(const SmcLimits<Scalar>& l, typename CTypes<Scalar>::Limits& c) {
  c = {l.max_tilt,  l.min_vertical_accel, l.max_dt,  l.max_tracking_error, l.max_tracking_tilt, l.max_position,
       l.max_speed, l.max_angle,          l.max_rate};
}
// min_thrust_cosine and max_integral_accel, which the baselines do not use, stay at their defaults.
template <class Scalar>
void from_c(const typename CTypes<Scalar>::Limits& c, SmcLimits<Scalar>& l) {
  l.max_tilt = c.max_tilt;
  l.min_vertical_accel = c.min_vertical_accel;
  l.max_dt = c.max_dt;
  l.max_tracking_error = c.max_tracking_error;
  l.max_tracking_tilt = c.max_tracking_tilt;
  l.max_position = c.max_position;
  l.max_speed = c.max_speed;
  l.max_angle = c.max_angle;
  l.max_rate = c.max_rate;
}

template <class Scalar>
void to_c(const GeometricConfig<Scalar>& s, typename CTypes<Scalar>::GeometricConfigC& c) {
  const GeometricGains<Scalar>& g = s.gains;
  copy_to(c.position_gain, g.position);
  copy_to(c.velocity_gain, g.velocity);
  copy_to(c.attitude_gain, g.attitude);
  copy_to(c.rate_gain, g.rate);
  c.rotor_speed_gain = g.rotor_speed_gain;
  c.jerk_feedforward = s.jerk_feedforward;
  to_c(s.limits, c.limits);
}
template <class Scalar>
bool from_c(const typename CTypes<Scalar>::GeometricConfigC& c, GeometricConfig<Scalar>& s) {
  GeometricGains<Scalar>& g = s.gains;
  g.position = vector_of(c.position_gain);
  g.velocity = vector_of(c.velocity_gain);
  g.attitude = vector_of(c.attitude_gain);
  g.rate = vector_of(c.rate_gain);
  g.rotor_speed_gain = c.rotor_speed_gain;
  s.jerk_feedforward = c.jerk_feedforward;
  from_c<Scalar>(c.limits, s.limits);
  return true;  // no enumerations
}

template <class Scalar>
void to_c(const PidConfig<Scalar>& s, typename CTypes<Scalar>::PidConfigC& c) {
  const PidGains<Scalar>& g = s.gains;
  copy_to(c.position_p, g.position_p);
  copy_to(c.velocity_p, g.velocity_p);
  copy_to(c.velocity_i, g.velocity_i);
  copy_to(c.attitude_p, g.attitude_p);
  copy_to(c.attitude_i, g.attitude_i);
  copy_to(c.rate_p, g.rate_p);
  copy_to(c.rate_i, g.rate_i);
  copy_to(c.rate_d, g.rate_d);
  c.max_speed_offset = g.max_speed_offset;
  c.max_velocity_integral = g.max_velocity_integral;
  c.max_attitude_integral = g.max_attitude_integral;
  c.max_rate_integral = g.max_rate_integral;
  c.rotor_speed_gain = g.rotor_speed_gain;
  to_c(s.limits, c.limits);
}
template <class Scalar>
bool from_c(const typename CTypes<Scalar>::PidConfigC& c, PidConfig<Scalar>& s) {
  PidGains<Scalar>& g = s.gains;
  g.position_p = vector_of(c.position_p);
  g.velocity_p = vector_of(c.velocity_p);
  g.velocity_i = vector_of(c.velocity_i);
  g.attitude_p = vector_of(c.attitude_p);
  g.attitude_i = vector_of(c.attitude_i);
  g.rate_p = vector_of(c.rate_p);
  g.rate_i = vector_of(c.rate_i);
  g.rate_d = vector_of(c.rate_d);
  g.max_speed_offset = c.max_speed_offset;
  g.max_velocity_integral = c.max_velocity_integral;
  g.max_attitude_integral = c.max_attitude_integral;
  g.max_rate_integral = c.max_rate_integral;
  g.rotor_speed_gain = c.rotor_speed_gain;
  from_c<Scalar>(c.limits, s.limits);
  return true;  // no enumerations
}

// The C configuration type of each controller.
template <class Controller>
struct CConfigOf;
template <class Scalar>
struct CConfigOf<SlidingModeController<Scalar>> {
  using C = typename CTypes<Scalar>::Config;
  using Cpp = SmcConfig<Scalar>;
};
template <class Scalar>
struct CConfigOf<GeometricController<Scalar>> {
  using C = typename CTypes<Scalar>::GeometricConfigC;
  using Cpp = GeometricConfig<Scalar>;
};
template <class Scalar>
struct CConfigOf<PidController<Scalar>> {
  using C = typename CTypes<Scalar>::PidConfigC;
  using Cpp = PidConfig<Scalar>;
};

template <class Scalar>
int vehicle_preset(typename CTypes<Scalar>::Vehicle* out, int preset) {
  if (out == nullptr) return QUADSMC_ERROR_NULL;
  switch (preset) {
    case QUADSMC_PRESET_PAPER: to_c(presets::paper<Scalar>(), *out); return QUADSMC_OK;
    case QUADSMC_PRESET_CRAZYFLIE: to_c(presets::crazyflie<Scalar>(), *out); return QUADSMC_OK;
    case QUADSMC_PRESET_HUMMINGBIRD: to_c(presets::hummingbird<Scalar>(), *out); return QUADSMC_OK;
    default: return QUADSMC_ERROR_ARGUMENT;
  }
}

template <class Scalar>
int config_preset(typename CTypes<Scalar>::Config* out, int preset, Scalar control_rate) {
  if (out == nullptr) return QUADSMC_ERROR_NULL;
  if (!ranges::control_rate.contains(control_rate)) return QUADSMC_ERROR_ARGUMENT;
  switch (preset) {
    // the paper's gains with the rigid-body tilt: a physical vehicle's
    case QUADSMC_PRESET_PAPER:
      to_c(presets::paper_config<Scalar>(AttitudeExtraction::rigid_body), *out);
      return QUADSMC_OK;
    case QUADSMC_PRESET_CRAZYFLIE: to_c(presets::crazyflie_config<Scalar>(control_rate), *out); return QUADSMC_OK;
    case QUADSMC_PRESET_HUMMINGBIRD: to_c(presets::hummingbird_config<Scalar>(control_rate), *out); return QUADSMC_OK;
    default: return QUADSMC_ERROR_ARGUMENT;
  }
}

// A failed call's code, with `why` in *message when the caller gave one; a successful call
// leaves *message as it was.
int failed(int code, const char* why, const char** message) {
  if (message != nullptr) *message = why;
  return code;
}

constexpr const char* kVehicleEnums =
    "vehicle.rotor.model or vehicle.airframe.layout is not a QUADSMC_ROTOR_* or QUADSMC_AIRFRAME_* value";

// The vehicle and design spec of a config_design call, both checked: QUADSMC_OK or the code, with
// what is wrong in *message.
template <class Scalar>
int design_inputs(const typename CTypes<Scalar>::Vehicle& vehicle, Scalar control_rate, Scalar budget_mass,
                  Scalar budget_inertia, Scalar budget_wind, VehicleParams<Scalar>& v, DesignSpec<Scalar>& spec,
                  const char** message) {
  if (!from_c<Scalar>(vehicle, v)) return failed(QUADSMC_ERROR_ARGUMENT, kVehicleEnums, message);
  if (const char* e = validate(v)) return failed(QUADSMC_ERROR_VEHICLE, e, message);
  spec.control_rate = control_rate;
  spec.budget = {budget_mass, budget_inertia, budget_wind};
  if (const char* e = validate(spec)) return failed(QUADSMC_ERROR_ARGUMENT, e, message);
  if (const char* e = design_problem(v, spec)) return failed(QUADSMC_ERROR_CONFIG, e, message);
  return QUADSMC_OK;
}

template <class Scalar>
int config_design(typename CTypes<Scalar>::Config* out, const typename CTypes<Scalar>::Vehicle* vehicle,
                  Scalar control_rate, Scalar budget_mass, Scalar budget_inertia, Scalar budget_wind, int algorithm,
                  const char** message) {
  if (out == nullptr || vehicle == nullptr) {
    return failed(QUADSMC_ERROR_NULL, "quadsmc_config_design: config or vehicle is NULL", message);
  }
  DesignSpec<Scalar> spec;
  if (!enum_of(algorithm, 2, spec.algorithm)) {
    return failed(QUADSMC_ERROR_ARGUMENT, "quadsmc_config_design_law: algorithm is not a QUADSMC_ALGORITHM_* value",
                  message);
  }
  VehicleParams<Scalar> v;
  const int code = design_inputs(*vehicle, control_rate, budget_mass, budget_inertia, budget_wind, v, spec, message);
  if (code != QUADSMC_OK) return code;
  to_c(design_config(v, spec), *out);
  return QUADSMC_OK;
}

// A baseline's design (design_geometric or design_pid), with the sliding-mode design's rules.
template <class Scalar, class CConfig, class Design>
int baseline_design(CConfig* out, const typename CTypes<Scalar>::Vehicle* vehicle, Scalar control_rate,
                    Scalar budget_mass, Scalar budget_inertia, Scalar budget_wind, const char** message,
                    Design design) {
  if (out == nullptr || vehicle == nullptr) {
    return failed(QUADSMC_ERROR_NULL, "quadsmc_*_config_design: config or vehicle is NULL", message);
  }
  VehicleParams<Scalar> v;
  DesignSpec<Scalar> spec;
  const int code = design_inputs(*vehicle, control_rate, budget_mass, budget_inertia, budget_wind, v, spec, message);
  if (code != QUADSMC_OK) return code;
  to_c(design(v, spec), *out);
  return QUADSMC_OK;
}

template <class Scalar>
int geometric_config_design(typename CTypes<Scalar>::GeometricConfigC* out,
                            const typename CTypes<Scalar>::Vehicle* vehicle, Scalar control_rate, Scalar budget_mass,
                            Scalar budget_inertia, Scalar budget_wind, const char** message) {
  return baseline_design<Scalar>(out, vehicle, control_rate, budget_mass, budget_inertia, budget_wind, message,
                                 design_geometric<Scalar>);
}

template <class Scalar>
int pid_config_design(typename CTypes<Scalar>::PidConfigC* out, const typename CTypes<Scalar>::Vehicle* vehicle,
                      Scalar control_rate, Scalar budget_mass, Scalar budget_inertia, Scalar budget_wind,
                      const char** message) {
  return baseline_design<Scalar>(out, vehicle, control_rate, budget_mass, budget_inertia, budget_wind, message,
                                 design_pid<Scalar>);
}

// A baseline's defaults: the C++ ones.
template <class CppConfig, class CConfig>
int baseline_default(CConfig* out) {
  if (out == nullptr) return QUADSMC_ERROR_NULL;
  to_c(CppConfig{}, *out);
  return QUADSMC_OK;
}

template <class Scalar>
const char* design_problem_of(const typename CTypes<Scalar>::Vehicle* vehicle, Scalar control_rate, Scalar budget_mass,
                              Scalar budget_inertia, Scalar budget_wind) {
  if (vehicle == nullptr) return "quadsmc_design_problem: vehicle is NULL";
  VehicleParams<Scalar> v;
  if (!from_c<Scalar>(*vehicle, v)) return kVehicleEnums;
  DesignSpec<Scalar> spec;
  spec.control_rate = control_rate;
  spec.budget = {budget_mass, budget_inertia, budget_wind};
  return design_problem(v, spec);
}

// The C++ output in the C struct, torques in the host's body frame (body_vector_to).
template <class Scalar>
void write_output(const ControlOutput<Scalar>& out, FrameConvention frames, std::uint32_t conversion_status,
                  typename CTypes<Scalar>::Output& output) {
  output.thrust = out.thrust;
  copy_to(output.torque, body_vector_to(frames, out.torque));
  output.thrust_request = out.thrust_request;
  copy_to(output.torque_request, body_vector_to(frames, out.torque_request));
  copy_to(output.rotor_speed, out.rotor_speed);
  copy_to(output.voltage, out.voltage);
  copy_to(output.motor_command, out.motor_command);
  copy_to(output.surface, out.surface);
  output.status = out.status;
  output.conversion_status = conversion_status;
}

// Whether the caller's storage is where an instance can live: not NULL, and at its type's
// alignment (storage placed by hand in a byte buffer may not be; Eigen's aligned loads would fault).
template <class Scalar>
bool usable(const typename CTypes<Scalar>::Storage* storage) {
  using Storage = typename CTypes<Scalar>::Storage;
  return storage != nullptr && reinterpret_cast<std::uintptr_t>(storage) % alignof(Storage) == 0;
}

// Which controller the storage holds, QUADSMC_CONTROLLER_NONE when none (read as bytes: the
// storage may hold no instance yet).
template <class Scalar>
std::uint32_t kind_in(const typename CTypes<Scalar>::Storage* storage) {
  if (!usable<Scalar>(storage)) return QUADSMC_CONTROLLER_NONE;
  std::uint32_t header[2];
  std::memcpy(header, storage->storage.bytes, sizeof header);
  return header[0] == kMagic ? header[1] : std::uint32_t(QUADSMC_CONTROLLER_NONE);
}

template <class Controller>
Instance<Controller>* instance_of(typename CTypes<typename Controller::Scalar>::Storage* storage) {
  using Scalar = typename Controller::Scalar;
  if (kind_in<Scalar>(storage) != KindOf<Controller>::value) return nullptr;
  return std::launder(reinterpret_cast<Instance<Controller>*>(storage->storage.bytes));
}

// The C vehicle and configuration as C++ ones, both validated: QUADSMC_OK, or the code with
// what is wrong in `why`.
template <class Scalar, class CConfig, class CppConfig>
int checked_from_c(const typename CTypes<Scalar>::Vehicle& vehicle, const CConfig& config, VehicleParams<Scalar>& v,
                   CppConfig& c, const char*& why) {
  if (!from_c<Scalar>(vehicle, v)) {
    why = kVehicleEnums;
    return QUADSMC_ERROR_ARGUMENT;
  }
  if (!from_c<Scalar>(config, c)) {
    why = "config.switching, algorithm, extraction or angle_derivatives is not a QUADSMC_* value";
    return QUADSMC_ERROR_ARGUMENT;
  }
  if (const char* e = validate(v)) {
    why = e;
    return QUADSMC_ERROR_VEHICLE;
  }
  if (const char* e = validate(c)) {
    why = e;
    return QUADSMC_ERROR_CONFIG;
  }
  return QUADSMC_OK;
}

// Builds the controller in the caller's storage: its arguments checked, a controller this build
// leaves out refused, the instance constructed only once everything is valid.
template <class Controller>
int init(typename CTypes<typename Controller::Scalar>::Storage* storage,
         const typename CTypes<typename Controller::Scalar>::Vehicle* vehicle,
         const typename CConfigOf<Controller>::C* config, int convention, const char** message) {
  using Scalar = typename Controller::Scalar;
  if (storage == nullptr || vehicle == nullptr || config == nullptr) {
    return failed(QUADSMC_ERROR_NULL, "quadsmc_init: a pointer argument is NULL", message);
  }
  if (!usable<Scalar>(storage)) {
    return failed(QUADSMC_ERROR_ALIGNMENT,
                  "quadsmc_init: the controller storage is not at quadsmc_controller_alignment_S() (an address "
                  "placed by hand?): nothing was written",
                  message);
  }
  // a failed init leaves update's safe zeros
  const std::uint32_t no_instance = 0;
  std::memcpy(storage->storage.bytes, &no_instance, sizeof no_instance);
  if constexpr (!built_in<Controller>()) {
    (void)convention;
    return failed(QUADSMC_ERROR_ARGUMENT,
                  "quadsmc_init: this build of the C API leaves that controller out (QUADSMC_C_CONTROLLERS)", message);
  } else {
    FrameConvention frames;
    if (!enum_of(convention, 2, frames)) {
      return failed(QUADSMC_ERROR_ARGUMENT, "frame_convention must be QUADSMC_FRAME_ENU_FLU or QUADSMC_FRAME_NED_FRD",
                    message);
    }
    VehicleParams<Scalar> v;
    typename CConfigOf<Controller>::Cpp c;
    const char* why = nullptr;
    if (const int code = checked_from_c(*vehicle, *config, v, c, why)) return failed(code, why, message);
    Instance<Controller>* instance = ::new (static_cast<void*>(storage->storage.bytes))
        Instance<Controller>(KindOf<Controller>::value, frames, v, c);
    instance->magic = kMagic;
    return QUADSMC_OK;
  }
}

// One update of the controller in `instance`: the C structs to the C++ state and setpoint in
// quadsmc's frames, the update, and back.
template <class Controller>
void update_instance(Instance<Controller>& instance, const typename CTypes<typename Controller::Scalar>::State& state,
                     const typename CTypes<typename Controller::Scalar>::SetpointC& setpoint,
                     typename Controller::Scalar dt, typename CTypes<typename Controller::Scalar>::Output& output) {
  using Scalar = typename Controller::Scalar;
  const FrameConvention frames = instance.convention;
  EstimatorState<Scalar>& estimate = instance.estimate;
  estimate.position_W = vector_of(state.position);
  estimate.velocity_W = vector_of(state.velocity);
  estimate.q_WB = {state.quaternion[0], state.quaternion[1], state.quaternion[2], state.quaternion[3]};
  estimate.rate_B = vector_of(state.body_rate);
  from_estimator(estimate, frames, instance.converted);
  Setpoint<Scalar>& sp = instance.setpoint;
  sp.position = vector_of(setpoint.position);
  sp.velocity = vector_of(setpoint.velocity);
  sp.acceleration = vector_of(setpoint.acceleration);
  sp.yaw = setpoint.yaw;
  sp.yaw_rate = setpoint.yaw_rate;
  sp.yaw_accel = setpoint.yaw_accel;
  setpoint_from_host(sp, frames);  // NED world to ENU, yaw from north to from east
  const bool measured = state.rotor_speed_valid;
  if (measured) instance.measured = vector_of(state.rotor_speed);
  ControlOutput<Scalar>& out = instance.output;
  QUADSMC_C_PROFILE(quadsmc_c_profile_begin());
  instance.controller.update(out, instance.converted.state, sp, dt, measured ? &instance.measured : nullptr);
  QUADSMC_C_PROFILE(quadsmc_c_profile_end());
  write_output(out, frames, instance.converted.status, output);
}

// Updates the controller in the storage when it is of this kind (and this build holds it).
template <class Controller>
bool update_if(std::uint32_t kind, typename CTypes<typename Controller::Scalar>::Storage* storage,
               const typename CTypes<typename Controller::Scalar>::State& state,
               const typename CTypes<typename Controller::Scalar>::SetpointC& setpoint, typename Controller::Scalar dt,
               typename CTypes<typename Controller::Scalar>::Output& output) {
  if constexpr (built_in<Controller>()) {
    if (kind == KindOf<Controller>::value) {
      update_instance(*std::launder(reinterpret_cast<Instance<Controller>*>(storage->storage.bytes)), state, setpoint,
                      dt, output);
      return true;
    }
  }
  return false;
}

template <class Scalar>
void update(typename CTypes<Scalar>::Storage* storage, const typename CTypes<Scalar>::State* state,
            const typename CTypes<Scalar>::SetpointC* setpoint, Scalar dt, typename CTypes<Scalar>::Output* output) {
  if (output == nullptr) return;
  if (!usable<Scalar>(storage) || state == nullptr || setpoint == nullptr) {  // nothing to read: motors off
    std::memset(output, 0, sizeof *output);
    output->status = QUADSMC_STATUS_ARGUMENT_INVALID;
    return;
  }
  const std::uint32_t kind = kind_in<Scalar>(storage);
  if (!(update_if<SlidingModeController<Scalar>>(kind, storage, *state, *setpoint, dt, *output) ||
        update_if<GeometricController<Scalar>>(kind, storage, *state, *setpoint, dt, *output) ||
        update_if<PidController<Scalar>>(kind, storage, *state, *setpoint, dt, *output))) {
    std::memset(output, 0, sizeof *output);  // not initialised, or its init refused: motors off
    output->status = status_config_invalid;
  }
}

// A new vehicle and configuration for an initialised sliding-mode controller, kept flying: what it
// has built up goes on (SlidingModeController::retune). A refused pair changes nothing.
template <class Scalar>
int retune_built_in(typename CTypes<Scalar>::Storage* storage, const typename CTypes<Scalar>::Vehicle* vehicle,
                    const typename CTypes<Scalar>::Config* config, const char** message);

template <class Scalar>
int retune(typename CTypes<Scalar>::Storage* storage, const typename CTypes<Scalar>::Vehicle* vehicle,
           const typename CTypes<Scalar>::Config* config, const char** message) {
  if (storage == nullptr || vehicle == nullptr || config == nullptr) {
    return failed(QUADSMC_ERROR_NULL, "quadsmc_retune: a pointer argument is NULL", message);
  }
  if (!usable<Scalar>(storage)) {
    return failed(QUADSMC_ERROR_ALIGNMENT,
                  "quadsmc_retune: the controller storage is not at quadsmc_controller_alignment_S()", message);
  }
  if constexpr (!built_in<SlidingModeController<Scalar>>()) {
    (void)vehicle;
    (void)config;
    return failed(QUADSMC_ERROR_ARGUMENT,
                  "quadsmc_retune: this build of the C API leaves the sliding-mode controller out "
                  "(QUADSMC_C_CONTROLLERS)",
                  message);
  } else {
    return retune_built_in<Scalar>(storage, vehicle, config, message);
  }
}

template <class Scalar>
int retune_built_in(typename CTypes<Scalar>::Storage* storage, const typename CTypes<Scalar>::Vehicle* vehicle,
                    const typename CTypes<Scalar>::Config* config, const char** message) {
  Instance<SlidingModeController<Scalar>>* instance = instance_of<SlidingModeController<Scalar>>(storage);
  if (instance == nullptr) {
    return failed(QUADSMC_ERROR_ARGUMENT,
                  kind_in<Scalar>(storage) == QUADSMC_CONTROLLER_NONE
                      ? "quadsmc_retune: the controller was not initialised by a successful quadsmc_init"
                      : "quadsmc_retune: the storage holds a geometric or PID controller, which retune does not "
                        "take: init it again",
                  message);
  }
  VehicleParams<Scalar> v;
  SmcConfig<Scalar> c;
  const char* why = nullptr;
  if (const int code = checked_from_c(*vehicle, *config, v, c, why)) return failed(code, why, message);
  instance->controller.retune(v, c);  // validated above: taken
  return QUADSMC_OK;
}

template <class Controller>
void reset_if(typename CTypes<typename Controller::Scalar>::Storage* storage) {
  if constexpr (built_in<Controller>()) {
    if (Instance<Controller>* instance = instance_of<Controller>(storage)) instance->controller.reset();
  }
}

template <class Scalar>
void reset(typename CTypes<Scalar>::Storage* storage) {
  reset_if<SlidingModeController<Scalar>>(storage);
  reset_if<GeometricController<Scalar>>(storage);
  reset_if<PidController<Scalar>>(storage);
}

// ---- defaults and checks ----

template <class Scalar>
int vehicle_default(typename CTypes<Scalar>::Vehicle* out) {
  if (out == nullptr) return QUADSMC_ERROR_NULL;
  VehicleParams<Scalar> v{};  // the physical values 0 (Eigen's members are set: value-initialising leaves them)
  v.inertia.setZero();
  v.rotational_friction.setZero();
  v.translational_drag.setZero();
  to_c(v, *out);
  return QUADSMC_OK;
}

template <class Scalar>
int config_default(typename CTypes<Scalar>::Config* out) {
  if (out == nullptr) return QUADSMC_ERROR_NULL;
  SmcConfig<Scalar> c{};  // no gains: the C++ defaults of the rest
  c.gains.lambda.setZero();
  c.gains.k.setZero();
  c.gains.boundary_layer.setZero();
  to_c(c, *out);
  return QUADSMC_OK;
}

template <class Scalar>
int vehicle_check(const typename CTypes<Scalar>::Vehicle* vehicle, const char** message) {
  if (vehicle == nullptr) return failed(QUADSMC_ERROR_NULL, "quadsmc_vehicle_check: vehicle is NULL", message);
  VehicleParams<Scalar> v;
  if (!from_c<Scalar>(*vehicle, v)) return failed(QUADSMC_ERROR_ARGUMENT, kVehicleEnums, message);
  if (const char* e = validate(v)) return failed(QUADSMC_ERROR_VEHICLE, e, message);
  if (const char* w = warning(v)) return failed(QUADSMC_WARNING, w, message);
  return QUADSMC_OK;
}

template <class Scalar>
int design_check(const typename CTypes<Scalar>::Vehicle* vehicle, const typename CTypes<Scalar>::Config* config,
                 Scalar control_rate, Scalar budget_mass, Scalar budget_inertia, Scalar budget_wind,
                 const char** message) {
  if (vehicle == nullptr || config == nullptr) {
    return failed(QUADSMC_ERROR_NULL, "quadsmc_design_check: vehicle or config is NULL", message);
  }
  VehicleParams<Scalar> v;
  SmcConfig<Scalar> c;
  const char* why = nullptr;
  if (const int code = checked_from_c(*vehicle, *config, v, c, why)) return failed(code, why, message);
  DesignSpec<Scalar> spec;
  spec.control_rate = control_rate;
  spec.budget = {budget_mass, budget_inertia, budget_wind};
  if (const char* e = validate(spec)) return failed(QUADSMC_ERROR_ARGUMENT, e, message);
  if (const char* w = check_design(v, c, spec)) return failed(QUADSMC_WARNING, w, message);
  return QUADSMC_OK;
}

}  // namespace

extern "C" {

// The C entry points, float then double: each converts its enumerations to int and calls the
// template above.
#define QUADSMC_C_ENTRY_POINTS(S, T)                                                                                   \
  quadsmc_result quadsmc_vehicle_default_##S(quadsmc_vehicle_##S* vehicle) {                                           \
    return quadsmc_result(vehicle_default<T>(vehicle));                                                                \
  }                                                                                                                    \
  quadsmc_result quadsmc_config_default_##S(quadsmc_config_##S* config) {                                              \
    return quadsmc_result(config_default<T>(config));                                                                  \
  }                                                                                                                    \
  quadsmc_result quadsmc_vehicle_preset_##S(quadsmc_vehicle_##S* vehicle, quadsmc_preset preset) {                     \
    return quadsmc_result(vehicle_preset<T>(vehicle, int(preset)));                                                    \
  }                                                                                                                    \
  quadsmc_result quadsmc_config_preset_##S(quadsmc_config_##S* config, quadsmc_preset preset, T rate) {                \
    return quadsmc_result(config_preset<T>(config, int(preset), rate));                                                \
  }                                                                                                                    \
  quadsmc_result quadsmc_config_design_##S(quadsmc_config_##S* config, const quadsmc_vehicle_##S* vehicle, T rate,     \
                                           T mass, T inertia, T wind, const char** message) {                          \
    return quadsmc_result(config_design<T>(config, vehicle, rate, mass, inertia, wind, 0, message));                   \
  }                                                                                                                    \
  quadsmc_result quadsmc_config_design_law_##S(quadsmc_config_##S* config, const quadsmc_vehicle_##S* vehicle, T rate, \
                                               T mass, T inertia, T wind, quadsmc_algorithm algorithm,                 \
                                               const char** message) {                                                 \
    return quadsmc_result(config_design<T>(config, vehicle, rate, mass, inertia, wind, int(algorithm), message));      \
  }                                                                                                                    \
  const char* quadsmc_design_problem_##S(const quadsmc_vehicle_##S* vehicle, T rate, T mass, T inertia, T wind) {      \
    return design_problem_of<T>(vehicle, rate, mass, inertia, wind);                                                   \
  }                                                                                                                    \
  quadsmc_result quadsmc_vehicle_check_##S(const quadsmc_vehicle_##S* vehicle, const char** message) {                 \
    return quadsmc_result(vehicle_check<T>(vehicle, message));                                                         \
  }                                                                                                                    \
  quadsmc_result quadsmc_design_check_##S(const quadsmc_vehicle_##S* vehicle, const quadsmc_config_##S* config,        \
                                          T rate, T mass, T inertia, T wind, const char** message) {                   \
    return quadsmc_result(design_check<T>(vehicle, config, rate, mass, inertia, wind, message));                       \
  }                                                                                                                    \
  quadsmc_result quadsmc_init_##S(quadsmc_controller_##S* controller, const quadsmc_vehicle_##S* vehicle,              \
                                  const quadsmc_config_##S* config, quadsmc_frame_convention convention,               \
                                  const char** message) {                                                              \
    return quadsmc_result(init<SlidingModeController<T>>(controller, vehicle, config, int(convention), message));      \
  }                                                                                                                    \
  quadsmc_result quadsmc_geometric_config_default_##S(quadsmc_geometric_config_##S* config) {                          \
    return quadsmc_result(baseline_default<GeometricConfig<T>>(config));                                               \
  }                                                                                                                    \
  quadsmc_result quadsmc_geometric_config_design_##S(quadsmc_geometric_config_##S* config,                             \
                                                     const quadsmc_vehicle_##S* vehicle, T rate, T mass, T inertia,    \
                                                     T wind, const char** message) {                                   \
    return quadsmc_result(geometric_config_design<T>(config, vehicle, rate, mass, inertia, wind, message));            \
  }                                                                                                                    \
  quadsmc_result quadsmc_init_geometric_##S(quadsmc_controller_##S* controller, const quadsmc_vehicle_##S* vehicle,    \
                                            const quadsmc_geometric_config_##S* config,                                \
                                            quadsmc_frame_convention convention, const char** message) {               \
    return quadsmc_result(init<GeometricController<T>>(controller, vehicle, config, int(convention), message));        \
  }                                                                                                                    \
  quadsmc_result quadsmc_pid_config_default_##S(quadsmc_pid_config_##S* config) {                                      \
    return quadsmc_result(baseline_default<PidConfig<T>>(config));                                                     \
  }                                                                                                                    \
  quadsmc_result quadsmc_pid_config_design_##S(quadsmc_pid_config_##S* config, const quadsmc_vehicle_##S* vehicle,     \
                                               T rate, T mass, T inertia, T wind, const char** message) {              \
    return quadsmc_result(pid_config_design<T>(config, vehicle, rate, mass, inertia, wind, message));                  \
  }                                                                                                                    \
  quadsmc_result quadsmc_init_pid_##S(quadsmc_controller_##S* controller, const quadsmc_vehicle_##S* vehicle,          \
                                      const quadsmc_pid_config_##S* config, quadsmc_frame_convention convention,       \
                                      const char** message) {                                                          \
    return quadsmc_result(init<PidController<T>>(controller, vehicle, config, int(convention), message));              \
  }                                                                                                                    \
  quadsmc_controller_kind quadsmc_controller_kind_##S(const quadsmc_controller_##S* controller) {                      \
    return quadsmc_controller_kind(kind_in<T>(controller));                                                            \
  }                                                                                                                    \
  void quadsmc_update_##S(quadsmc_controller_##S* controller, const quadsmc_state_##S* state,                          \
                          const quadsmc_setpoint_##S* setpoint, T dt, quadsmc_output_##S* output) {                    \
    update<T>(controller, state, setpoint, dt, output);                                                                \
  }                                                                                                                    \
  quadsmc_result quadsmc_retune_##S(quadsmc_controller_##S* controller, const quadsmc_vehicle_##S* vehicle,            \
                                    const quadsmc_config_##S* config, const char** message) {                          \
    return quadsmc_result(retune<T>(controller, vehicle, config, message));                                            \
  }                                                                                                                    \
  void quadsmc_reset_##S(quadsmc_controller_##S* controller) { reset<T>(controller); }                                 \
  size_t quadsmc_controller_size_##S(void) { return sizeof(quadsmc_controller_##S); }                                  \
  size_t quadsmc_controller_alignment_##S(void) { return alignof(quadsmc_controller_##S); }

QUADSMC_C_ENTRY_POINTS(f, float)
QUADSMC_C_ENTRY_POINTS(d, double)

uint32_t quadsmc_abi_version(void) { return QUADSMC_ABI_VERSION; }

}  // extern "C"
