// Any quadrotor: airframes, rotor models, rotor aerodynamics, designed gains and the tracking
// envelope, each against a closed form or a second formulation.
#include <catch2/catch.hpp>

#include <cmath>

#include <quadsmc/quadsmc.hpp>

#include "support.hpp"

using namespace quadsmc;

namespace {

VehicleParams<double> with_layout(VehicleParams<double> v, AirframeLayout layout) {
  v.airframe.layout = layout;
  return v;
}

// A vehicle of the plus layout given rotor by rotor: the generic allocation, not the closed form.
VehicleParams<double> plus_as_custom(const VehicleParams<double>& plus) {
  VehicleParams<double> v = plus;
  v.airframe.layout = AirframeLayout::custom;
  const double l = plus.arm_length;
  v.airframe.rotor_x = Vector4<double>(l, 0, -l, 0);
  v.airframe.rotor_y = Vector4<double>(0, l, 0, -l);
  v.airframe.spin = Vector4<double>(-1, 1, -1, 1);
  return v;
}

struct CircleFlight {
  double rms = 0, max_tilt = 0, saturated_time = 0;  // over t >= 5 s
  std::uint32_t status = 0;
  bool finite = true;
};

// The designed configuration on a rigid-body plant with first-order motors and rotor drag, on a
// 1 m circle at 0.2 Hz (1.26 m/s), 25 s from hover at the circle's start.
CircleFlight fly_circle(const VehicleParams<double>& v, double control_rate, double mass_error = 0,
                        double inertia_error = 0) {
  const SmcConfig<double> config = quadsmc_test::designed_config(v, control_rate);
  PlantConfig<double> pc = quadsmc_test::rigid_first_order_plant(v);
  pc.vehicle.mass *= 1 + mass_error;
  pc.vehicle.inertia *= 1 + inertia_error;
  Plant<double> plant(pc);
  SlidingModeController<double> controller(v, config);
  REQUIRE(controller.config_error() == nullptr);
  const Reference<double> ref = quadsmc_test::designed_circle();
  ClosedLoopSpec<double> spec_loop;
  REQUIRE(quadsmc_test::circle_flight_spec(pc.vehicle, ref, control_rate, spec_loop) == LoopConfigError::none);
  CircleFlight f;
  TrackingError<double> tracking(5.0);  // as quad_sim measures it
  const auto observe = [&](const Tick<double>& t) {
    f.finite = f.finite && all_finite(t.state);
    tracking(t);
    if (t.time >= 5 && t.control_tick) {
      if (t.control.status & status_mixer_saturated_mask) f.saturated_time += 1.0 / control_rate;
      f.status |= t.control.status;
    }
    return f.finite;
  };
  simulate_closed_loop(spec_loop, plant, controller, ref, PerfectMeasurement<double>{}, observe);
  REQUIRE(tracking.samples() == 20001);  // every physics step of t = 5 s to 25 s
  f.rms = tracking.rms_position();
  f.max_tilt = tracking.max_tilt();
  return f;
}

}  // namespace

TEST_CASE("The X layout's wrench is the closed form of its rotor positions", "[airframe]") {
  const VehicleParams<double> v = presets::crazyflie<double>();
  const Vector4<double> w(1500, 1600, 1700, 1800);
  const RotorWrench<double> wrench = rotor_wrench(v, w);
  const double kf = v.rotor.thrust_coeff, kd = v.rotor.drag_coeff, d = v.arm_length / std::sqrt(2.0);
  Vector4<double> f;
  for (int i = 0; i < 4; ++i) f[i] = kf * w[i] * w[i];
  // rotor 1 front right, 2 back right, 3 back left, 4 front left; 1 and 3 counter-clockwise seen
  // from above, so their reaction torque is along -z (crazyflie-firmware's M1 to M4)
  CHECK(wrench.thrust == Approx(f.sum()).epsilon(1e-14));
  CHECK(wrench.torque[0] == Approx(d * (-f[0] - f[1] + f[2] + f[3])).epsilon(1e-12));
  CHECK(wrench.torque[1] == Approx(d * (-f[0] + f[1] + f[2] - f[3])).epsilon(1e-12));
  CHECK(wrench.torque[2] == Approx(kd * (-w[0] * w[0] + w[1] * w[1] - w[2] * w[2] + w[3] * w[3])).epsilon(1e-12));
}

