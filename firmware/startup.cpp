// Minimal Cortex-M4F start-up for QEMU mps2-an386: vector table, .data/.bss, FPU on, main().
#include <cstdint>

#include "semihost.hpp"

extern "C" {
extern std::uint32_t _data_load, _data_start, _data_end, _bss_start, _bss_end, _stack_top;
int main();
[[noreturn]] void reset_handler();
[[noreturn]] void fault_handler() { semihost_exit(3); for (;;) {} }
}

__attribute__((section(".vectors"), used)) const void* const vector_table[16] = {
    &_stack_top, reinterpret_cast<const void*>(&reset_handler),
    reinterpret_cast<const void*>(&fault_handler), reinterpret_cast<const void*>(&fault_handler),
    reinterpret_cast<const void*>(&fault_handler), reinterpret_cast<const void*>(&fault_handler),
    reinterpret_cast<const void*>(&fault_handler)};

extern "C" [[noreturn]] void reset_handler() {
  // enable CP10/CP11 (the FPU) before any float instruction
  volatile std::uint32_t* const cpacr = reinterpret_cast<volatile std::uint32_t*>(0xE000ED88u);
  *cpacr |= 0xFu << 20;
  __asm volatile("dsb\n isb" ::: "memory");
  for (std::uint32_t *src = &_data_load, *dst = &_data_start; dst < &_data_end;) *dst++ = *src++;
  for (std::uint32_t* dst = &_bss_start; dst < &_bss_end;) *dst++ = 0;
  semihost_exit(main());
  for (;;) {}
}

extern "C" void semihost_exit(int code) {
  // ADP_Stopped_ApplicationExit (0x20026): success; ADP_Stopped_RunTimeErrorUnknown otherwise
  fw::semihost_call(0x18, reinterpret_cast<const void*>(code == 0 ? 0x20026 : 0x20023));
}
