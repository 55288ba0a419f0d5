/* mps2-an500: Cortex-M7 on the V2M-MPS2 board with the AN500 FPGA image.
 * Memory map from ARM Application Note AN500 ("ARM Cortex-M7 SMM on V2M-MPS2", DAI0500),
 * its "Memory map" section: ZBT SSRAM1 at 0x00000000 (4 MB, code), ZBT SSRAM2&3 at 0x20000000
 * (4 MB, data); unlike AN385/AN386 the 16 MB PSRAM is at 0x60000000 (unused here).
 * QEMU 7.2: mps.ssram1 0x0-0x3fffff, mps.ssram23 0x20000000-0x203fffff, mps.ram
 * 0x60000000-0x60ffffff (`info mtree`, docs/mcu.md). The M7's TCMs are not modelled by
 * QEMU and not used. */
MEMORY
{
  CODE (rx)  : ORIGIN = 0x00000000, LENGTH = 4M
  RAM  (rwx) : ORIGIN = 0x20000000, LENGTH = 4M
}
INCLUDE cortex_m_sections.ld
