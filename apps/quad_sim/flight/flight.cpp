#include "flight/flight.hpp"

namespace quadsmc::sim {

Setpoint<double> ScenarioReference::operator()(double t) const {
  if (kind != TrajectoryKind::waypoints) return analytic(t);
  Setpoint<double> s = waypoints(t);
  evaluate_yaw(analytic.yaw, t, s);
  return s;
}

ScenarioReference make_reference(const Scenario& o) {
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

template <class Scalar>
NoisyMeasurement<Scalar>::NoisyMeasurement(const Scenario& o)
    : noise_(o.seed),
      noisy_(o.noise_attitude > 0 || o.noise_rates > 0 || o.noise_position > 0 || o.noise_velocity > 0) {
  for (int i = 0; i < StateIndex::body_size; ++i) {
    const bool angle = i >= StateIndex::psi;
    const bool rate = (i % 2) == 1;
    sigma_[i] = angle ? (rate ? o.noise_rates : o.noise_attitude) : (rate ? o.noise_velocity : o.noise_position);
  }
}

template <class Scalar>
BodyState<Scalar> NoisyMeasurement<Scalar>::operator()(std::int64_t, Scalar, const PlantState<Scalar>& x) {
  BodyState<Scalar> m = x.template head<StateIndex::body_size>();
  if (!noisy_) return m;
  for (int i = 0; i < StateIndex::body_size; ++i) m[i] += Scalar(sigma_[i] * noise_.normal());
  return m;
}

namespace {
template <class Scalar>
PlantConfig<Scalar> plant_config(const Scenario& o) {
  PlantConfig<Scalar> config;
  config.vehicle = plant_vehicle(o).cast<Scalar>();
  config.model = o.plant;
  config.rotors = o.rotors;
  config.aerodynamic_friction = o.aerodynamic_friction;
  config.gyroscopic = o.gyroscopic;
  config.wind_force = o.wind_force.cast<Scalar>();
  config.disturbance_torque = o.disturbance_torque.cast<Scalar>();
  config.wind_velocity = o.wind_velocity.cast<Scalar>();
  config.aerodynamics.rotor_drag = o.rotor_drag;
  config.aerodynamics.inflow = o.inflow;
  return config;
}

template <class Scalar>
ClosedLoopSpec<Scalar> closed_loop_spec(const Scenario& o) {
  check_scenario(o);
  ClosedLoopSpec<Scalar> spec;
  make_loop_config(Scalar(0), Scalar(o.dt), Scalar(1.0 / o.control_rate), Scalar(o.duration), spec.loop);
  spec.rotor_speed_feedback = o.rotor_feedback;
  spec.initial_state = hover_state(plant_vehicle(o), o.initial_position).cast<Scalar>();
  spec.initial_state[StateIndex::x_dot] = Scalar(o.initial_velocity[0]);
  spec.initial_state[StateIndex::y_dot] = Scalar(o.initial_velocity[1]);
  spec.initial_state[StateIndex::z_dot] = Scalar(o.initial_velocity[2]);
  spec.initial_state[StateIndex::psi] = Scalar(o.initial_attitude[0]);
  spec.initial_state[StateIndex::theta] = Scalar(o.initial_attitude[1]);
  spec.initial_state[StateIndex::phi] = Scalar(o.initial_attitude[2]);
  return spec;
}
}  // namespace

template <class Scalar>
Flight<Scalar>::Flight(const Scenario& o, std::FILE* csv, std::int64_t log_every)
    : spec_(closed_loop_spec<Scalar>(o)),
      plant_(plant_config<Scalar>(o)),
      controller_(o),
      reference_(make_reference(o)),
      reference_in_{&reference_},
      measure_(o),
      statistics_(plant_.config(), o.settle_time, spec_.loop),
      rows_(csv, plant_.config(), log_every),
      steps_(spec_, plant_.config(), controller_, reference_in_, measure_, statistics_, rows_, monitor_) {}

template <class Scalar>
RunResult Flight<Scalar>::fly() {
  return result(
      simulate_closed_loop(spec_, plant_, controller_, reference_in_, measure_, statistics_, rows_, monitor_));
}

template <class Scalar>
RunResult Flight<Scalar>::result(const LoopResult<PlantState<Scalar>>& r) const {
  RunResult result;
  result.summary = statistics_.summary(r.steps_done);
  result.summary.rows = rows_.rows();
  result.diverged = monitor_.diverged();
  result.failure = monitor_.failure();
  result.tracking_lost = monitor_.tracking_lost();
  result.failure_time = monitor_.failure_time();
  return result;
}

template class NoisyMeasurement<double>;
template class NoisyMeasurement<float>;
template class Flight<double>;
template class Flight<float>;

}  // namespace quadsmc::sim
