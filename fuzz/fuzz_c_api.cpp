// Fuzz target: the C API (include/quadsmc/c/quadsmc.h) with arbitrary bytes in every struct
// (the bool fields aside: a bool holds 0 or 1), preset and designed configurations perturbed
// byte by byte, arbitrary enumeration values, controller storage that is NULL, misaligned or
// aligned, and each controller's init (sliding-mode, geometric, PID). Whatever it is given, no
// call crashes, a refused call names why, the storage holds the kind its init built, every
// output of update is finite with motor commands in [0, 1], and refused storage gives zeros.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <cstdio>

#include "quadsmc/c/quadsmc.h"

namespace {

[[noreturn]] void fail(const char* what) {
  std::fprintf(stderr, "fuzz_c_api: %s\n", what);
  std::abort();
}

struct Bytes {
  const std::uint8_t* data;
  std::size_t size, at = 0;
  std::uint8_t byte() { return at < size ? data[at++] : 0; }
  // overwrites up to 8 bytes of `target` (n bytes long) at offsets the input chooses, with the
  // input's bytes (not inlined: GCC's vectoriser then sees an overflow the bounds rule out)
  __attribute__((noinline)) void into(void* target, std::size_t n) {
    const std::size_t count = byte() % 8;
    for (std::size_t k = 0; k < count; ++k) {
      const std::size_t offset = (std::size_t(byte()) << 8 | byte()) % n;
      const std::size_t end = offset + 1 + byte() % 8;
      for (std::size_t i = offset; i < end && i < n; ++i) static_cast<std::uint8_t*>(target)[i] = byte();
    }
  }
};

#define QUADSMC_FUZZ_SCALAR(S, T)                                                                                    \
  template <class Vehicle, class Config, class State>                                                                \
  void keep_bools_##S(Vehicle&, Config& c, State& st, Bytes& in) { /* a bool's other bit patterns are not values */  \
    c.rotor_drag_feedforward = (in.byte() & 1) != 0;                                                                 \
    c.command_filter_lead = (in.byte() & 1) != 0;                                                                    \
    c.integral_thrust_scaling = (in.byte() & 1) != 0;                                                                \
    st.rotor_speed_valid = (in.byte() & 1) != 0;                                                                     \
  }                                                                                                                  \
  void fly_##S(Bytes& in, int kind) {                                                                                \
    quadsmc_vehicle_##S vehicle;                                                                                     \
    quadsmc_config_##S config;                                                                                       \
    quadsmc_geometric_config_##S geometric;                                                                          \
    quadsmc_pid_config_##S pid;                                                                                      \
    quadsmc_state_##S state;                                                                                         \
    quadsmc_setpoint_##S setpoint;                                                                                   \
    quadsmc_output_##S out;                                                                                          \
    static union {                                                                                                   \
      quadsmc_controller_##S aligned;                                                                                \
      unsigned char bytes[sizeof(quadsmc_controller_##S) + 16];                                                      \
    } storage;                                                                                                       \
    const quadsmc_preset preset = quadsmc_preset(in.byte() % 4); /* 3: not a preset */                               \
    if (quadsmc_vehicle_preset_##S(&vehicle, preset) != QUADSMC_OK) quadsmc_vehicle_default_##S(&vehicle);           \
    const char* message = nullptr;                                                                                   \
    if (in.byte() & 1) {                                                                                             \
      if (quadsmc_config_design_##S(&config, &vehicle, T(500), T(0.5), T(0.3), T(2), &message) != QUADSMC_OK &&      \
          message == nullptr)                                                                                        \
        fail("a refused design named no reason");                                                                    \
    } else if (quadsmc_config_preset_##S(&config, preset, T(500)) != QUADSMC_OK) {                                   \
      quadsmc_config_default_##S(&config);                                                                           \
    }                                                                                                                \
    if (in.byte() & 1) { /* the baselines: designed or at their defaults */                                          \
      if (quadsmc_geometric_config_design_##S(&geometric, &vehicle, T(500), T(0.5), T(0.3), T(2), &message) !=       \
              QUADSMC_OK &&                                                                                          \
          message == nullptr)                                                                                        \
        fail("a refused geometric design named no reason");                                                          \
      if (quadsmc_pid_config_design_##S(&pid, &vehicle, T(500), T(0.5), T(0.3), T(2), &message) != QUADSMC_OK &&     \
          message == nullptr)                                                                                        \
        fail("a refused PID design named no reason");                                                                \
    } else {                                                                                                         \
      quadsmc_geometric_config_default_##S(&geometric);                                                              \
      quadsmc_pid_config_default_##S(&pid);                                                                          \
    }                                                                                                                \
    std::memset(&state, 0, sizeof state);                                                                            \
    std::memset(&setpoint, 0, sizeof setpoint);                                                                      \
    state.quaternion[0] = T(1);                                                                                      \
    in.into(&vehicle, sizeof vehicle);                                                                               \
    in.into(&config, sizeof config);                                                                                 \
    in.into(&geometric, sizeof geometric);                                                                           \
    in.into(&pid, sizeof pid);                                                                                       \
    geometric.jerk_feedforward = (in.byte() & 1) != 0;                                                               \
    keep_bools_##S(vehicle, config, state, in);                                                                      \
    const std::uint8_t where = in.byte();                                                                            \
    quadsmc_controller_##S* controller =                                                                             \
        where == 255 ? nullptr : reinterpret_cast<quadsmc_controller_##S*>(storage.bytes + where % 16);              \
    const bool usable = controller != nullptr && (where % 16) % quadsmc_controller_alignment_##S() == 0;             \
    std::memset(storage.bytes, 0, sizeof storage.bytes);                                                             \
    message = nullptr;                                                                                               \
    const quadsmc_frame_convention frames = quadsmc_frame_convention(in.byte() % 3);                                 \
    const quadsmc_result code = kind == 1                                                                            \
                                    ? quadsmc_init_geometric_##S(controller, &vehicle, &geometric, frames, &message) \
                                : kind == 2 ? quadsmc_init_pid_##S(controller, &vehicle, &pid, frames, &message)     \
                                            : quadsmc_init_##S(controller, &vehicle, &config, frames, &message);     \
    if (code != QUADSMC_OK && message == nullptr) fail("a refused init named no reason");                            \
    if (!usable && code == QUADSMC_OK) fail("unusable storage taken");                                               \
    const quadsmc_controller_kind expected_kind = code != QUADSMC_OK ? QUADSMC_CONTROLLER_NONE                       \
                                                  : kind == 1        ? QUADSMC_CONTROLLER_GEOMETRIC                  \
                                                  : kind == 2        ? QUADSMC_CONTROLLER_PID                        \
                                                                     : QUADSMC_CONTROLLER_SLIDING_MODE;                     \
    if (quadsmc_controller_kind_##S(controller) != expected_kind) fail("the kind is not the init's");                \
    for (int tick = 0; tick < 40 && in.at < in.size; ++tick) {                                                       \
      in.into(&state, sizeof state);                                                                                 \
      in.into(&setpoint, sizeof setpoint);                                                                           \
      keep_bools_##S(vehicle, config, state, in);                                                                    \
      T dt = T(0.002);                                                                                               \
      if (in.byte() == 7) in.into(&dt, sizeof dt);                                                                   \
      quadsmc_update_##S(controller, &state, in.byte() == 9 ? nullptr : &setpoint, dt, &out);                        \
      const T* numbers = &out.thrust;                                                                                \
      for (std::size_t i = 0; i < offsetof(quadsmc_output_##S, status) / sizeof(T); ++i) {                           \
        if (!std::isfinite(numbers[i])) fail("an output is not finite");                                             \
      }                                                                                                              \
      for (const T u : out.motor_command) {                                                                          \
        if (!(u >= T(0) && u <= T(1))) fail("a motor command outside [0, 1]");                                       \
      }                                                                                                              \
      if (!usable) { /* refused storage: zeros */                                                                    \
        quadsmc_output_##S zeros;                                                                                    \
        std::memset(&zeros, 0, sizeof zeros);                                                                        \
        zeros.status = QUADSMC_STATUS_ARGUMENT_INVALID;                                                              \
        if (std::memcmp(&out, &zeros, sizeof out) != 0) fail("refused storage gave more than zeros");                \
      }                                                                                                              \
      if (in.byte() == 3) {                                                                                          \
        in.into(&config, sizeof config);                                                                             \
        keep_bools_##S(vehicle, config, state, in);                                                                  \
        message = nullptr;                                                                                           \
        if (quadsmc_retune_##S(controller, &vehicle, &config, &message) != QUADSMC_OK && message == nullptr)         \
          fail("a refused retune named no reason");                                                                  \
      }                                                                                                              \
      if (in.byte() == 5) quadsmc_reset_##S(controller);                                                             \
    }                                                                                                                \
  }

QUADSMC_FUZZ_SCALAR(f, float)
QUADSMC_FUZZ_SCALAR(d, double)

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Bytes in{data, size};
  const std::uint8_t first = in.byte();
  const int kind = (first >> 1) % 3;  // the sliding-mode controller, the geometric one, the PID
  if (first & 1) {
    fly_d(in, kind);
  } else {
    fly_f(in, kind);
  }
  return 0;
}