TEST_CASE("The allocation inverts the wrench on the plus, X and a given airframe", "[airframe][mixer]") {
  VehicleParams<double> skewed = plus_as_custom(presets::paper<double>());
  skewed.airframe.rotor_x = Vector4<double>(0.21, 0.02, -0.19, -0.01);  // a bent frame
  skewed.airframe.thrust_scale = Vector4<double>(1.0, 0.97, 1.02, 1.0);
  for (const VehicleParams<double>& v :
       {presets::paper<double>(), with_layout(presets::paper<double>(), AirframeLayout::x),
        presets::crazyflie<double>(), presets::hummingbird<double>(), skewed}) {
    REQUIRE(validate(v) == nullptr);
    const MixerConstants<double> c = MixerConstants<double>::from(v);
    const double hover = v.mass * v.gravity;
    const Vector3<double> torque(0.05 * c.torque_max[0], -0.03 * c.torque_max[1], 0.1 * c.torque_max[2]);
    const MixerOutput<double> out = mix(c, hover, torque);
    CHECK(out.saturation == mixer_ok);
    const RotorWrench<double> produced = rotor_wrench(v, out.rotor_speed);
    CHECK(produced.thrust == Approx(hover).epsilon(1e-9));
    for (int i = 0; i < 3; ++i) CHECK(produced.torque[i] == Approx(torque[i]).margin(1e-9 * c.torque_max[i]));
  }
}

TEST_CASE("On the plus layout the generic allocation equals the paper's closed form", "[mixer]") {
  const VehicleParams<double> plus = presets::paper<double>();
  const MixerConstants<double> closed = MixerConstants<double>::from(plus);
  const MixerConstants<double> generic = MixerConstants<double>::from(plus_as_custom(plus));
  REQUIRE(closed.paper_plus);
  REQUIRE_FALSE(generic.paper_plus);
  Random random(11);
  int saturated = 0;
  for (int n = 0; n < 2000; ++n) {
    // requests inside and well beyond the rotors' range, so that every priority acts
    const double thrust = random.uniform(-2, 30);
    const Vector3<double> torque(random.uniform(-1.5, 1.5) * closed.roll_pitch_max,
                                 random.uniform(-1.5, 1.5) * closed.roll_pitch_max,
                                 random.uniform(-2, 2) * closed.yaw_max);
    const MixerOutput<double> a = allocate(closed, thrust, torque), b = allocate(generic, thrust, torque);
    saturated += a.saturation != mixer_ok;
    CHECK(a.saturation == b.saturation);
    for (int i = 0; i < 4; ++i) CHECK(a.rotor_force[i] == Approx(b.rotor_force[i]).margin(1e-9 * closed.force_max));
  }
  CHECK(saturated > 500);  // the priorities were exercised
}

TEST_CASE("The mixer never gives a negative force and keeps roll and pitch first on the X layout", "[mixer]") {
  const VehicleParams<double> v = presets::crazyflie<double>();
  const MixerConstants<double> c = MixerConstants<double>::from(v);
  // little thrust, a large roll: the collective rises to keep the roll torque
  const MixerOutput<double> low = mix(c, 0.01, Vector3<double>(0.5 * c.torque_max[0], 0, 0));
  CHECK((low.saturation & mixer_thrust_clipped) != 0);
  CHECK(low.wrench.torque[0] == Approx(0.5 * c.torque_max[0]).epsilon(1e-9));
  CHECK(low.rotor_force.minCoeff() >= 0.0);
  // a yaw request beyond the room left is scaled, roll and thrust kept
  const double hover = v.mass * v.gravity;
  const MixerOutput<double> yaw = mix(c, hover, Vector3<double>(0.2 * c.torque_max[0], 0, 5 * c.torque_max[2]));
  CHECK((yaw.saturation & mixer_yaw_scaled) != 0);
  CHECK(yaw.wrench.thrust == Approx(hover).epsilon(1e-9));
  CHECK(yaw.wrench.torque[0] == Approx(0.2 * c.torque_max[0]).epsilon(1e-9));
  CHECK(yaw.rotor_force.maxCoeff() <= c.rotor_force_max.maxCoeff() * (1 + 1e-12));
}

