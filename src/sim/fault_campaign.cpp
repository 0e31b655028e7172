#include "fault_campaign.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>
#include <thread>
#include <vector>

#include <quadsmc/quadsmc.hpp>

#include "noise.hpp"

namespace quadsmc::sim {

namespace {

// Uniform and choice draws on top of the portable Gaussian generator's bits.
class Draw {
 public:
  explicit Draw(std::uint64_t seed) : g_(seed) {}
  double uniform(double lo, double hi) {  // from a Gaussian: Phi(x) is uniform
    const double x = g_.next();
    return lo + (hi - lo) * 0.5 * std::erfc(-x / std::sqrt(2.0));
  }
  bool chance(double p) { return uniform(0, 1) < p; }
  int index(int n) { return std::min(n - 1, int(uniform(0, n))); }

 private:
  GaussianNoise g_;
};

std::uint64_t scenario_seed(std::uint64_t seed, std::int64_t index) {
  std::uint64_t z = seed * 0x9e3779b97f4a7c15ULL + std::uint64_t(index) * 0xd1b54a32d192ed03ULL + 1;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

template <class Scalar>
void fly(Draw& d, std::int64_t updates, CampaignResult& r, std::int64_t index) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const VehicleParams<double> nominal = presets::paper<double>();
  PlantConfig<double> plant;
  plant.vehicle = nominal;
  plant.model = d.chance(0.5) ? PlantModel::rigid_body : PlantModel::paper;
  plant.rotors = RotorModel::dc_motor;
  if (d.chance(0.5)) {
    plant.vehicle.mass *= d.uniform(0.6, 1.5);
    plant.vehicle.inertia *= d.uniform(0.5, 2.0);
    ++r.injected[fault_mismatch];
  }
  SmcConfig<Scalar> config = presets::paper_config<Scalar>(
      plant.model == PlantModel::paper ? AttitudeExtraction::paper_model : AttitudeExtraction::rigid_body);
  config.gains.switching = static_cast<SwitchingFunction>(d.index(3));
  SlidingModeController<Scalar> ctl(nominal.cast<Scalar>(), config);
  const Scalar force_max = max_rotor_force(nominal.rotor.cast<Scalar>());
  const Scalar speed_max = max_rotor_speed(nominal.rotor.cast<Scalar>());
  const Scalar torque_xy = Scalar(nominal.arm_length) * force_max;
  const Scalar torque_z = Scalar(2 * nominal.rotor.drag_coeff / nominal.rotor.thrust_coeff) * force_max;

  Reference<double> ref;
  ref.path.kind = static_cast<PathKind>(d.index(5));
  ref.path.radius = d.uniform(0.1, 5);
  ref.path.rate = d.uniform(0.1, 2);
  ref.path.center = Vector3<double>(d.uniform(-10, 10), d.uniform(-10, 10), d.uniform(0, 10));
  ref.yaw.kind = static_cast<YawKind>(d.index(3));
  ref.yaw.rate = d.uniform(-3, 3);
  if (d.chance(0.2)) {
    ref.yaw.yaw0 = d.uniform(-1000, 1000);  // hundreds of turns
    ++r.injected[fault_many_turns_yaw];
  }
  PlantState<double> x = hover_state(plant.vehicle, Vector3<double>(d.uniform(-5, 5), d.uniform(-5, 5), d.uniform(0, 5)),
                                     d.uniform(-3, 3));
  if (d.chance(0.3)) {  // near and past 90 degrees of tilt
    x[StateIndex::theta] = d.uniform(-1.5, 1.5);
    x[StateIndex::phi] = d.uniform(-1.57, 1.57);
    ++r.injected[fault_extreme_attitude];
  } else if (d.chance(0.15)) {
    x[StateIndex::phi] = pi<double>() + d.uniform(-0.4, 0.4);  // inverted
    ++r.injected[fault_inverted];
  }
  for (int i = StateIndex::psi_dot; i <= StateIndex::phi_dot; i += 2) x[i] = d.uniform(-5, 5);
  const int failed_rotor = d.chance(0.2) ? d.index(4) : -1;
  const bool stuck_full = failed_rotor >= 0 && d.chance(0.3);
  if (failed_rotor >= 0) ++r.injected[stuck_full ? fault_rotor_stuck_full : fault_rotor_failure];
  const double fault_rate = d.uniform(0.0, 0.05);
  Vector3<double> gust = Vector3<double>::Zero();

  for (std::int64_t k = 0; k < updates; ++k) {
    const double t = double(k) * 1e-3;
    // measured state, with the faults of this update
    BodyState<double> measured = x.head<StateIndex::body_size>();
    bool nonfinite = !all_finite(measured), out_of_range = false, bad_setpoint = false, bad_dt = false;
    if (d.chance(fault_rate)) {
      const int which = d.index(6), channel = d.index(StateIndex::body_size);
      switch (which) {
        case 0: measured[channel] = nan; nonfinite = true; ++r.injected[fault_nan_state]; break;
        case 1: measured[channel] = d.chance(0.5) ? inf : -inf; nonfinite = true; ++r.injected[fault_inf_state]; break;
        case 2: measured[channel] = (d.chance(0.5) ? 1 : -1) * 1e30; out_of_range = true; ++r.injected[fault_huge_state]; break;
        case 3: measured[channel] = 1e-40; ++r.injected[fault_tiny_state]; break;
        case 4: measured[channel] += d.uniform(-50, 50); ++r.injected[fault_spike]; break;
        default: break;
      }
    }
    Setpoint<double> sp = ref(t);
    if (d.chance(fault_rate / 2)) {
      sp.velocity[d.index(3)] = nan;
      bad_setpoint = true;
      ++r.injected[fault_nan_setpoint];
    }
    Scalar dt = Scalar(1e-3);
    if (d.chance(0.3)) {
      dt = Scalar(1e-3 * d.uniform(0.5, 1.5));
      ++r.injected[fault_dt_jitter];
    }
    if (d.chance(fault_rate / 2)) {
      const Scalar bad[] = {Scalar(0), Scalar(-1e-3), Scalar(nan), Scalar(inf), Scalar(5)};
      dt = bad[d.index(5)];
      bad_dt = true;
      ++r.injected[fault_bad_dt];
    }
    // a finite measured value the controller sees in its own precision
    BodyState<Scalar> m = measured.cast<Scalar>();
    for (int i = 0; i < StateIndex::body_size; ++i) {
      if (std::isfinite(measured[i]) && !std::isfinite(m[i])) nonfinite = false, out_of_range = true;
    }
    Vector4<Scalar> speed = x.segment<4>(StateIndex::rotor_speed_0).cast<Scalar>();
    bool bad_speed = false;
    if (d.chance(fault_rate / 2)) {
      const Scalar bad[] = {Scalar(nan), Scalar(inf), Scalar(1e30), Scalar(-1e30), Scalar(5000)};
      speed[d.index(4)] = bad[d.index(5)];
      bad_speed = true;
      ++r.injected[fault_bad_rotor_speed];
    }
    Setpoint<Scalar> sps;
    sps.position = sp.position.cast<Scalar>();
    sps.velocity = sp.velocity.cast<Scalar>();
    sps.acceleration = sp.acceleration.cast<Scalar>();
    sps.yaw = Scalar(sp.yaw);
    sps.yaw_rate = Scalar(sp.yaw_rate);
    sps.yaw_accel = Scalar(sp.yaw_accel);
    const ControlOutput<Scalar> o = ctl.update(m, sps, dt, &speed);

    // the checks
    bool broke[check_count] = {};
    broke[check_output_finite] = !(std::isfinite(o.thrust) && all_finite(o.torque) && all_finite(o.rotor_speed) &&
                                   all_finite(o.voltage) && std::isfinite(o.theta_ref) && std::isfinite(o.phi_ref));
    if (!broke[check_output_finite]) {
      const Scalar slack = Scalar(1.0001);
      broke[check_thrust_bound] = !(o.thrust >= Scalar(0) && o.thrust <= Scalar(4) * force_max * slack);
      broke[check_torque_bound] = !(std::abs(o.torque[0]) <= torque_xy * slack && std::abs(o.torque[1]) <= torque_xy * slack &&
                                    std::abs(o.torque[2]) <= torque_z * slack);
      for (int i = 0; i < 4; ++i) {
        broke[check_rotor_speed_bound] |= !(o.rotor_speed[i] >= Scalar(0) && o.rotor_speed[i] <= speed_max * slack);
        broke[check_voltage_bound] |= !(o.voltage[i] >= Scalar(0) && o.voltage[i] <= Scalar(nominal.rotor.voltage_max));
      }
      broke[check_desired_tilt_bound] =
          !(std::abs(o.theta_ref) <= config.limits.max_tilt * slack && std::abs(o.phi_ref) <= config.limits.max_tilt * slack);
    }
    broke[check_status_names_nonfinite_state] = nonfinite && !(o.status & status_state_nonfinite);
    broke[check_status_names_out_of_range_state] =
        !nonfinite && out_of_range && !(o.status & (status_state_out_of_range | status_state_nonfinite));
    broke[check_status_names_bad_setpoint] = bad_setpoint && !(o.status & status_setpoint_nonfinite);
    broke[check_status_names_bad_dt] = bad_dt && !(o.status & status_dt_invalid);
    // a refused state gives the fallback, which ignores the readings: nothing to name then
    broke[check_status_names_bad_rotor_speed] =
        bad_speed && !o.is_fallback() && !(o.status & status_rotor_feedback_invalid);
    for (int c = 0; c < check_count; ++c) {
      if (!broke[c]) continue;
      ++r.violations[std::size_t(c)];
      if (r.first_failing_scenario < 0) {
        r.first_failing_scenario = index;
        r.first_failure = std::string(check_name(c)) + " at update " + std::to_string(k);
      }
    }

    // the plant flies what the rotors get, with the rotor fault and gusts
    ActuatorCommand<double> cmd;
    cmd.voltage = o.voltage.template cast<double>();
    if (failed_rotor >= 0) cmd.voltage[failed_rotor] = stuck_full ? nominal.rotor.voltage_max : 0.0;
    if (k % 250 == 0 && d.chance(0.3)) {
      gust = Vector3<double>(d.uniform(-3, 3), d.uniform(-3, 3), d.uniform(-1, 1));
      ++r.injected[fault_gust];
    }
    plant.wind_force = gust;
    if (all_finite(x)) {
      const auto f = [&](double, const PlantState<double>& y) { return plant_derivative(plant, y, cmd); };
      x = project_plant_state(rk4_step(f, t, x, 1e-3));
    }
  }
  r.updates += updates;
}

}  // namespace

const char* check_name(int c) {
  static const char* const names[] = {"output finite", "thrust in [0, 4 F_max]", "torques within reach",
                                      "rotor speeds in [0, w_max]", "voltages in [0, V_max]", "desired tilt <= max_tilt",
                                      "status names a non-finite state", "status names an out-of-range state",
                                      "status names a bad setpoint", "status names a bad dt",
                                      "status names a bad rotor speed reading"};
  return c >= 0 && c < check_count ? names[c] : "?";
}

const char* fault_name(int f) {
  static const char* const names[] = {"NaN in a state channel", "infinity in a state channel", "huge state value",
                                      "tiny state value", "sensor spike", "NaN setpoint", "invalid dt", "dt jitter",
                                      "rotor failed off (scenarios)", "rotor stuck at full (scenarios)",
                                      "mass/inertia mismatch (scenarios)", "gust", "tilt near or past 90 deg (scenarios)",
                                      "inverted start (scenarios)", "yaw reference of many turns (scenarios)",
                                      "float controller (scenarios)", "bad rotor speed reading"};
  return f >= 0 && f < fault_count ? names[f] : "?";
}

void run_campaign_scenario(std::uint64_t seed, std::int64_t index, std::int64_t updates, CampaignResult& r) {
  Draw d(scenario_seed(seed, index));
  if (index % 2 == 0) {
    ++r.injected[fault_float_controller];
    fly<float>(d, updates, r, index);
  } else {
    fly<double>(d, updates, r, index);
  }
  ++r.scenarios;
}

CampaignResult run_campaign(const CampaignSpec& spec) {
  std::vector<CampaignResult> parts;
  std::mutex lock;
  std::int64_t next = 0;
  const auto worker = [&](CampaignResult& mine) {
    for (;;) {
      std::int64_t i;
      {
        std::lock_guard<std::mutex> guard(lock);
        i = next++;
      }
      if (i >= spec.scenarios) return;
      run_campaign_scenario(spec.seed, i, spec.updates, mine);
    }
  };
  const unsigned threads = spec.threads ? spec.threads : std::max(1u, std::thread::hardware_concurrency());
  parts.resize(threads);
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < threads; ++t) pool.emplace_back(worker, std::ref(parts[t]));
  worker(parts[0]);
  for (std::thread& t : pool) t.join();
  CampaignResult total;
  for (const CampaignResult& p : parts) {
    total.scenarios += p.scenarios;
    total.updates += p.updates;
    for (std::size_t c = 0; c < check_count; ++c) total.violations[c] += p.violations[c];
    for (std::size_t f = 0; f < fault_count; ++f) total.injected[f] += p.injected[f];
    if (p.first_failing_scenario >= 0 &&
        (total.first_failing_scenario < 0 || p.first_failing_scenario < total.first_failing_scenario)) {
      total.first_failing_scenario = p.first_failing_scenario;
      total.first_failure = p.first_failure;
    }
  }
  return total;
}

}  // namespace quadsmc::sim
