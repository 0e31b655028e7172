// Arm semihosting (bkpt 0xAB): write a string, exit with a status. QEMU: -semihosting.
#pragma once

#include <cstdint>

namespace fw {

inline int semihost_call(int op, const void* arg) {
  register int r0 __asm("r0") = op;
  register const void* r1 __asm("r1") = arg;
  __asm volatile("bkpt 0xAB" : "+r"(r0) : "r"(r1) : "memory");
  return r0;
}

inline void write(const char* text) { semihost_call(0x04, text); }  // SYS_WRITE0

/// Appends the 8 hex digits of a float's bits: the host compares bit patterns, no printf.
inline char* put_hex(char* out, float value) {
  std::uint32_t bits;
  __builtin_memcpy(&bits, &value, sizeof bits);
  for (int shift = 28; shift >= 0; shift -= 4) {
    const unsigned digit = (bits >> shift) & 0xFu;
    *out++ = static_cast<char>(digit < 10 ? '0' + digit : 'a' + digit - 10);
  }
  return out;
}
inline char* put_uint(char* out, std::uint32_t value) {
  char digits[10];
  int n = 0;
  do {
    digits[n++] = static_cast<char>('0' + value % 10);
    value /= 10;
  } while (value != 0);
  while (n > 0) *out++ = digits[--n];
  return out;
}

}  // namespace fw

/// SYS_EXIT: QEMU exits 0 for ADP_Stopped_ApplicationExit, 1 otherwise (startup.cpp).
extern "C" void semihost_exit(int code);
