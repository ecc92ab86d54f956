/* ARM MPS2 with the AN500 FPGA image (Cortex-M7), as QEMU's mps2-an500 models it (hw/arm/mps2.c):
 * ZBT SSRAM1, 4 MiB at 0x00000000, holds the code, the vector table at 0 where VTOR points at
 * reset; ZBT SSRAM2&3, 4 MiB at 0x20000000, the data. (Its 16 MiB PSRAM at 0x60000000 is unused.) */
MEMORY
{
  CODE (rx) : ORIGIN = 0x00000000, LENGTH = 4M
  RAM (rwx) : ORIGIN = 0x20000000, LENGTH = 4M
}
INCLUDE sections.ld
