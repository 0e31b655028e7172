// Bare-metal quadsmc example for QEMU mps2-an386 (Cortex-M4F): feeds the controller, through its
// C API, the
// recorded inputs of a closed-loop circle (golden_inputs.inc, made by the host tool
// quadsmc_fw_golden), prints every output as float bit patterns over semihosting, and the
// deepest stack the updates used.
#include <cstdint>

#include "fw_io.hpp"
#include "semihost.hpp"

namespace {

const FwInput kInputs[] = {
#include "golden_inputs.inc"
};
constexpr int kTicks = sizeof(kInputs) / sizeof(kInputs[0]);

extern "C" std::uint32_t _stack_limit;
constexpr std::uint32_t kPaint = 0xC0FFEE11u;

// Markers for the instruction count: the host counts instructions executed between them, over
// the whole loop (fw_mark_*) and inside each controller update (fw_update_*, see fw_io.hpp).
extern "C" __attribute__((noinline, used)) void fw_mark_begin() { __asm volatile("" ::: "memory"); }
extern "C" __attribute__((noinline, used)) void fw_mark_end() { __asm volatile("" ::: "memory"); }
extern "C" __attribute__((noinline, used)) void fw_update_begin() { __asm volatile("" ::: "memory"); }
extern "C" __attribute__((noinline, used)) void fw_update_end() { __asm volatile("" ::: "memory"); }
extern "C" __attribute__((noinline, used)) void quadsmc_c_profile_begin() { __asm volatile("" ::: "memory"); }
extern "C" __attribute__((noinline, used)) void quadsmc_c_profile_end() { __asm volatile("" ::: "memory"); }

__attribute__((noinline)) void run_updates(FwOutput* outputs) {
  fw_mark_begin();
  for (int k = 0; k < kTicks; ++k) fw_controller_update(&kInputs[k], &outputs[k]);
  fw_mark_end();
}

FwOutput g_outputs[kTicks];

}  // namespace

int main() {
  if (fw_controller_init() != 0) {
    fw::write("ERROR controller configuration invalid\n");
    return 1;
  }
  // paint the free stack below the current frame, run, then find the deepest word written
  std::uint32_t* const limit = &_stack_limit;
  std::uint32_t* sp;
  __asm volatile("mov %0, sp" : "=r"(sp));
  for (std::uint32_t* p = limit; p < sp - 16; ++p) *p = kPaint;
  run_updates(g_outputs);
  std::uint32_t* deepest = limit;
  while (deepest < sp && *deepest == kPaint) ++deepest;
  const std::uint32_t used = static_cast<std::uint32_t>(reinterpret_cast<std::uintptr_t>(sp) -
                                                        reinterpret_cast<std::uintptr_t>(deepest));

  char line[16 * 9 + 32];
  for (int k = 0; k < kTicks; ++k) {
    char* p = line;
    *p++ = 'O'; *p++ = 'U'; *p++ = 'T'; *p++ = ' ';
    p = fw::put_uint(p, static_cast<std::uint32_t>(k));
    const FwOutput& o = g_outputs[k];
    const float values[] = {o.thrust, o.torque[0], o.torque[1], o.torque[2], o.rotor_speed[0], o.rotor_speed[1],
                            o.rotor_speed[2], o.rotor_speed[3], o.voltage[0], o.voltage[1], o.voltage[2], o.voltage[3]};
    for (float v : values) {
      *p++ = ' ';
      p = fw::put_hex(p, v);
    }
    *p++ = ' ';
    p = fw::put_uint(p, o.status);
    *p++ = '\n';
    *p = '\0';
    fw::write(line);
  }
  char tail[64] = "STACK ";
  char* p = fw::put_uint(tail + 6, used);
  *p++ = '\n';
  *p = '\0';
  fw::write(tail);
  fw::write("DONE\n");
  return 0;
}
