// The batch engine's lanes: every kernel built into quad_sim gives each lane the bits of the
// scalar loop's step (sine and cosine beyond the fast range, NaN, every plant structure), and a
// packet of flights ends exactly as the flights flown one by one.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include "flight/flight.hpp"
#include "engine/lanes/pack.hpp"
#include "engine/lanes_engine.hpp"
#include "scenario/options.hpp"
#include "support.hpp"

using namespace quadsmc;
using namespace quadsmc::sim;

namespace {

template <class Scalar>
std::vector<const lanes::Kernel<Scalar>*> kernels_here();
template <>
std::vector<const lanes::Kernel<double>*> kernels_here<double>() {
  std::vector<const lanes::Kernel<double>*> k{lanes::sse2_kernel_double()};
  if (lanes::avx2_kernel_double() && lanes::processor_has_avx2()) k.push_back(lanes::avx2_kernel_double());
  return k;
}
template <>
std::vector<const lanes::Kernel<float>*> kernels_here<float>() {
  std::vector<const lanes::Kernel<float>*> k{lanes::sse2_kernel_float()};
  if (lanes::avx2_kernel_float() && lanes::processor_has_avx2()) k.push_back(lanes::avx2_kernel_float());
  return k;
}

template <class Scalar>
PlantConfig<Scalar> plant_of(int structure) {
  PlantConfig<Scalar> c;
  switch (structure % 5) {
    case 0: c.vehicle = presets::paper<Scalar>(); break;  // paper model, DC motors
    case 1:
      c.vehicle = presets::paper<Scalar>();
      c.model = PlantModel::rigid_body;
      break;
    case 2:
      c.vehicle = presets::crazyflie<Scalar>();
      c.model = PlantModel::rigid_body;
      c.rotors = RotorModel::first_order;
      c.aerodynamics.rotor_drag = c.aerodynamics.inflow = true;
      break;
    case 3:
      c.vehicle = presets::hummingbird<Scalar>();
      c.model = PlantModel::rigid_body;
      c.rotors = RotorModel::ideal;
      c.aerodynamics.rotor_drag = true;
      break;
    default:
      c.vehicle = presets::paper<Scalar>();
      c.model = PlantModel::rigid_body;  // uneven custom airframe
      c.vehicle.airframe.layout = AirframeLayout::custom;
      c.vehicle.airframe.rotor_x = Vector4<Scalar>(Scalar(0.2), Scalar(-0.01), Scalar(-0.21), Scalar(0.02));
      c.vehicle.airframe.rotor_y = Vector4<Scalar>(Scalar(0.01), Scalar(0.2), Scalar(-0.02), Scalar(-0.19));
      c.vehicle.airframe.thrust_scale = Vector4<Scalar>(Scalar(1), Scalar(1.1), Scalar(0.9), Scalar(1));
      break;
  }
  return c;
}

// A random plant of the structure, a random state with angles from level to beyond the fast
// range of the sine, and a random command.
template <class Scalar>
void draw(std::mt19937_64& rng, int structure, PlantConfig<Scalar>& c, PlantState<Scalar>& x,
          ActuatorCommand<Scalar>& u) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const auto r = [&](double scale) { return Scalar(scale * unit(rng)); };
  c = plant_of<Scalar>(structure);
  c.vehicle.mass *= Scalar(1) + r(0.3);
  c.vehicle.inertia *= Scalar(1) + r(0.3);
  c.wind_velocity = Vector3<Scalar>(r(2), r(2), r(0.5));
  c.wind_force = Vector3<Scalar>(r(0.5), r(0.5), r(0.1));
  c.disturbance_torque = Vector3<Scalar>(r(1e-3), r(1e-3), r(1e-4));
  const double speed = double(max_rotor_speed(c.vehicle.rotor));
  for (int i = 0; i < 6; i += 2) x[i] = r(10);                                  // x, y, z
  for (int i = 1; i < 6; i += 2) x[i] = r(3);                                   // velocities
  const double angle_scale[3] = {std::pow(10.0, 3 * unit(rng) + 1), 1.2, 1.2};  // psi up to 1e4 rad
  for (int i = 0; i < 3; ++i) {
    x[6 + 2 * i] = r(angle_scale[i]);
    x[7 + 2 * i] = r(4);
  }
  for (int i = 0; i < 4; ++i) {
    x[StateIndex::rotor_speed_0 + i] = Scalar(speed * (0.5 + 0.5 * unit(rng)));
    u.rotor_speed[i] = Scalar(speed * (0.6 + 0.6 * unit(rng)));
    u.voltage[i] = Scalar(double(c.vehicle.rotor.voltage_max) * (0.6 + 0.6 * unit(rng)));
  }
}