TEST_CASE("An airframe that cannot fly is refused", "[airframe]") {
  VehicleParams<double> v = plus_as_custom(presets::paper<double>());
  v.airframe.rotor_x = Vector4<double>(0.2, 0.2, 0.2, 0.2);  // every rotor ahead of the centre of mass
  v.airframe.rotor_y = Vector4<double>(0.1, -0.1, 0.1, -0.1);
  REQUIRE(validate(v) != nullptr);
  CHECK(std::string(validate(v)).find("airframe") != std::string::npos);
  v = plus_as_custom(presets::paper<double>());
  v.airframe.spin = Vector4<double>(1, 1, 1, 1);  // no yaw authority
  CHECK(std::string(validate(v)).find("singular") != std::string::npos);
  v = plus_as_custom(presets::paper<double>());
  v.airframe.spin[0] = 0.5;
  CHECK(std::string(validate(v)) == "airframe.spin components must be +1 or -1");
}

TEST_CASE("A vehicle that cannot hover or whose rotors are nearly collinear is refused, at any scale", "[airframe]") {
  // nearly collinear hubs: a spread across their line of 1/20 of that along it, in metres and
  // in kilometres alike (the allocation's determinant test alone depends on the size)
  for (const double scale : {1.0, 1e3}) {
    VehicleParams<double> v = plus_as_custom(presets::paper<double>());
    v.arm_length *= scale;
    v.airframe.rotor_x = Vector4<double>(0.2, 0.01, -0.2, -0.01) * scale;
    v.airframe.rotor_y = Vector4<double>(0.01, 0.005, -0.01, -0.005) * scale;
    INFO("scale " << scale);
    REQUIRE(validate(v) != nullptr);
    CHECK(std::string(validate(v)).find("nearly collinear") != std::string::npos);
    v.airframe.rotor_y = Vector4<double>(0.0, 0.2, 0.0, -0.2) * scale;  // the plus again
    CHECK(validate(v) == nullptr);
  }
  // an idle speed at or above the hover speed
  VehicleParams<double> cf = presets::crazyflie<double>();
  cf.rotor.speed_min = hover_rotor_speed(cf) * 1.01;
  REQUIRE(validate(cf) != nullptr);
  CHECK(std::string(validate(cf)).find("rotor.speed_min is at or above a rotor's hover speed") != std::string::npos);
  cf.rotor.speed_min = hover_rotor_speed(cf) * 0.99;
  CHECK(validate(cf) == nullptr);
  // one rotor too weak for its share of a level hover, though the four together lift the vehicle
  cf = presets::crazyflie<double>();
  const double lift_ratio = 4 * max_rotor_force(cf.rotor) / (cf.mass * cf.gravity);  // about 2
  cf.airframe.thrust_scale[0] = cf.airframe.drag_scale[0] = 0.9 / lift_ratio;        // a smaller propeller
  REQUIRE(cf.airframe.thrust_scale.sum() * max_rotor_force(cf.rotor) > cf.mass * cf.gravity);
  REQUIRE(validate(cf) != nullptr);
  CHECK(std::string(validate(cf)).find("cannot give its share of a level hover") != std::string::npos);
  cf.airframe.thrust_scale[0] = cf.airframe.drag_scale[0] = 1.1 / lift_ratio;
  CHECK(validate(cf) == nullptr);
}

