// The C test's yardstick (reference.hpp): the C++ API called directly.
#include "reference.hpp"

#include <new>

#include <quadsmc/firmware.hpp>

namespace {

using namespace quadsmc;

// The reference controller: one of the three, built in static storage.
template <class Scalar>
struct Reference {
  alignas(SlidingModeController<Scalar>) unsigned char smc_storage[sizeof(SlidingModeController<Scalar>)];
  alignas(GeometricController<Scalar>) unsigned char geometric_storage[sizeof(GeometricController<Scalar>)];
  alignas(PidController<Scalar>) unsigned char pid_storage[sizeof(PidController<Scalar>)];
  SlidingModeController<Scalar>* smc = nullptr;
  GeometricController<Scalar>* geometric = nullptr;
  PidController<Scalar>* pid = nullptr;
  FrameConvention convention = FrameConvention::enu_flu;
};
Reference<float> g_float;
Reference<double> g_double;

template <class Scalar>
VehicleParams<Scalar> vehicle_of(int preset) {
  return preset == QUADSMC_PRESET_CRAZYFLIE     ? presets::crazyflie<Scalar>()
         : preset == QUADSMC_PRESET_HUMMINGBIRD ? presets::hummingbird<Scalar>()
                                                : presets::paper<Scalar>();
}
template <class Scalar>
SmcConfig<Scalar> config_of(int preset, Scalar rate, int algorithm) {
  if (algorithm == QUADSMC_ALGORITHM_SUPER_TWISTING) {
    DesignSpec<Scalar> spec;
    spec.control_rate = rate;
    spec.algorithm = SlidingAlgorithm::super_twisting;
    return design_config(vehicle_of<Scalar>(preset), spec);
  }
  return preset == QUADSMC_PRESET_CRAZYFLIE     ? presets::crazyflie_config<Scalar>(rate)
         : preset == QUADSMC_PRESET_HUMMINGBIRD ? presets::hummingbird_config<Scalar>(rate)
                                                : presets::paper_config<Scalar>(AttitudeExtraction::rigid_body);
}

template <class Scalar>
void init(Reference<Scalar>& r, int preset, Scalar rate, int convention, int law) {
  const VehicleParams<Scalar> v = vehicle_of<Scalar>(preset);
  DesignSpec<Scalar> spec;
  spec.control_rate = rate;
  r.smc = nullptr;
  r.geometric = nullptr;
  r.pid = nullptr;
  if (law == REFERENCE_LAW_GEOMETRIC) {
    r.geometric =
        ::new (static_cast<void*>(r.geometric_storage)) GeometricController<Scalar>(v, design_geometric(v, spec));
  } else if (law == REFERENCE_LAW_PID) {
    r.pid = ::new (static_cast<void*>(r.pid_storage)) PidController<Scalar>(v, design_pid(v, spec));
  } else {
    r.smc = ::new (static_cast<void*>(r.smc_storage))
        SlidingModeController<Scalar>(v, config_of<Scalar>(preset, rate, law));
  }
  r.convention = convention == QUADSMC_FRAME_NED_FRD ? FrameConvention::ned_frd : FrameConvention::enu_flu;
}

template <class Scalar, class State, class SetpointC, class Output>
void update(Reference<Scalar>& r, const State* in, const SetpointC* sp_in, Scalar dt, Output* out) {
  EstimatorState<Scalar> e;
  e.position_W = Vector3<Scalar>(in->position[0], in->position[1], in->position[2]);
  e.velocity_W = Vector3<Scalar>(in->velocity[0], in->velocity[1], in->velocity[2]);
  e.q_WB = {in->quaternion[0], in->quaternion[1], in->quaternion[2], in->quaternion[3]};
  e.rate_B = Vector3<Scalar>(in->body_rate[0], in->body_rate[1], in->body_rate[2]);
  const ConvertedState<Scalar> converted = from_estimator(e, r.convention);
  Setpoint<Scalar> sp;
  const bool ned = r.convention == FrameConvention::ned_frd;
  // NED (north, east, down) to ENU (east, north, up); yaw from north clockwise to from east
  const auto world = [&](const Scalar(&v)[3]) {
    return ned ? Vector3<Scalar>(v[1], v[0], -v[2]) : Vector3<Scalar>(v[0], v[1], v[2]);
  };
  sp.position = world(sp_in->position);
  sp.velocity = world(sp_in->velocity);
  sp.acceleration = world(sp_in->acceleration);
  sp.yaw = ned ? Scalar(0.5) * pi<Scalar>() - sp_in->yaw : sp_in->yaw;
  sp.yaw_rate = ned ? -sp_in->yaw_rate : sp_in->yaw_rate;
  sp.yaw_accel = ned ? -sp_in->yaw_accel : sp_in->yaw_accel;
  const Vector4<Scalar> measured(in->rotor_speed[0], in->rotor_speed[1], in->rotor_speed[2], in->rotor_speed[3]);
  const Vector4<Scalar>* rotor_speed = in->rotor_speed_valid == 1 ? &measured : nullptr;
  const ControlOutput<Scalar> o = r.geometric != nullptr ? r.geometric->update(converted.state, sp, dt, rotor_speed)
                                  : r.pid != nullptr     ? r.pid->update(converted.state, sp, dt, rotor_speed)
                                                         : r.smc->update(converted.state, sp, dt, rotor_speed);
  const Vector3<Scalar> torque = body_vector_to(r.convention, o.torque);
  const Vector3<Scalar> request = body_vector_to(r.convention, o.torque_request);
  out->thrust = o.thrust;
  out->thrust_request = o.thrust_request;
  for (int i = 0; i < 3; ++i) {
    out->torque[i] = torque[i];
    out->torque_request[i] = request[i];
  }
  for (int i = 0; i < 4; ++i) {
    out->rotor_speed[i] = o.rotor_speed[i];
    out->voltage[i] = o.voltage[i];
    out->motor_command[i] = o.motor_command[i];
  }
  for (int i = 0; i < 6; ++i) out->surface[i] = o.surface[i];
  out->status = o.status;
  out->conversion_status = converted.status;
}

}  // namespace

extern "C" {
void reference_init_f(int preset, float rate, int convention, int law) { init(g_float, preset, rate, convention, law); }
void reference_init_d(int preset, double rate, int convention, int law) {
  init(g_double, preset, rate, convention, law);
}
void reference_update_f(const quadsmc_state_f* s, const quadsmc_setpoint_f* sp, float dt, quadsmc_output_f* o) {
  update(g_float, s, sp, dt, o);
}
void reference_update_d(const quadsmc_state_d* s, const quadsmc_setpoint_d* sp, double dt, quadsmc_output_d* o) {
  update(g_double, s, sp, dt, o);
}
const char* reference_vehicle_error_f(int preset, float mass) {
  VehicleParams<float> v = vehicle_of<float>(preset);
  v.mass = mass;
  return validate(v);
}
}