template <class Scalar>
PlantState<Scalar> scalar_step(const PlantConfig<Scalar>& c, const PlantState<Scalar>& x,
                               const ActuatorCommand<Scalar>& u, Scalar dt) {
  const Plant<Scalar> plant(c);
  const auto f = [&](Scalar, const PlantState<Scalar>& y) { return plant.derivative(y, u); };
  return project_plant_state(rk4_step(f, Scalar(0), x, dt));  // sim/loop.hpp's step
}

template <class Scalar>
void check_kernel(const lanes::Kernel<Scalar>& kernel) {
  std::mt19937_64 rng(20261214);
  const int w = kernel.width;
  int lanes_checked = 0, beyond_fast_range = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const int structure = trial % 5;
    std::vector<PlantConfig<Scalar>> config(std::size_t(w), plant_of<Scalar>(structure));
    std::vector<PlantState<Scalar>> x{std::size_t(w)}, expected{std::size_t(w)};
    std::vector<ActuatorCommand<Scalar>> u{std::size_t(w)};
    std::vector<std::vector<Scalar>> values{std::size_t(w)};
    std::vector<const Scalar*> value_of;
    lanes::PlantStructure s;
    const Scalar dt = Scalar(trial % 2 ? 1e-3 : 2.5e-3);
    for (std::size_t i = 0; i < std::size_t(w); ++i) {
      draw(rng, structure, config[i], x[i], u[i]);
      if (trial % 7 == 3 && i == 1) x[i][StateIndex::psi] = Scalar(3e5);  // beyond the fast range
      if (trial % 11 == 5 && i == 0) x[i][StateIndex::theta] = std::numeric_limits<Scalar>::quiet_NaN();
      beyond_fast_range += std::fabs(double(x[i][StateIndex::psi])) > 1e4 ? 1 : 0;
      expected[i] = scalar_step(config[i], x[i], u[i], dt);
      detail::BodyConstants<Scalar> k = detail::BodyConstants<Scalar>::from(config[i].vehicle);
      s = lanes::plant_structure(config[i], k);
      lanes::for_each_value(config[i], k, [&](Scalar& v) { values[i].push_back(v); });
      value_of.push_back(values[i].data());
    }
    const lanes::PacketPlant<Scalar> plant(kernel, s, value_of.data());
    std::vector<Scalar*> state;
    std::vector<const Scalar*> speed, voltage;
    for (std::size_t i = 0; i < std::size_t(w); ++i) {
      state.push_back(x[i].data());
      speed.push_back(u[i].rotor_speed.data());
      voltage.push_back(u[i].voltage.data());
    }
    plant.step(state.data(), speed.data(), voltage.data(), dt);
    for (std::size_t i = 0; i < std::size_t(w); ++i) {
      for (int j = 0; j < StateIndex::plant_size; ++j) {
        INFO(kernel.isa << " x" << w << " trial " << trial << " lane " << i << " state " << j << ": " << double(x[i][j])
                        << " vs " << double(expected[i][j]) << " psi " << double(x[i][StateIndex::psi]) << " theta "
                        << double(x[i][StateIndex::theta]) << " phi " << double(x[i][StateIndex::phi]));
        // a NaN is a NaN: which operand's sign and payload an operation passes on is the
        // compiler's choice of operand order, in scalar code as in packs
        const bool both_nan = std::isnan(x[i][j]) && std::isnan(expected[i][j]);
        REQUIRE((both_nan || quadsmc_test::same_bits(x[i][j], expected[i][j])));
      }
      ++lanes_checked;
    }
  }
  CHECK(lanes_checked == 400 * w);
  CHECK(beyond_fast_range == 57);  // the lanes beyond the fast range were taken
}