TEST_CASE("The design refuses what it cannot fly, naming the rule, and designs nothing init refuses", "[design]") {
  const VehicleParams<double> cf = presets::crazyflie<double>();
  DesignSpec<double> spec;
  CHECK(design_problem(cf, spec) == nullptr);
  // the floor of 3 rad/s: a 1 m circle tracks at 8.7 mm at 10 Hz (pi rad/s) and is lost at 8 Hz
  spec.control_rate = 9.0;
  CHECK(std::string(design_problem(cf, spec)).find("control rate of at least 9.55 Hz") != std::string::npos);
  spec.control_rate = 10.0;
  CHECK(design_problem(cf, spec) == nullptr);
  spec.control_rate = 500.0;
  VehicleParams<double> slow = cf;
  slow.rotor.time_constant = 0.2;  // 0.15 s tracks at 8 mm, 0.3 s at 58 mm, 1 s at 1.3 m
  CHECK(std::string(design_problem(slow, spec)).find("time_constant at most 0.167 s") != std::string::npos);
  slow.rotor.time_constant = 0.15;
  CHECK(design_problem(slow, spec) == nullptr);
  DesignSpec<double> windy = spec;
  windy.budget.wind_speed = 50.0;
  CHECK(std::string(design_problem(cf, windy)).find("wind budget") != std::string::npos);
  windy.budget.wind_speed = 5.0;
  CHECK(design_problem(cf, windy) == nullptr);
  DesignSpec<double> none = spec;
  none.budget = {0.0, 0.0, 0.0};
  REQUIRE(design_problem(cf, none) != nullptr);
  CHECK(std::string(design_problem(cf, none)).find("no switching gain") != std::string::npos);
  CHECK(validate(design_config(cf, none)) != nullptr);  // what the design would give: init refuses it
  // whatever it accepts, init accepts: every preset over rates and budgets
  for (const VehicleParams<double>& v : {cf, presets::hummingbird<double>(), presets::paper<double>()}) {
    for (const double rate : {10.0, 100.0, 1000.0}) {
      for (const double budget : {0.01, 0.3, 0.8}) {
        DesignSpec<double> s;
        s.control_rate = rate;
        s.budget = {budget, budget, 2.0 * budget};
        if (design_problem(v, s) != nullptr) continue;
        INFO("rate " << rate << ", budget " << budget);
        CHECK(validate(design_config(v, s)) == nullptr);
        CHECK(check_design(v, design_config(v, s), s) == nullptr);
      }
    }
  }
}

TEST_CASE("A first-order rotor follows its command as 1 - exp(-t/tau)", "[rotors]") {
  PlantConfig<double> pc;
  pc.vehicle = presets::crazyflie<double>();
  pc.model = PlantModel::rigid_body;
  pc.rotors = RotorModel::first_order;
  REQUIRE(validate(pc) == nullptr);
  const Plant<double> plant(pc);
  PlantState<double> x = hover_state(pc.vehicle, Vector3<double>(0, 0, 1));
  const double w0 = x[StateIndex::rotor_speed_0], target = 2000, tau = pc.vehicle.rotor.time_constant;
  ActuatorCommand<double> cmd;
  cmd.rotor_speed.setConstant(target);
  const double dt = 1e-3;
  const auto f = [&](double, const PlantState<double>& s) { return plant.derivative(s, cmd); };
  for (int k = 0; k < 100; ++k) x = rk4_step(f, double(k) * dt, x, dt);
  const double expected = target + (w0 - target) * std::exp(-0.1 / tau);
  CHECK(x[StateIndex::rotor_speed_0] == Approx(expected).epsilon(1e-9));
  // a command beyond speed_max is held at speed_max
  cmd.rotor_speed.setConstant(1e6);
  CHECK(plant.derivative(x, cmd)[StateIndex::rotor_speed_0] ==
        Approx((pc.vehicle.rotor.speed_max - x[StateIndex::rotor_speed_0]) / tau).epsilon(1e-12));
}

