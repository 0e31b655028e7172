/* QEMU mps2-an386 (Cortex-M4F): code in ZBT SSRAM1 at 0x0, data in SSRAM2/3 at 0x20000000. */
MEMORY
{
  CODE (rx)  : ORIGIN = 0x00000000, LENGTH = 4M
  DATA (rwx) : ORIGIN = 0x20000000, LENGTH = 4M
}
ENTRY(reset_handler)
_stack_top = ORIGIN(DATA) + LENGTH(DATA);

SECTIONS
{
  .vectors : { KEEP(*(.vectors)) } > CODE
  .text : { *(.text*) *(.rodata*) . = ALIGN(4); } > CODE
  .ARM.exidx : { *(.ARM.exidx*) } > CODE
  _data_load = .;
  .data : AT(_data_load) { _data_start = .; *(.data*) . = ALIGN(4); _data_end = .; } > DATA
  .bss (NOLOAD) : { _bss_start = .; *(.bss*) *(COMMON) . = ALIGN(4); _bss_end = .; } > DATA
  /* the controller's stack is painted and measured (main.cpp) */
  _stack_limit = _stack_top - 16K;
}