Scenario scenario_of(const std::vector<std::string>& args) { return parse_options(args).scenario; }

void check_same_result(const RunResult& a, const RunResult& b) {
  const Summary &s = a.summary, &t = b.summary;
  for (auto [x, y] : {std::pair{s.rms_position, t.rms_position},
                      {s.max_position, t.max_position},
                      {s.rms_yaw, t.rms_yaw},
                      {s.max_yaw, t.max_yaw},
                      {s.mean_thrust, t.mean_thrust},
                      {s.rms_torque, t.rms_torque},
                      {s.thrust_variation_rate, t.thrust_variation_rate},
                      {s.saturation_time, t.saturation_time},
                      {s.tilt_limit_time, t.tilt_limit_time},
                      {s.max_tilt, t.max_tilt},
                      {a.failure_time, b.failure_time}}) {
    CHECK(quadsmc_test::same_bits(x, y));
  }
  CHECK(s.steps == t.steps);
  CHECK(s.error_samples == t.error_samples);
  CHECK(s.fallback_updates == t.fallback_updates);
  CHECK(a.diverged == b.diverged);
  CHECK(a.failure == b.failure);
}

}  // namespace

TEST_CASE("Each lane of a kernel steps the plant to the scalar loop's bits", "[lanes]") {
  for (const auto* kernel : kernels_here<double>()) check_kernel(*kernel);
  for (const auto* kernel : kernels_here<float>()) check_kernel(*kernel);
}

TEST_CASE("The packet plant takes every number of the plant's parameters", "[lanes]") {
  // 81 values: vehicle 12, rotor 14, airframe 21, wind and disturbance 9, reciprocals 4,
  // rotor geometry 21; a number added to these structs must be visited by for_each_value
  PlantConfig<double> c;
  detail::BodyConstants<double> k = detail::BodyConstants<double>::from(c.vehicle = presets::paper<double>());
  int visited = 0;
  lanes::for_each_value(c, k, [&](double&) { ++visited; });
  CHECK(visited == 81);
#if defined(__x86_64__) && EIGEN_MAX_STATIC_ALIGN_BYTES == 16
  // the structs hold those numbers and nothing else but their enums and flags (padded)
  CHECK(sizeof(RotorParams<double>) == 14 * 8 + 8);
  CHECK(sizeof(Airframe<double>) == 16 + 5 * 32 + 16);
  CHECK(sizeof(VehicleParams<double>) == 12 * 8 + sizeof(RotorParams<double>) + 8 + sizeof(Airframe<double>));
  CHECK(sizeof(PlantConfig<double>) == sizeof(VehicleParams<double>) + 8 + 9 * 8);
  CHECK(sizeof(RotorGeometry<double>) == 5 * 32 + 16);
  CHECK(sizeof(detail::BodyConstants<double>) == 4 * 8 + sizeof(RotorGeometry<double>));
#endif
}

TEST_CASE("Sine and cosine on packs have the bits of the scalar functions", "[lanes]") {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  using P = lanes::Pack<double, 4, lanes::isa::host>;
  const double specials[] = {0.0,
                             -0.0,
                             0.7853981633974483,
                             -0.7853981633974483,
                             0.7853981633974484,
                             1e5,
                             -1e5,
                             1.0000000000000002e5,
                             std::numeric_limits<double>::infinity(),
                             std::numeric_limits<double>::quiet_NaN(),
                             1e300,
                             -3.141592653589793};
  std::vector<double> values(std::begin(specials), std::end(specials));
  for (int i = 0; i < 20000; ++i) values.push_back(unit(rng) * std::pow(10.0, 6 * std::fabs(unit(rng)) - 1));
  while (values.size() % 4) values.push_back(0.5);
  for (std::size_t i = 0; i < values.size(); i += 4) {
    const SinCos<P> packed = lanes::sin_cos(P::load(&values[i]));
    for (int lane = 0; lane < 4; ++lane) {
      const SinCos<double> scalar = sin_cos(values[i + std::size_t(lane)]);
      INFO("x = " << values[i + std::size_t(lane)]);
      REQUIRE(quadsmc_test::same_bits(packed.sin[lane], scalar.sin));
      REQUIRE(quadsmc_test::same_bits(packed.cos[lane], scalar.cos));
    }
  }
}