TEST_CASE("A DC plant needs a DC motor and a first-order plant a time constant", "[rotors]") {
  PlantConfig<double> pc;
  pc.vehicle = presets::crazyflie<double>();
  pc.rotors = RotorModel::dc_motor;
  CHECK(std::string(validate(pc)).find("DC-motor") != std::string::npos);
  pc.vehicle = presets::paper<double>();
  pc.rotors = RotorModel::first_order;
  CHECK(std::string(validate(pc)).find("time constant") != std::string::npos);
  VehicleParams<double> v = presets::crazyflie<double>();
  v.rotor.time_constant = 0;
  CHECK(std::string(validate(v)) == "rotor.time_constant must be in (0, 10] s");
}

TEST_CASE("Rotor drag and inflow match their closed forms", "[aerodynamics]") {
  PlantConfig<double> pc;
  pc.vehicle = presets::crazyflie<double>();
  pc.vehicle.airframe.rotor_height = 0.01;
  pc.model = PlantModel::rigid_body;
  pc.rotors = RotorModel::ideal;
  pc.aerodynamic_friction = false;
  pc.gyroscopic = false;
  const VehicleParams<double>& v = pc.vehicle;
  const double w = 1600, m = v.mass, ch = v.rotor.rotor_drag_coeff, cz = v.rotor.inflow_coeff;
  ActuatorCommand<double> cmd;
  cmd.rotor_speed.setConstant(w);
  const double thrust = 4 * v.rotor.thrust_coeff * w * w;

  SECTION("level flight at constant speed: H-force -4 c_h w v") {
    const Plant<double> plant(pc);
    PlantState<double> x = hover_state(v, Vector3<double>(0, 0, 1));
    x[StateIndex::x_dot] = 2.0;
    const PlantState<double> d = plant.derivative(x, cmd);
    CHECK(d[StateIndex::x_dot] == Approx(-4 * ch * w * 2.0 / m).epsilon(1e-12));
    CHECK(d[StateIndex::z_dot] == Approx(thrust / m - v.gravity).epsilon(1e-12));
    // the H-forces act 10 mm above the centre of mass: tau_y = h F_x, nose up (theta < 0 in FLU)
    CHECK(d[StateIndex::theta_dot] == Approx(-0.01 * 4 * ch * w * 2.0 / v.inertia[1]).epsilon(1e-9));
  }
  SECTION("wind is air-relative velocity: hovering in a 2 m/s wind is flying at -2 m/s") {
    pc.wind_velocity = Vector3<double>(2, 0, 0);
    const Plant<double> plant(pc);
    const PlantState<double> x = hover_state(v, Vector3<double>(0, 0, 1));
    CHECK(plant.derivative(x, cmd)[StateIndex::x_dot] == Approx(4 * ch * w * 2.0 / m).epsilon(1e-12));
  }
  SECTION("pure climb: thrust kf w^2 - c_z w v_z per rotor") {
    const Plant<double> plant(pc);
    PlantState<double> x = hover_state(v, Vector3<double>(0, 0, 1));
    x[StateIndex::z_dot] = 1.5;
    CHECK(plant.derivative(x, cmd)[StateIndex::z_dot] ==
          Approx((thrust - 4 * cz * w * 1.5) / m - v.gravity).epsilon(1e-12));
  }
  SECTION("pure roll rate: inflow damps it by c_z w p sum y_i^2, the H-forces by 4 c_h w p h^2") {
    const Plant<double> plant(pc);
    PlantState<double> x = hover_state(v, Vector3<double>(0, 0, 1));
    const double p = 3.0, h = 0.01, y2 = 4 * v.arm_length * v.arm_length / 2;  // X: y_i^2 = l^2 / 2
    x[StateIndex::phi_dot] = p;
    const double torque = -cz * w * p * y2 - 4 * ch * w * p * h * h;
    CHECK(plant.derivative(x, cmd)[StateIndex::phi_dot] == Approx(torque / v.inertia[0]).epsilon(1e-9));
  }
  SECTION("each term can be switched off") {
    pc.aerodynamics.rotor_drag = false;
    pc.aerodynamics.inflow = false;
    const Plant<double> plant(pc);
    PlantState<double> x = hover_state(v, Vector3<double>(0, 0, 1));
    x[StateIndex::x_dot] = 2.0;
    x[StateIndex::z_dot] = 1.5;
    const PlantState<double> d = plant.derivative(x, cmd);
    CHECK(std::abs(d[StateIndex::x_dot]) < 1e-300);
    CHECK(d[StateIndex::z_dot] == Approx(thrust / m - v.gravity).epsilon(1e-12));
  }
}

