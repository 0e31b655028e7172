#include "flight.hpp"

namespace quadsmc::sim {

Setpoint<double> ScenarioReference::operator()(double t) const {
  if (kind != TrajectoryKind::waypoints) return analytic(t);
  Setpoint<double> s = waypoints(t);
  evaluate_yaw(analytic.yaw, t, s);
  return s;
}

ScenarioReference make_reference(const SimOptions& o) {
  ScenarioReference r{o.trajectory, {}, WaypointPath(o.waypoints, o.segment_time)};
  r.analytic.path = o.path;
  r.analytic.yaw = o.yaw;
  switch (o.trajectory) {
    case TrajectoryKind::hover: r.analytic.path.kind = PathKind::hover; break;
    case TrajectoryKind::step: r.analytic.path.kind = PathKind::step; break;
    case TrajectoryKind::circle: r.analytic.path.kind = PathKind::circle; break;
    case TrajectoryKind::helix: r.analytic.path.kind = PathKind::helix; break;
    case TrajectoryKind::figure8: r.analytic.path.kind = PathKind::figure8; break;
    case TrajectoryKind::waypoints: break;
  }
  return r;
}

NoisyMeasurement::NoisyMeasurement(const SimOptions& o)
    : noise_(o.seed),
      noisy_(o.noise_attitude > 0 || o.noise_rates > 0 || o.noise_position > 0 || o.noise_velocity > 0) {
  for (int i = 0; i < StateIndex::body_size; ++i) {
    const bool angle = i >= StateIndex::psi;
    const bool rate = (i % 2) == 1;
    sigma_[i] = angle ? (rate ? o.noise_rates : o.noise_attitude) : (rate ? o.noise_velocity : o.noise_position);
  }
}

BodyState<double> NoisyMeasurement::operator()(std::int64_t, double, const PlantState<double>& x) {
  BodyState<double> m = x.head<StateIndex::body_size>();
  if (!noisy_) return m;
  for (int i = 0; i < StateIndex::body_size; ++i) m[i] += sigma_[i] * noise_.normal();
  return m;
}

namespace {
PlantConfig<double> plant_config(const SimOptions& o) {
  PlantConfig<double> config;
  config.vehicle = plant_vehicle(o);
  config.model = o.plant;
  config.rotors = o.rotors;
  config.aerodynamic_friction = o.aerodynamic_friction;
  config.gyroscopic = o.gyroscopic;
  config.wind_force = o.wind_force;
  config.disturbance_torque = o.disturbance_torque;
  config.wind_velocity = o.wind_velocity;
  config.aerodynamics.rotor_drag = o.rotor_drag;
  config.aerodynamics.inflow = o.inflow;
  return config;
}

ClosedLoopSpec<double> closed_loop_spec(const SimOptions& o, const VehicleParams<double>& plant) {
  check_scenario(o);
  ClosedLoopSpec<double> spec;
  make_loop_config(0.0, o.dt, 1.0 / o.control_rate, o.duration, spec.loop);
  spec.rotor_speed_feedback = o.rotor_feedback;
  spec.initial_state = hover_state(plant, o.initial_position);
  spec.initial_state[StateIndex::x_dot] = o.initial_velocity[0];
  spec.initial_state[StateIndex::y_dot] = o.initial_velocity[1];
  spec.initial_state[StateIndex::z_dot] = o.initial_velocity[2];
  spec.initial_state[StateIndex::psi] = o.initial_attitude[0];
  spec.initial_state[StateIndex::theta] = o.initial_attitude[1];
  spec.initial_state[StateIndex::phi] = o.initial_attitude[2];
  return spec;
}
}  // namespace

Flight::Flight(const SimOptions& o, std::FILE* csv)
    : spec_(closed_loop_spec(o, plant_vehicle(o))),
      plant_(plant_config(o)),
      controller_(o.vehicle, o.controller),
      reference_(make_reference(o)),
      measure_(o),
      statistics_(plant_.config(), o.settle_time, spec_.loop),
      rows_(csv, plant_.config(), o.log_every),
      steps_(spec_, plant_.config(), controller_, reference_, measure_, statistics_, rows_, monitor_) {}

RunResult Flight::fly() {
  return result(simulate_closed_loop(spec_, plant_, controller_, reference_, measure_, statistics_, rows_, monitor_));
}

RunResult Flight::result(const LoopResult<PlantState<double>>& r) const {
  RunResult result;
  result.summary = statistics_.summary(r.steps_done);
  result.summary.rows = rows_.rows();
  result.diverged = monitor_.diverged();
  result.failure = monitor_.failure();
  result.failure_time = monitor_.failure_time();
  return result;
}

}  // namespace quadsmc::sim
