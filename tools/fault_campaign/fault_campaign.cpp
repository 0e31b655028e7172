#include "fault_campaign.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <mutex>
#include <thread>
#include <vector>

#include <quadsmc/quadsmc.hpp>

namespace quadsmc::sim {

namespace {

// What was injected into the current update, for the checks of the controller's status.
struct InjectedFaults {
  BodyState<double> measured;  // the measured state, before the controller's own precision
  bool nonfinite = false, out_of_range = false;
};

// The controller under attack: corrupts the setpoint, dt and the rotor speed readings of some
// updates, checks every output against the invariants and the status against what was
// injected, and fails a rotor in what the plant receives.
template <class Scalar_>
class FaultInjectingController {
 public:
  using Scalar = Scalar_;
  FaultInjectingController(SlidingModeController<Scalar>& controller, Random& draw, CampaignResult& result,
                           const InjectedFaults& state_faults, double fault_rate, int failed_rotor, bool stuck_full,
                           std::int64_t scenario)
      : controller_(controller),
        draw_(draw),
        result_(result),
        state_faults_(state_faults),
        fault_rate_(fault_rate),
        failed_rotor_(failed_rotor),
        stuck_full_(stuck_full),
        scenario_(scenario),
        bounds_(OutputBounds<Scalar>::from(controller.vehicle(), controller.config().limits)) {}

  void update(ControlOutput<Scalar>& out, const BodyState<Scalar>& state, const Setpoint<Scalar>& setpoint_in,
              Scalar dt_in, const Vector4<Scalar>* rotor_speed_in) {
    const Corrupted in = corrupt(setpoint_in, dt_in, *rotor_speed_in);
    // a finite measured value can overflow the controller's own precision
    bool nonfinite = state_faults_.nonfinite, out_of_range = state_faults_.out_of_range;
    for (int i = 0; i < StateIndex::body_size; ++i) {
      if (std::isfinite(state_faults_.measured[i]) && !std::isfinite(state[i])) nonfinite = false, out_of_range = true;
    }
    controller_.update(out, state, in.setpoint, in.dt, &in.rotor_speed);
    record(check(out, in, nonfinite, out_of_range));
    // the plant flies what the rotors get
    if (failed_rotor_ >= 0)
      out.voltage[failed_rotor_] = stuck_full_ ? controller_.vehicle().rotor.voltage_max : Scalar(0);
  }

 private:
  // What one update receives after the attack, and which of its inputs were made invalid.
  struct Corrupted {
    Setpoint<Scalar> setpoint;
    Scalar dt;
    Vector4<Scalar> rotor_speed;
    bool bad_setpoint = false, bad_dt = false, bad_speed = false;
  };

  Corrupted corrupt(const Setpoint<Scalar>& setpoint_in, Scalar dt_in, const Vector4<Scalar>& speed_in) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    Random& d = draw_;
    Corrupted in{setpoint_in, dt_in, speed_in};
    if (d.chance(fault_rate_ / 2)) {
      in.setpoint.velocity[d.index(3)] = Scalar(nan);
      in.bad_setpoint = true;
      ++result_.injected[fault_nan_setpoint];
    }
    if (d.chance(0.3)) {
      in.dt = Scalar(double(dt_in) * d.uniform(0.5, 1.5));
      ++result_.injected[fault_dt_jitter];
    }
    if (d.chance(fault_rate_ / 2)) {
      const Scalar bad[] = {Scalar(0), Scalar(-1e-3), Scalar(nan), Scalar(inf), Scalar(5)};
      in.dt = bad[d.index(5)];
      in.bad_dt = true;
      ++result_.injected[fault_bad_dt];
    }
    if (d.chance(fault_rate_ / 2)) {
      const Scalar bad[] = {Scalar(nan), Scalar(inf), Scalar(1e30), Scalar(-1e30), Scalar(5000)};
      in.rotor_speed[d.index(4)] = bad[d.index(5)];
      in.bad_speed = true;
      ++result_.injected[fault_bad_rotor_speed];
    }
    return in;
  }