TEST_CASE("The designed configuration passes its own check and a broken one names the rule", "[design]") {
  const VehicleParams<double> v = presets::crazyflie<double>();
  DesignSpec<double> spec;
  spec.control_rate = 500;
  SmcConfig<double> c = design_config(v, spec);
  CHECK(check_design(v, c, spec) == nullptr);
  const LoopBandwidths<double> w = loop_bandwidths(v, c, spec.control_rate);
  CHECK(w.attitude == Approx(0.5 / v.rotor.time_constant));
  CHECK(w.position * 2.33 <= w.attitude * 1.0001);

  SmcConfig<double> fast = c;
  fast.gains.lambda[Channel::theta] *= 2;
  fast.gains.lambda[Channel::phi] *= 2;
  fast.gains.boundary_layer[Channel::theta] /= 2;
  fast.gains.boundary_layer[Channel::phi] /= 2;
  CHECK(std::string(check_design(v, fast, spec)).find("motor bandwidth") != std::string::npos);
  DesignSpec<double> slow = spec;
  slow.control_rate = 15;
  CHECK(std::string(check_design(v, c, slow)).find("Nyquist") != std::string::npos);
  SmcConfig<double> yaw = c;
  yaw.gains.k[Channel::psi] *= 10;
  yaw.gains.boundary_layer[Channel::psi] *= 10;
  CHECK(std::string(check_design(v, yaw, spec)).find("yaw authority") != std::string::npos);
  // the paper's gains on the Crazyflie: the position loop is too slow for the command filter
  CHECK(check_design(v, presets::paper_config<double>(AttitudeExtraction::rigid_body), spec) != nullptr);
}

// Measured (25 s circle, error over t > 5 s): Crazyflie 3.5 mm at 100 Hz and 3.9 mm at 500 Hz,
// the larger vehicle 3.7 mm and 3.9 mm; no saturation.
TEST_CASE("Designed gains fly the 1 m circle at 1.26 m/s on the Crazyflie and the larger preset", "[design][flight]") {
  for (const double rate : {100.0, 500.0}) {
    for (const VehicleParams<double>& v : {presets::crazyflie<double>(), presets::hummingbird<double>()}) {
      const CircleFlight f = fly_circle(v, rate);
      INFO("rate " << rate << " Hz, mass " << v.mass << " kg: RMS " << f.rms << " m");
      CHECK(f.finite);
      CHECK(f.rms < 8e-3);
      CHECK(f.max_tilt < 0.2);  // 11.5 degrees
      CHECK_FALSE(f.saturated_time > 0.0);
      CHECK((f.status & status_tracking_lost) == 0);
    }
  }
}

// Measured at 100 Hz: 2.7 to 6.7 mm RMS over the four corners of mass +-50 %, inertia +-30 %.
TEST_CASE("Every corner of the uncertainty budget stays bounded", "[design][flight]") {
  for (const VehicleParams<double>& v : {presets::crazyflie<double>(), presets::hummingbird<double>()}) {
    for (const double mass : {-0.5, 0.5}) {
      for (const double inertia : {-0.3, 0.3}) {
        const CircleFlight f = fly_circle(v, 100, mass, inertia);
        INFO("mass " << v.mass << " kg, mass error " << mass << ", inertia error " << inertia << ": RMS " << f.rms);
        CHECK(f.finite);
        CHECK(f.rms < 25e-3);
        CHECK((f.status & status_tracking_lost) == 0);
      }
    }
  }
}

