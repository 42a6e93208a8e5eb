/* STM32F411CE (the "Black Pill"): 512 KB flash, 128 KB RAM. Other F4s:
   the flash and RAM lengths of your part's datasheet. */
MEMORY
{
  FLASH : ORIGIN = 0x08000000, LENGTH = 512K
  RAM   : ORIGIN = 0x20000000, LENGTH = 128K
}
