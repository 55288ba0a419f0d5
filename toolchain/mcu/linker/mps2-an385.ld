/* mps2-an385: Cortex-M3 on the V2M-MPS2 board with the AN385 FPGA image.
 * Memory map from ARM Application Note AN385 ("ARM Cortex-M3 SMM on V2M-MPS2", DAI0385),
 * its "Memory map" section: ZBT SSRAM1 at 0x00000000 (4 MB, the code memory, where the
 * vector table is fetched at reset) and ZBT SSRAM2&3 at 0x20000000 (4 MB, data).
 * QEMU 7.2 maps the same (`info mtree`: mps.ssram1 0x0-0x3fffff, mps.ssram23
 * 0x20000000-0x203fffff); docs/mcu.md shows it. On the board SSRAM1 is loaded from the
 * SD card like a flash; here it is treated as read-only: .data is copied out of it. */
MEMORY
{
  CODE (rx)  : ORIGIN = 0x00000000, LENGTH = 4M
  RAM  (rwx) : ORIGIN = 0x20000000, LENGTH = 4M
}
INCLUDE cortex_m_sections.ld