  // The output against the invariants, and the status against what was injected.
  std::array<bool, check_count> check(const ControlOutput<Scalar>& out, const Corrupted& in, bool nonfinite,
                                      bool out_of_range) const {
    std::array<bool, check_count> broke{};
    const std::uint32_t invariants = bounds_.violations(out);
    broke[check_output_finite] = (invariants & invariant_finite) != 0;
    broke[check_thrust_bound] = (invariants & invariant_thrust) != 0;
    broke[check_torque_bound] = (invariants & invariant_torque) != 0;
    broke[check_rotor_speed_bound] = (invariants & invariant_rotor_speed) != 0;
    broke[check_voltage_bound] = (invariants & invariant_voltage) != 0;
    broke[check_desired_tilt_bound] = (invariants & invariant_desired_tilt) != 0;
    broke[check_status_names_nonfinite_state] = nonfinite && !(out.status & status_state_nonfinite);
    broke[check_status_names_out_of_range_state] =
        !nonfinite && out_of_range && !(out.status & (status_state_out_of_range | status_state_nonfinite));
    broke[check_status_names_bad_setpoint] = in.bad_setpoint && !(out.status & status_setpoint_nonfinite);
    broke[check_status_names_bad_dt] = in.bad_dt && !(out.status & status_dt_invalid);
    // a refused state gives the fallback, which ignores the readings: nothing to name then
    broke[check_status_names_bad_rotor_speed] =
        in.bad_speed && !out.is_fallback() && !(out.status & status_rotor_feedback_invalid);
    return broke;
  }

  void record(const std::array<bool, check_count>& broke) {
    for (int c = 0; c < check_count; ++c) {
      if (!broke[std::size_t(c)]) continue;
      ++result_.violations[std::size_t(c)];
      if (result_.first_failing_scenario < 0) {
        result_.first_failing_scenario = scenario_;
        result_.first_failure = std::string(check_name(c)) + " at update " + std::to_string(updates_);
      }
    }
    ++updates_;
    ++result_.updates;
  }

  SlidingModeController<Scalar>& controller_;
  Random& draw_;
  CampaignResult& result_;
  const InjectedFaults& state_faults_;
  double fault_rate_;
  int failed_rotor_;
  bool stuck_full_;
  std::int64_t scenario_;
  OutputBounds<Scalar> bounds_;
  std::int64_t updates_ = 0;
};

// The plant: either model, DC rotors, and half the time a vehicle other than the controller's.
PlantConfig<double> draw_plant(Random& d, CampaignResult& r) {
  PlantConfig<double> config;
  config.vehicle = presets::paper<double>();
  config.model = d.chance(0.5) ? PlantModel::rigid_body : PlantModel::paper;
  config.rotors = RotorModel::dc_motor;
  if (d.chance(0.5)) {
    config.vehicle.mass *= d.uniform(0.6, 1.5);
    config.vehicle.inertia *= d.uniform(0.5, 2.0);
    ++r.injected[fault_mismatch];
  }
  return config;
}

// Any path and yaw reference, sometimes hundreds of turns of yaw.
Reference<double> draw_reference(Random& d, CampaignResult& r) {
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
  return ref;
}

// A start anywhere, sometimes near or past 90 degrees of tilt or inverted, spinning.
PlantState<double> draw_initial_state(Random& d, CampaignResult& r, const VehicleParams<double>& vehicle) {
  PlantState<double> x =
      hover_state(vehicle, Vector3<double>(d.uniform(-5, 5), d.uniform(-5, 5), d.uniform(0, 5)), d.uniform(-3, 3));
  if (d.chance(0.3)) {  // near and past 90 degrees of tilt
    x[StateIndex::theta] = d.uniform(-1.5, 1.5);
    x[StateIndex::phi] = d.uniform(-1.57, 1.57);
    ++r.injected[fault_extreme_attitude];
  } else if (d.chance(0.15)) {
    x[StateIndex::phi] = pi<double>() + d.uniform(-0.4, 0.4);  // inverted
    ++r.injected[fault_inverted];
  }
  for (int i = StateIndex::psi_dot; i <= StateIndex::phi_dot; i += 2) x[i] = d.uniform(-5, 5);
  return x;
}

// The measured state: the true one, with a rate `fault_rate` of steps corrupting one channel (NaN,
// infinity, a huge or tiny value, a spike); `faults` records what was injected.
const BodyState<double>& corrupt_measurement(Random& d, CampaignResult& r, double fault_rate,
                                             const PlantState<double>& state, InjectedFaults& faults) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  faults.measured = state.head<StateIndex::body_size>();
  faults.nonfinite = !all_finite(faults.measured);
  faults.out_of_range = false;
  if (d.chance(fault_rate)) {
    const int which = d.index(6), channel = d.index(StateIndex::body_size);
    double& value = faults.measured[channel];
    switch (which) {
      case 0:
        value = nan;
        faults.nonfinite = true;
        ++r.injected[fault_nan_state];
        break;
      case 1:
        value = d.chance(0.5) ? inf : -inf;
        faults.nonfinite = true;
        ++r.injected[fault_inf_state];
        break;
      case 2:
        value = (d.chance(0.5) ? 1 : -1) * 1e30;
        faults.out_of_range = true;
        ++r.injected[fault_huge_state];
        break;
      case 3:
        value = 1e-40;
        ++r.injected[fault_tiny_state];
        break;
      case 4:
        value += d.uniform(-50, 50);
        ++r.injected[fault_spike];
        break;
      default: break;
    }
  }
  return faults.measured;
}