TEST_CASE("A packet of flights ends exactly as the flights flown one by one", "[lanes][sim]") {
  for (const char* precision : {"double", "float"}) {
    std::vector<Scenario> flights;
    const std::vector<std::string> base = {"--traj",  "circle", "--duration",  "3",
                                           "--plant", "rigid",  "--precision", precision};
    for (int i = 0; i < 9; ++i) {
      std::vector<std::string> args = base;
      // flight 2 in a gale: tracking lost, it stops early
      const double wind = i == 2 ? 40.0 : 0.2 * i;
      args.insert(args.end(), {"--mass-error", std::to_string(0.05 * (i - 4)), "--seed", std::to_string(i + 1),
                               "--noise-attitude", "0.002", "--wind", std::to_string(wind) + ",0,0"});
      if (i == 5) args.insert(args.end(), {"--control-rate", "300"});  // not a divisor of 1/dt: refused
      if (i == 7) args.insert(args.end(), {"--dt", "0.0005"});         // another step: flies alone
      flights.push_back(scenario_of(args));
    }
    std::vector<RunResult> one_by_one;
    std::vector<bool> refused;
    for (const Scenario& o : flights) {
      try {
        one_by_one.push_back(run_simulation(o, nullptr));
        refused.push_back(false);
      } catch (const UsageError&) {
        one_by_one.emplace_back();
        refused.push_back(true);
      }
    }
    REQUIRE(one_by_one[2].diverged);
    REQUIRE(one_by_one[2].summary.steps < 3000);
    REQUIRE(refused[5]);
    std::vector<EngineKernels> engines = {{lanes::sse2_kernel_double(), lanes::sse2_kernel_float()}};
    if (lanes::avx2_kernel_double() && lanes::processor_has_avx2()) {
      engines.push_back({lanes::avx2_kernel_double(), lanes::avx2_kernel_float()});
    }
    for (const EngineKernels& engine : engines) {
      const std::size_t width = std::size_t(engine.width(flights[0].precision));
      std::int64_t in_lanes = 0, expected_in_lanes = 0;
      for (std::size_t first = 0; first < flights.size(); first += width) {
        const std::size_t last = std::min(flights.size(), first + width);
        const std::vector<Scenario> packet(flights.begin() + long(first), flights.begin() + long(last));
        const std::vector<PacketFlight> out = fly_packet(engine, packet, in_lanes);
        std::size_t fit = 0;
        for (std::size_t i = first; i < last; ++i) fit += (!refused[i] && i != 7) ? 1u : 0u;
        expected_in_lanes += fit >= 2 ? std::int64_t(fit) : 0;
        for (std::size_t i = first; i < last; ++i) {
          INFO(precision << " " << engine.in_double->isa << " flight " << i);
          CHECK(out[i - first].refused == refused[i]);
          if (!refused[i]) check_same_result(out[i - first].result, one_by_one[i]);
        }
      }
      CHECK(in_lanes == expected_in_lanes);
      CHECK(in_lanes >= 4);
    }
  }
}

TEST_CASE("A flight in float tracks as the same flight in double, to float's rounding", "[lanes][sim]") {
  const std::vector<std::string> args = {"--traj", "circle", "--duration", "20", "--plant", "rigid"};
  std::vector<std::string> in_float = args;
  in_float.insert(in_float.end(), {"--precision", "float"});
  const RunResult d = run_simulation(scenario_of(args), nullptr), f = run_simulation(scenario_of(in_float), nullptr);
  CHECK_FALSE(f.diverged);
  CHECK(f.summary.steps == d.summary.steps);
  // measured: RMS 2.194683 mm in float against 2.194760 mm, max 2.196406 against 2.195555 mm
  CHECK(std::fabs(f.summary.rms_position - d.summary.rms_position) < 1.5e-7);
  CHECK(std::fabs(f.summary.max_position - d.summary.max_position) < 2e-6);
  CHECK(std::fabs(f.summary.rms_position - d.summary.rms_position) > 0.0);  // it did compute in float
}
