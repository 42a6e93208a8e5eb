/* QEMU's mps2-an386 (a Cortex-M4 with its FPU): code in the 4 MB SSRAM at
   0, data in the 4 MB at 0x20000000. */
MEMORY
{
  FLASH : ORIGIN = 0x00000000, LENGTH = 4M
  RAM   : ORIGIN = 0x20000000, LENGTH = 4M
}