template <class Scalar>
void fly(Random& d, std::int64_t updates, CampaignResult& r, std::int64_t index) {
  const VehicleParams<double> nominal = presets::paper<double>();
  const PlantConfig<double> config = draw_plant(d, r);
  SmcConfig<Scalar> smc = presets::paper_config<Scalar>(extraction_for(config.model));
  smc.gains.switching = static_cast<SwitchingFunction>(d.index(3));
  if ((index / 2) % 2 == 1) {  // half the scenarios of each precision, without a draw of their own
    SmcGains<double> twisting = presets::paper_config<double>(extraction_for(config.model)).gains;
    design_super_twisting(nominal, UncertaintyBudget<double>{}, 1000.0, twisting);
    smc.gains.algorithm = SlidingAlgorithm::super_twisting;
    smc.gains.integral_gain.setZero();
    smc.gains.twisting_root_gain = twisting.twisting_root_gain.template cast<Scalar>();
    smc.gains.twisting_sign_gain = twisting.twisting_sign_gain.template cast<Scalar>();
    ++r.injected[fault_super_twisting];
  }
  SlidingModeController<Scalar> ctl(nominal.cast<Scalar>(), smc);
  const Reference<double> ref = draw_reference(d, r);
  ClosedLoopSpec<double> spec;
  spec.loop = {0.0, 1e-3, updates - 1, 1};  // one update per physics step at 1 kHz
  spec.initial_state = draw_initial_state(d, r, config.vehicle);
  const int failed_rotor = d.chance(0.2) ? d.index(4) : -1;
  const bool stuck_full = failed_rotor >= 0 && d.chance(0.3);
  if (failed_rotor >= 0) ++r.injected[stuck_full ? fault_rotor_stuck_full : fault_rotor_failure];
  const double fault_rate = d.uniform(0.0, 0.05);

  InjectedFaults faults;
  const auto measure = [&](std::int64_t, double, const PlantState<double>& state) {
    return corrupt_measurement(d, r, fault_rate, state, faults);
  };
  FaultInjectingController<Scalar> attacked(ctl, d, r, faults, fault_rate, failed_rotor, stuck_full, index);
  Plant<double> plant(config);
  const auto gusts = [&](const Tick<double, Scalar>& tick) {
    if (tick.step % 250 == 0 && d.chance(0.3)) {
      plant.set_wind_force(Vector3<double>(d.uniform(-3, 3), d.uniform(-3, 3), d.uniform(-1, 1)));
      ++r.injected[fault_gust];
    }
  };
  simulate_closed_loop(spec, plant, attacked, ref, measure, gusts);
}

}  // namespace

const char* check_name(int c) {
  static const char* const names[] = {"output finite",
                                      "thrust in [0, 4 F_max]",
                                      "torques within reach",
                                      "rotor speeds in [0, w_max]",
                                      "voltages in [0, V_max]",
                                      "desired tilt <= max_tilt",
                                      "status names a non-finite state",
                                      "status names an out-of-range state",
                                      "status names a bad setpoint",
                                      "status names a bad dt",
                                      "status names a bad rotor speed reading"};
  return c >= 0 && c < check_count ? names[c] : "?";
}

const char* fault_name(int f) {
  static const char* const names[] = {"NaN in a state channel",
                                      "infinity in a state channel",
                                      "huge state value",
                                      "tiny state value",
                                      "sensor spike",
                                      "NaN setpoint",
                                      "invalid dt",
                                      "dt jitter",
                                      "rotor failed off (scenarios)",
                                      "rotor stuck at full (scenarios)",
                                      "mass/inertia mismatch (scenarios)",
                                      "gust",
                                      "tilt near or past 90 deg (scenarios)",
                                      "inverted start (scenarios)",
                                      "yaw reference of many turns (scenarios)",
                                      "float controller (scenarios)",
                                      "bad rotor speed reading",
                                      "super-twisting law (scenarios)"};
  return f >= 0 && f < fault_count ? names[f] : "?";
}

void run_campaign_scenario(std::uint64_t seed, std::int64_t index, std::int64_t updates, CampaignResult& r) {
  Random d(splitmix64(seed, std::uint64_t(index)));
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
