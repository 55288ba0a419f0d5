/* Section placement shared by the mps2 boards' linker scripts (mps2-an385.ld, ...), which
 * define the regions CODE (read-only, the vector table first) and RAM. Written for
 * toolchain/mcu/startup/reset.cpp, which uses the symbols defined here:
 *   __data_load__, __data_start__, __data_end__   .data's image in CODE and its place in RAM
 *   __bss_start__, __bss_end__                    zeroed at reset
 *   __init_array_start__, __init_array_end__      static constructors, called before main
 *   __stack_limit__, __stack_top__                the main stack (the vector table's SP)
 * The stack sits at the bottom of RAM, below .data and .bss: an overflow leaves RAM instead
 * of silently overwriting the detector's state. Its size is fixed here, so the link fails
 * when the stack and the statically allocated state no longer fit together. */

ENTRY(tauguard_reset_handler)
/* The vector table is referenced by nothing but the hardware: without this its object
 * would never be pulled out of the board library. */
EXTERN(tauguard_vector_table)

__stack_size__ = DEFINED(__stack_size__) ? __stack_size__ : 0x10000; /* 64 KiB */

SECTIONS
{
  /* The exception vector table must be at the address VTOR holds at reset (0 on these
   * boards, ARMv7-M ARM B1.5.3). */
  .vectors ORIGIN(CODE) :
  {
    KEEP(*(.vectors))
  } > CODE

  .text :
  {
    *(.text .text.*)
    *(.rodata .rodata.*)
    . = ALIGN(4);
  } > CODE

  /* libgcc's helpers carry unwind tables even in a build without exceptions; they are
   * kept (the linker refers to them) but no unwinder is linked (toolchain/mcu/check_image.cmake). */
  .ARM.exidx :
  {
    *(.ARM.exidx* .gnu.linkonce.armexidx.*)
  } > CODE

  .init_array :
  {
    . = ALIGN(4);
    __init_array_start__ = .;
    KEEP(*(SORT(.init_array.*)))
    KEEP(*(.init_array))
    __init_array_end__ = .;
  } > CODE

  .stack (NOLOAD) :
  {
    . = ALIGN(8);
    __stack_limit__ = .;
    . += __stack_size__;
    . = ALIGN(8);
    __stack_top__ = .;
  } > RAM

  .data :
  {
    . = ALIGN(4);
    __data_start__ = .;
    *(.data .data.*)
    . = ALIGN(4);
    __data_end__ = .;
  } > RAM AT > CODE
  __data_load__ = LOADADDR(.data);

  .bss (NOLOAD) :
  {
    . = ALIGN(4);
    __bss_start__ = .;
    *(.bss .bss.*)
    *(COMMON)
    . = ALIGN(4);
    __bss_end__ = .;
  } > RAM

  /DISCARD/ :
  {
    *(.note.GNU-stack)
    *(.comment)
  }
}
