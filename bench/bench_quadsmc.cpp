// Benchmarks of the controller, the models, one RK4 step and one full closed-loop step, with
// two straightforward implementations of the same step measured side by side (reference_step.hpp).
//   build/bench/quadsmc_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <cstdio>
#include <map>
#include <string>

#include <quadsmc/quadsmc.hpp>

#include "full_step.hpp"
#include "lean_step.hpp"
#include "reference_step.hpp"
#include "batch/batch.hpp"

using namespace quadsmc;
using quadsmc_bench::FullStep;

namespace {

template <class Scalar>
void BM_ControllerUpdate(benchmark::State& state) {
  FullStep<Scalar> b(PlantModel::rigid_body);
  const BodyState<Scalar> s = b.x.template head<StateIndex::body_size>();
  const Setpoint<Scalar> sp = b.reference(Scalar(1));
  const Vector4<Scalar> speed = b.x.template segment<4>(StateIndex::rotor_speed_0);
  for (auto _ : state) {
    benchmark::DoNotOptimize(b.controller.update(s, sp, Scalar(1e-3), &speed));
  }
}
BENCHMARK_TEMPLATE(BM_ControllerUpdate, double);
BENCHMARK_TEMPLATE(BM_ControllerUpdate, float);

template <class Scalar>
void BM_ModelDerivative(benchmark::State& state) {
  const VehicleParams<Scalar> v = presets::paper<Scalar>();
  FullStep<Scalar> b(PlantModel::paper);
  const BodyState<Scalar> s = b.x.template head<StateIndex::body_size>();
  const Vector3<Scalar> torque(Scalar(0.01), Scalar(-0.02), Scalar(0.001));
  const bool paper = state.range(0) == 0;
  BodyDisturbance<Scalar> extra;
  extra.rotor_momentum_speed = Scalar(5);
  for (auto _ : state) {
    if (paper) {
      benchmark::DoNotOptimize(paper_model_derivative(v, s, Scalar(5.1), torque));
    } else {
      benchmark::DoNotOptimize(rigid_body_derivative(v, s, Scalar(5.1), torque, extra));
    }
  }
  state.SetLabel(paper ? "paper model" : "rigid-body model");
}
BENCHMARK_TEMPLATE(BM_ModelDerivative, double)->Arg(0)->Arg(1);

template <class Scalar>
void BM_Rk4PlantAndRotors(benchmark::State& state) {
  FullStep<Scalar> b(state.range(0) == 0 ? PlantModel::paper : PlantModel::rigid_body);
  ActuatorCommand<Scalar> cmd;
  cmd.voltage.setConstant(Scalar(7.02));
  const auto f = [&](Scalar, const PlantState<Scalar>& y) { return b.model.derivative(y, cmd); };
  PlantState<Scalar> x = b.x;
  for (auto _ : state) {
    x = rk4_step(f, Scalar(0), x, Scalar(1e-3));
    benchmark::DoNotOptimize(x);
  }
  state.SetLabel(state.range(0) == 0 ? "paper model + DC rotors" : "rigid body + DC rotors");
}
BENCHMARK_TEMPLATE(BM_Rk4PlantAndRotors, double)->Arg(0)->Arg(1);

template <class Scalar>
void BM_FullStep(benchmark::State& state) {
  FullStep<Scalar> b(state.range(0) == 0 ? PlantModel::paper : PlantModel::rigid_body);
  std::int64_t k = 0;
  for (auto _ : state) {
    b.step(k++);
    benchmark::DoNotOptimize(b.x);
  }
  state.SetLabel(state.range(0) == 0 ? "paper model" : "rigid body");
}
BENCHMARK_TEMPLATE(BM_FullStep, double)->Arg(0)->Arg(1);
BENCHMARK_TEMPLATE(BM_FullStep, float)->Arg(0)->Arg(1);

// Arg 0/1: paper model / rigid body; arg 0/1: Euler-Lagrange / Newton-Euler rotation.
void BM_ReferenceFullStep(benchmark::State& state) {
  const bool lagrange = state.range(1) == 0;
  quadsmc_bench::ReferenceStep r(
      state.range(0) == 0, lagrange ? quadsmc_bench::Rotation::euler_lagrange : quadsmc_bench::Rotation::newton_euler);
  std::int64_t k = 0;
  for (auto _ : state) {
    r.step(k++);
    benchmark::DoNotOptimize(r.x);
  }
  state.SetLabel(std::string("straightforward, ") + (state.range(0) == 0 ? "paper model" : "rigid body") +
                 (lagrange ? ", Euler-Lagrange" : ", Newton-Euler"));
}
BENCHMARK(BM_ReferenceFullStep)->Args({0, 0})->Args({1, 0})->Args({0, 1})->Args({1, 1});

// Arg 0/1: paper model / rigid body. The leanest plain step (lean_step.hpp): the yardstick.
template <class Scalar>
void BM_LeanFullStep(benchmark::State& state) {
  quadsmc_bench::LeanStep<Scalar> r(state.range(0) == 0);
  std::int64_t k = 0;
  for (auto _ : state) {
    r.step(k++);
    benchmark::DoNotOptimize(r.x);
  }
  state.SetLabel(std::string("lean plain step, ") + (state.range(0) == 0 ? "paper model" : "rigid body"));
}
BENCHMARK_TEMPLATE(BM_LeanFullStep, double)->Arg(0)->Arg(1);
BENCHMARK_TEMPLATE(BM_LeanFullStep, float)->Arg(0)->Arg(1);

void BM_CircleFlight20s(benchmark::State& state) {
  for (auto _ : state) {
    PlantConfig<double> config;
    config.vehicle = presets::paper<double>();
    Plant<double> plant(config);
    SlidingModeController<double> controller(config.vehicle, presets::paper_config<double>());
    Reference<double> reference;
    ClosedLoopSpec<double> spec;
    make_loop_config(0.0, 1e-3, 1e-3, 20.0, spec.loop);
    spec.initial_state = hover_state(config.vehicle, Vector3<double>::Zero());
    const auto r = simulate_closed_loop(spec, plant, controller, reference, PerfectMeasurement<double>{});
    benchmark::DoNotOptimize(r.final_state);
  }
  state.SetItemsProcessed(state.iterations() * 20000);
}
BENCHMARK(BM_CircleFlight20s)->Unit(benchmark::kMillisecond);

// Batch throughput: the rigid-plant circle of 1 s (1000 steps) per flight with mass and wind
// draws, flown one by one (engine 0) or in the widest SIMD lanes (engine 1), in double (0) or
// float (1); items = flight-steps.
void BM_Batch(benchmark::State& state) {
  namespace sim = quadsmc::sim;
  sim::BatchSpec spec;
  spec.base = sim::parse_options({"--traj", "circle", "--plant", "rigid", "--duration", "1", "--settle-time", "0.5",
                                  "--precision", state.range(3) ? "float" : "double"})
                  .scenario;
  spec.draws.flights = state.range(0);
  spec.threads = static_cast<unsigned>(state.range(1));
  spec.kernels = sim::engine_kernels(state.range(2) ? sim::Engine::automatic : sim::Engine::scalar);
  spec.draws.mass_error_sigma = 0.05;
  spec.draws.wind_sigma = 0.05;
  std::int64_t steps = 0;
  for (auto _ : state) {
    sim::run_batch(spec, 0, [&](const sim::FlightOutcome& f) { steps += f.result.summary.steps; });
  }
  state.SetItemsProcessed(steps);
  state.counters["ns_per_flight_step"] =
      benchmark::Counter(double(steps), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.SetLabel(sim::engine_name(spec.kernels, spec.base.precision) + (state.range(3) ? ", float" : ", double"));
}
BENCHMARK(BM_Batch)
    ->ArgNames({"flights", "threads", "lanes", "float"})
    ->Args({1, 1, 0, 0})
    ->ArgsProduct({{64, 1000, 10000}, {1, 2}, {0, 1}, {0, 1}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// Prints, after the table, the ratio of each full step to the straightforward one.
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& r : runs) {
      if (r.run_type == Run::RT_Aggregate && r.aggregate_name != "median") continue;
      times_[r.benchmark_name()] = r.GetAdjustedRealTime();
    }
  }
  void Finalize() override {
    ConsoleReporter::Finalize();
    const auto find = [&](const std::string& prefix) {
      for (const auto& [name, t] : times_) {
        if (name.rfind(prefix, 0) == 0) return t;
      }
      return 0.0;
    };
    for (const char* plant : {"0", "1"}) {
      for (const char* rotation : {"1", "0"}) {
        const double reference = find(std::string("BM_ReferenceFullStep/") + plant + "/" + rotation);
        if (reference <= 0) continue;
        for (const char* scalar : {"double", "float"}) {
          const double ours = find(std::string("BM_FullStep<") + scalar + ">/" + plant);
          if (ours > 0) {
            std::printf("full step %s, %s: %.3g ns; straightforward (%s) %.3g ns; ratio %.2f\n", scalar,
                        plant[0] == '0' ? "paper model" : "rigid body", ours,
                        rotation[0] == '0' ? "Euler-Lagrange" : "Newton-Euler", reference, ours / reference);
          }
        }
      }
    }
  }

 private:
  std::map<std::string, double> times_;
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  return 0;
}
