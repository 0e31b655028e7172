// quad_sim's settings, read from the command line and the TOML parameter file through one table
// of options (option_table.hpp), so that they, --help and the CSV's provenance cannot disagree.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include <quadsmc/quadsmc.hpp>

#include "io/errors.hpp"
#include "io/text.hpp"

namespace quadsmc::sim {

using Vec3 = Vector3<double>;

enum class TrajectoryKind { hover, step, circle, helix, figure8, waypoints };

/// The scalar a flight's plant, controller and RK4 compute in.
enum class Precision : std::uint8_t {
  double_precision,
  single_precision,  // float, as a flight controller's firmware computes
};

/// How a batch or a campaign integrates its flights' plants; each flight's result is the same.
enum class Engine : std::uint8_t {
  automatic,  // the widest SIMD lanes this processor has
  scalar,     // one flight at a time
  sse2,       // packets of 2 flights
  avx2,       // packets of 4 flights
};

/// Which controller flies: quadsmc's sliding-mode controller, or the geometric baseline.
enum class ControllerKind {
  sliding_mode,  // SlidingModeController with --law
  geometric,     // GeometricController (Lee et al. 2010)
  pid,           // PidController (crazyflie-firmware's controller_pid structure)
};

/// What flies: one flight's path, plant, vehicle and controller, initial state, measurement
/// noise, disturbances, and the time its error statistics start. All of it is recorded in the
/// CSV's provenance; a campaign draws and sweeps these fields (through the option table's Option::set_value).
struct Scenario {
  // path and timing
  TrajectoryKind trajectory = TrajectoryKind::circle;
  PathParams<double> path;  // sizes and periods of the analytic paths
  std::vector<Vec3> waypoints = {Vec3(0, 0, 1), Vec3(1, 0, 1), Vec3(1, 1, 1.5), Vec3(0, 1, 1), Vec3(0, 0, 1)};
  double segment_time = 4.0;  // s per waypoint segment
  YawParams<double> yaw;
  double duration = 20.0;  // s
  double dt = 0.001;       // physics step (s)
  Precision precision = Precision::double_precision;
  double control_rate = 0.0;  // Hz; 0: the physics rate 1/dt
  // plant
  PlantModel plant = PlantModel::paper;
  RotorModel rotors = RotorModel::dc_motor;
  bool rotor_feedback = true;
  bool aerodynamic_friction = true;
  bool gyroscopic = true;
  bool rotor_drag = true, inflow = true;
  Vec3 wind_velocity = Vec3::Zero();  // m/s, inertial
  // vehicle and controller (the controller's model of the vehicle; the plant may differ)
  VehicleParams<double> vehicle = presets::paper<double>();
  SmcConfig<double> controller = presets::paper_config<double>();
  ControllerKind controller_kind = ControllerKind::sliding_mode;
  GeometricConfig<double> geometric;           // its gains and jerk feed-forward; its limits are controller.limits
  PidGains<double> pid;                        // the PID's gains (designed by --design-gains); its limits too
  bool extraction_set = false;                 // else chosen from the plant
  std::string vehicle_preset = "paper";        // paper, crazyflie or hummingbird: applied before the vehicle's fields
  bool plant_set = false, rotors_set = false;  // else the preset's (paper: paper plant, DC rotors)
  bool design_gains = false;                   // replace the gains by design_config() (or design_geometric())
  UncertaintyBudget<double> budget;            // for --design-gains and the design check
  // initial state
  Vec3 initial_position = Vec3::Zero();
  Vec3 initial_velocity = Vec3::Zero();
  Vec3 initial_attitude = Vec3::Zero();  // psi, theta, phi (rad)
  // measurement noise (standard deviations) and its seed
  double noise_attitude = 0, noise_rates = 0, noise_position = 0, noise_velocity = 0;
  std::uint64_t seed = 1;
  // disturbances and model mismatch (plant = controller's model scaled by 1 + error)
  Vec3 wind_force = Vec3::Zero();
  Vec3 disturbance_torque = Vec3::Zero();
  double mass_error = 0, inertia_error = 0;
  double rotor_drag_error = 0;  // plant rotor_drag_coeff = vehicle's x (1 + this)
  // the plant's rotor i gives (1 - this_i) of the thrust the controller expects (a weak motor or a
  // damaged propeller), in the vehicle's rotor numbering
  Eigen::Vector4d rotor_thrust_loss = Eigen::Vector4d::Zero();
  double settle_time = 5.0;  // s, start of the error statistics
};

/// A batch's Monte-Carlo draws around its scenario (recorded): flights > 0 flies a batch.
struct BatchDraws {
  std::int64_t flights = 0;
  double mass_error_sigma = 0, inertia_error_sigma = 0;  // relative
  double wind_sigma = 0;                                 // N, each horizontal wind force component
};

/// How to run and where to write: nothing here changes a flight's numbers.
struct RunSettings {
  std::string out;  // empty: quad_sim_<traj>.csv
  std::int64_t log_every = 1;
  std::string plot_dir;
  std::string animate_gif;     // empty: no animation
  double animate_speed = 1.0;  // flight seconds per second of playback
  bool no_output = false;
  std::string config_file;
  // resource budgets: a run beyond them is refused unless they are raised
  std::int64_t max_steps = 1000000000;   // physics steps of the run (all flights of a batch)
  std::int64_t max_output = 2000000000;  // bytes of CSV, predicted from the rows and their widest form
  std::int64_t threads = 0;              // batch worker threads; 0: every core
  bool progress = false;
  bool resume = false;                // complete a killed batch from its temporary
  Engine engine = Engine::automatic;  // how a batch's flights are integrated (the results do not depend on it)
  // actions
  bool help = false, version = false;
};

/// Everything quad_sim reads from its command line and parameter file.
struct SimOptions {
  Scenario scenario;
  BatchDraws batch;
  RunSettings run;
};

/// Reads the TOML file named by --config (if any), then the command line over it.
/// Throws UsageError.
SimOptions parse_options(const std::vector<std::string>& args);

/// Applies a TOML parameter text (what --config reads); `path` names it in messages.
/// Throws UsageError with the line number.
void apply_config_text(SimOptions& s, const std::string& text, const std::string& path);
/// The same, leaving out the table `skip_section` (a campaign file's [campaign]).
void apply_config_text(SimOptions& s, const std::string& text, const std::string& path,
                       const std::string& skip_section);

/// What parse_options does after reading every option: the scenario's defaults that depend on
/// others (control rate, the preset's plant and rotors, designed gains, the desired-tilt formula).
void finish_scenario(Scenario& s);

/// Every option and its current value as "key = value" lines (TOML syntax).
std::vector<std::string> describe_options(const SimOptions& o);

std::string help_text();
std::string trajectory_name(TrajectoryKind k);
std::string default_output_path(const SimOptions& o);

}  // namespace quadsmc::sim
