/* ARM MPS2 with the AN386 FPGA image (Cortex-M4), as QEMU's mps2-an386 models it (hw/arm/mps2.c):
 * ZBT SSRAM1, 4 MiB at 0x00000000, holds the code, the vector table at 0 where VTOR points at
 * reset; ZBT SSRAM2&3, 4 MiB at 0x20000000, the data. (Its 16 KiB block RAM at 0x01000000 and 16
 * MiB PSRAM at 0x21000000 are unused.) The same map as the AN500's, another core. */
MEMORY
{
  CODE (rx) : ORIGIN = 0x00000000, LENGTH = 4M
  RAM (rwx) : ORIGIN = 0x20000000, LENGTH = 4M
}
INCLUDE sections.ld
