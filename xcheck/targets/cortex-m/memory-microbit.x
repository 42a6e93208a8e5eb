/* nRF51822 (BBC micro:bit v1), as QEMU's `microbit` machine models it */
MEMORY
{
  FLASH : ORIGIN = 0x00000000, LENGTH = 256K
  RAM   : ORIGIN = 0x20000000, LENGTH = 16K
}