TEST_CASE("A mass error beyond what the rotors lift ends in tracking lost", "[design][flight]") {
  const CircleFlight f = fly_circle(presets::crazyflie<double>(), 500, 1.5);  // 2.5 x the mass, thrust-to-weight 0.9
  CHECK((f.status & status_tracking_lost) != 0);
}

TEST_CASE("Designed gains recover from a tilt and offsets, and fly a 1 m step", "[design][flight]") {
  for (const VehicleParams<double>& v : {presets::crazyflie<double>(), presets::hummingbird<double>()}) {
    DesignSpec<double> spec;
    spec.control_rate = 500;
    const SmcConfig<double> config = design_config(v, spec);
    PlantConfig<double> pc;
    pc.vehicle = v;
    pc.model = PlantModel::rigid_body;
    pc.rotors = RotorModel::first_order;
    for (const bool step : {false, true}) {
      Plant<double> plant(pc);
      SlidingModeController<double> controller(v, config);
      Reference<double> ref;
      ref.path.kind = step ? PathKind::step : PathKind::hover;
      ref.path.step_offset = Vector3<double>(1, 0, 0);
      ref.path.step_time = 1;
      ClosedLoopSpec<double> loop;
      REQUIRE(make_loop_config(0.0, 1e-3, 1.0 / 500, 8.0, loop.loop) == LoopConfigError::none);
      loop.initial_state = hover_state(v, Vector3<double>(step ? 0.0 : 0.1, step ? 0.0 : -0.1, step ? 1.0 : 1.1));
      if (!step) loop.initial_state[StateIndex::phi] = 0.2;
      double max_tilt = 0;
      const auto observe = [&](const Tick<double>& t) {
        max_tilt = std::max(max_tilt, std::abs(t.state[StateIndex::phi]) + std::abs(t.state[StateIndex::theta]));
      };
      const auto r = simulate_closed_loop(loop, plant, controller, ref, PerfectMeasurement<double>{}, observe);
      const Vector3<double> error = ref(8.0).position - position(r.final_state);
      INFO((step ? "step" : "recovery") << " of the " << v.mass << " kg preset: final error " << error.norm()
                                        << " m, max tilt " << max_tilt);
      CHECK(error.norm() < 2e-3);  // measured 0.6 mm after the step, 0.02 mm after the recovery
      CHECK(max_tilt < 0.9);       // |phi| + |theta|, measured 0.66 rad in the step
    }
  }
}

TEST_CASE("The controller flags a flight that leaves the tracking envelope", "[status]") {
  const VehicleParams<double> v = presets::crazyflie<double>();
  SmcConfig<double> c = presets::crazyflie_config<double>(500);
  SlidingModeController<double> controller(v, c);
  Setpoint<double> sp;
  sp.position = Vector3<double>(0, 0, 1);
  BodyState<double> x = BodyState<double>::Zero();
  x[StateIndex::z] = 1 + 0.99 * c.limits.max_tracking_error;
  CHECK((controller.update(x, sp, 2e-3).status & status_tracking_lost) == 0);
  x[StateIndex::z] = 1 + 1.01 * c.limits.max_tracking_error;
  CHECK((controller.update(x, sp, 2e-3).status & status_tracking_lost) != 0);
  x[StateIndex::z] = 1;
  x[StateIndex::phi] = 1.01 * c.limits.max_tracking_tilt;
  CHECK((controller.update(x, sp, 2e-3).status & status_tracking_lost) != 0);
}

