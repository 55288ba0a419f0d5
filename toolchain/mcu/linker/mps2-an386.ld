/* mps2-an386: Cortex-M4 (with FPU) on the V2M-MPS2 board with the AN386 FPGA image.
 * Memory map from ARM Application Note AN386 ("ARM Cortex-M4 SMM on V2M-MPS2", DAI0386),
 * its "Memory map" section, the same as AN385's: ZBT SSRAM1 at 0x00000000 (4 MB, code) and
 * ZBT SSRAM2&3 at 0x20000000 (4 MB, data). QEMU 7.2: mps.ssram1 0x0-0x3fffff, mps.ssram23
 * 0x20000000-0x203fffff (`info mtree`, docs/mcu.md). */
MEMORY
{
  CODE (rx)  : ORIGIN = 0x00000000, LENGTH = 4M
  RAM  (rwx) : ORIGIN = 0x20000000, LENGTH = 4M
}
INCLUDE cortex_m_sections.ld
