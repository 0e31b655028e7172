// Seeded fault campaign: many random scenarios that attack the controller (extreme and
// inverted attitudes, huge and tiny values, NaN and infinity in single channels, sensor
// spikes, rotor failure, bad rotor speed readings, mass and inertia mismatch, gusts, dt
// jitter, yaw references of many turns). Over every update the outputs must be finite and inside their bounds, and the
// status must name each injected input fault.
#pragma once

#include <array>
#include <cstdint>
#include <string>

namespace quadsmc::sim {

struct CampaignSpec {
  std::int64_t scenarios = 1000;
  std::int64_t updates = 2000;  // per scenario, at 1 kHz
  std::uint64_t seed = 1;
  unsigned threads = 0;  // 0: every core
};

enum CampaignCheck : int {
  check_output_finite,
  check_thrust_bound,
  check_torque_bound,
  check_rotor_speed_bound,
  check_voltage_bound,
  check_desired_tilt_bound,
  check_status_names_nonfinite_state,
  check_status_names_out_of_range_state,
  check_status_names_bad_setpoint,
  check_status_names_bad_dt,
  check_status_names_bad_rotor_speed,
  check_count
};

enum CampaignFault : int {
  fault_nan_state,
  fault_inf_state,
  fault_huge_state,
  fault_tiny_state,
  fault_spike,
  fault_nan_setpoint,
  fault_bad_dt,
  fault_dt_jitter,
  fault_rotor_failure,
  fault_rotor_stuck_full,
  fault_mismatch,
  fault_gust,
  fault_extreme_attitude,
  fault_inverted,
  fault_many_turns_yaw,
  fault_float_controller,
  fault_bad_rotor_speed,
  fault_super_twisting,
  fault_count
};

struct CampaignResult {
  std::int64_t scenarios = 0, updates = 0;
  std::array<std::int64_t, check_count> violations{};  // updates that broke each check
  std::array<std::int64_t, fault_count> injected{};    // updates (or scenarios) with each fault
  std::int64_t first_failing_scenario = -1;
  std::string first_failure;  // what broke first, for a reproduction
};

CampaignResult run_campaign(const CampaignSpec& spec);

/// Runs one scenario (index within the campaign of `seed`) and adds to `r`.
void run_campaign_scenario(std::uint64_t seed, std::int64_t index, std::int64_t updates, CampaignResult& r);

const char* check_name(int check);
const char* fault_name(int fault);

}  // namespace quadsmc::sim