TEST_CASE("Every preset flies a hover with its default configuration", "[presets]") {
  struct Case {
    VehicleParams<double> vehicle;
    SmcConfig<double> config;
    PlantModel model;
    RotorModel rotors;
  };
  for (const Case& k :
       {Case{presets::paper<double>(), presets::paper_config<double>(), PlantModel::paper, RotorModel::dc_motor},
        Case{presets::crazyflie<double>(), presets::crazyflie_config<double>(), PlantModel::rigid_body,
             RotorModel::first_order},
        Case{presets::hummingbird<double>(), presets::hummingbird_config<double>(), PlantModel::rigid_body,
             RotorModel::first_order}}) {
    PlantConfig<double> pc;
    pc.vehicle = k.vehicle;
    pc.model = k.model;
    pc.rotors = k.rotors;
    Plant<double> plant(pc);
    SlidingModeController<double> controller(k.vehicle, k.config);
    REQUIRE(controller.config_error() == nullptr);
    Reference<double> ref;
    ref.path.kind = PathKind::hover;
    ClosedLoopSpec<double> loop;
    REQUIRE(make_loop_config(0.0, 1e-3, 2e-3, 10.0, loop.loop) == LoopConfigError::none);
    loop.initial_state = hover_state(k.vehicle, Vector3<double>(0.3, -0.2, 0.5));
    const auto r = simulate_closed_loop(loop, plant, controller, ref, PerfectMeasurement<double>{});
    INFO("preset of mass " << k.vehicle.mass << " kg");
    CHECK((ref(10.0).position - position(r.final_state)).norm() < 0.02);
  }
}

TEST_CASE("The motor command follows the documented thrust curve", "[motor_command]") {
  VehicleParams<double> v = presets::crazyflie<double>();
  for (const double a : {0.0, 0.4, 1.0}) {
    v.rotor.thrust_curve = a;
    SlidingModeController<double> controller(v, presets::crazyflie_config<double>(500));
    Setpoint<double> sp;
    sp.position = Vector3<double>(0, 0, 1);
    BodyState<double> x = BodyState<double>::Zero();
    x[StateIndex::z] = 1;
    const ControlOutput<double> out = controller.update(x, sp, 2e-3);
    const double force_max = v.rotor.thrust_coeff * v.rotor.speed_max * v.rotor.speed_max;
    for (int i = 0; i < 4; ++i) {
      const double u = out.motor_command[i];
      const double force = v.rotor.thrust_coeff * out.rotor_speed[i] * out.rotor_speed[i];
      CHECK((1 - a) * u + a * u * u == Approx(force / force_max).epsilon(1e-9));
      CHECK(std::abs(out.voltage[i]) < 1e-300);  // no DC-motor model
    }
  }
}

TEST_CASE("In float the motor command follows the thrust curve for every a, down to denormal ones", "[motor_command]") {
  // the root (sqrt((1 - a)^2 + 4 a f) - (1 - a)) / (2 a) gave 0 for a < 1e-7 and NaN for a denormal a
  VehicleParams<float> v = presets::crazyflie<float>();
  for (const float a : {0.0f, 1e-40f, 1e-30f, 1e-9f, 1e-7f, 1e-4f, 0.4f, 0.999999f}) {
    v.rotor.thrust_curve = a;
    SlidingModeController<float> controller(v, presets::crazyflie_config<float>(500.0f));
    REQUIRE(controller.config_error() == nullptr);
    Setpoint<float> sp;
    sp.position = Vector3<float>(0, 0, 1);
    BodyState<float> x = BodyState<float>::Zero();
    x[StateIndex::z] = 1;
    const ControlOutput<float> out = controller.update(x, sp, 2e-3f);
    const float force_max = v.rotor.thrust_coeff * v.rotor.speed_max * v.rotor.speed_max;
    for (int i = 0; i < 4; ++i) {
      const float u = out.motor_command[i];
      const float f = v.rotor.thrust_coeff * out.rotor_speed[i] * out.rotor_speed[i] / force_max;
      INFO("a = " << a << ", u = " << u << ", F / F_max = " << f);
      REQUIRE(std::isfinite(u));
      CHECK(f > 0.05f);  // a hover: the command is far from 0
      CHECK(std::abs((1 - a) * u + a * u * u - f) < 4e-7f);
    }
  }
}
