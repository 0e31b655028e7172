// The controller's update, the plant derivative and an RK4 step allocate nothing:
// Eigen's run-time malloc check and a counting global operator new both watch.
#define EIGEN_RUNTIME_NO_MALLOC
#include <catch2/catch.hpp>

#include <atomic>
#include <cstdlib>
#include <limits>
#include <new>

#include <quadsmc/quadsmc.hpp>

namespace {
std::atomic<long> g_allocations{0};
}

// The replacements below pair malloc with free on purpose; GCC's heuristic cannot see that.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
#endif

void* operator new(std::size_t size) {
  ++g_allocations;
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

using namespace quadsmc;

TEMPLATE_TEST_CASE("Controller update, plant derivative and RK4 step allocate nothing", "[alloc]", float, double) {
  using Scalar = TestType;
  const VehicleParams<Scalar> v = presets::paper<Scalar>();
  SlidingModeController<Scalar> ctl(v, presets::paper_config<Scalar>(AttitudeExtraction::rigid_body));
  PlantConfig<Scalar> plant;
  plant.vehicle = v;
  plant.model = PlantModel::rigid_body;
  const Reference<Scalar> ref{};
  PlantState<Scalar> x = hover_state(v, Vector3<Scalar>::Zero());
  const Scalar nan = std::numeric_limits<Scalar>::quiet_NaN();

  // operator new counting is live from here on (Catch's own bookkeeping happens outside).
  const long before = g_allocations.load();
  Eigen::internal::set_is_malloc_allowed(false);
  Scalar checksum = Scalar(0);
  for (int k = 0; k < 200; ++k) {
    const Scalar t = Scalar(k) * Scalar(1e-3);
    BodyState<Scalar> measured = x.template head<StateIndex::body_size>();
    if (k % 50 == 7) measured[StateIndex::phi] = nan;  // the fallback path too
    const Vector4<Scalar> speed = x.template segment<4>(StateIndex::rotor_speed_0);
    const ControlOutput<Scalar> o = ctl.update(measured, ref(t), Scalar(1e-3), &speed);
    ActuatorCommand<Scalar> cmd;
    cmd.rotor_speed = o.rotor_speed;
    cmd.voltage = o.voltage;
    const auto f = [&](Scalar, const PlantState<Scalar>& y) { return plant_derivative(plant, y, cmd); };
    x = project_plant_state(rk4_step(f, t, x, Scalar(1e-3)));
    checksum += o.thrust;
  }
  Eigen::internal::set_is_malloc_allowed(true);
  const long after = g_allocations.load();
  CHECK(after - before == 0);
  CHECK(std::isfinite(checksum));
  // The counter works (an explicit call cannot be elided the way a new-expression can).
  const long probe_before = g_allocations.load();
  ::operator delete(::operator new(16));
  CHECK(g_allocations.load() - probe_before == 1);
}

TEMPLATE_TEST_CASE("The baselines' updates allocate nothing", "[alloc]", float, double) {
  using Scalar = TestType;
  const VehicleParams<Scalar> v = presets::crazyflie<Scalar>();
  DesignSpec<Scalar> spec;
  GeometricConfig<Scalar> geometric = design_geometric(v, spec);
  geometric.jerk_feedforward = true;
  GeometricController<Scalar> lee(v, geometric);
  PidController<Scalar> pid(v, design_pid(v, spec));
  const Reference<Scalar> ref{};
  BodyState<Scalar> x =
      hover_state(v, Vector3<Scalar>(Scalar(0.2), Scalar(0), Scalar(0.9))).template head<StateIndex::body_size>();
  const long before = g_allocations.load();
  Eigen::internal::set_is_malloc_allowed(false);
  Scalar checksum = Scalar(0);
  for (int k = 0; k < 200; ++k) {
    const Scalar t = Scalar(k) * Scalar(2e-3);
    if (k % 50 == 7) x[StateIndex::theta] = std::numeric_limits<Scalar>::quiet_NaN();  // the fallback too
    checksum += lee.update(x, ref(t), Scalar(2e-3)).thrust + pid.update(x, ref(t), Scalar(2e-3)).thrust;
    x[StateIndex::theta] = Scalar(0.01) * Scalar(k % 7);
  }
  Eigen::internal::set_is_malloc_allowed(true);
  CHECK(g_allocations.load() - before == 0);
  CHECK(std::isfinite(checksum));
}
