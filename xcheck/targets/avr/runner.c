/*
 * Runs an AVR firmware on the core the third argument names (such as
 * atmega2560) in simavr (Debian's libsimavr) until it sleeps with
 * interrupts off. USART0 output goes to stdout, byte for byte.
 * Each write the firmware makes to GPIOR0 (data address 0x3E) is logged
 * to the file named by the second argument as "<value> <cycle>": the
 * simulator's own cycle counter, so marked spans are exact cycle counts.
 * The fourth argument is where the statics (.data, .bss) end: the
 * runner paints SRAM from there to its end before the firmware starts,
 * and the file ends with "sp <lowest>", one below the lowest byte the
 * firmware wrote there (the stack pointer's value at the deepest write,
 * as SP points at the next free byte), from which the host judges the
 * stack. A write is what can clobber the statics: a frame's reserved
 * bytes that are never written, and SP's passing values (a prologue
 * writes SP's high byte two instructions before its low one), are not
 * counted. A byte the firmware writes with the paint's own value reads
 * as unwritten: the figure can be short by the bytes of such a run at
 * the stack's deepest end.
 *
 * With AVR_PROFILE=FILE in the environment it also counts, for each
 * program address, the cycles spent there inside plan spans (markers 1..2),
 * tick spans (3..4) and planning-tick spans (9..10), and how many times
 * its instruction ran inside plan spans, and writes "<address> <plan>
 * <tick> <planning tick> <plan runs>" lines to FILE at the end: `cargo
 * xcheck profile` sums the cycles per function and reads a function's
 * calls as the runs of its first instruction.
 */
#include <stdio.h>
#include <stdlib.h>
#include <simavr/sim_avr.h>
#include <simavr/sim_elf.h>
#include <simavr/avr_uart.h>

static FILE *markers;
static int span; /* 1 in a plan, 2 in a tick, 3 in a planning tick, 0 elsewhere */
#define WORDS (1u << 17) /* 256 KiB of flash in 16-bit words */
#define SPANS 3
/* The slot of the runs counted inside plan spans. */
#define RUNS SPANS
/* The paint the stack is measured by. */
#define PAINT 0xA5
static unsigned long long *profile[SPANS + 1];

static void uart_out(struct avr_irq_t *irq, uint32_t value, void *param)
{
	(void)irq;
	(void)param;
	putchar((int)value);
}

static void marker(struct avr_t *avr, avr_io_addr_t addr, uint8_t v, void *param)
{
	(void)addr;
	(void)param;
	fprintf(markers, "%u %llu\n", v, (unsigned long long)avr->cycle);
	span = v == 1 ? 1 : v == 3 ? 2 : v == 9 ? 3 : 0;
}

int main(int argc, char **argv)
{
	if (argc != 5) {
		fprintf(stderr, "usage: %s FIRMWARE.elf MARKERS.txt MCU STATICS_END\n", argv[0]);
		return 2;
	}
	const char *mcu = argv[3];
	char *end;
	unsigned long statics_end = strtoul(argv[4], &end, 0);
	markers = fopen(argv[2], "w");
	if (!markers) {
		perror(argv[2]);
		return 2;
	}
	elf_firmware_t f = {0};
	if (elf_read_firmware(argv[1], &f)) {
		fprintf(stderr, "cannot read %s\n", argv[1]);
		return 2;
	}
	avr_t *avr = avr_make_mcu_by_name(mcu);
	if (!avr) {
		fprintf(stderr, "no %s core\n", mcu);
		return 2;
	}
	avr_init(avr);
	avr->frequency = 16000000;
	avr->log = LOG_ERROR;
	avr_load_firmware(avr, &f);
	uint32_t flags = 0;
	avr_ioctl(avr, AVR_IOCTL_UART_GET_FLAGS('0'), &flags);
	flags &= ~AVR_UART_FLAG_STDIO;
	avr_ioctl(avr, AVR_IOCTL_UART_SET_FLAGS('0'), &flags);
	avr_irq_register_notify(avr_io_getirq(avr, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_OUTPUT), uart_out, NULL);
	avr_register_io_write(avr, 0x3E, marker, NULL);
	const char *profile_path = getenv("AVR_PROFILE");
	if (profile_path) {
		for (int k = 0; k <= SPANS; k++) {
			profile[k] = calloc(WORDS, sizeof **profile);
			if (!profile[k]) {
				fprintf(stderr, "out of memory\n");
				return 2;
			}
		}
	}
	if (*end || statics_end > avr->ramend) {
		fprintf(stderr, "bad statics end %s\n", argv[4]);
		return 2;
	}
	for (unsigned long a = statics_end; a <= avr->ramend; a++)
		avr->data[a] = PAINT;
	int state;
	if (profile_path) {
		do {
			uint32_t pc = avr->pc;
			avr_cycle_count_t before = avr->cycle;
			int in = span;
			state = avr_run(avr);
			if (in)
				profile[in - 1][(pc >> 1) % WORDS] += avr->cycle - before;
			if (in == 1)
				profile[RUNS][(pc >> 1) % WORDS]++;
		} while (state != cpu_Done && state != cpu_Crashed);
	} else {
		do
			state = avr_run(avr);
		while (state != cpu_Done && state != cpu_Crashed);
	}
	unsigned long lowest = statics_end;
	while (lowest <= avr->ramend && avr->data[lowest] == PAINT)
		lowest++;
	if (profile_path) {
		FILE *out = fopen(profile_path, "w");
		if (!out) {
			perror(profile_path);
			return 2;
		}
		for (uint32_t w = 0; w < WORDS; w++)
			if (profile[0][w] || profile[1][w] || profile[2][w])
				fprintf(out, "%x %llu %llu %llu %llu\n", w * 2, profile[0][w],
					profile[1][w], profile[2][w], profile[RUNS][w]);
		fclose(out);
	}
	fprintf(markers, "sp %lu\n", lowest - 1);
	fflush(stdout);
	fclose(markers);
	if (state == cpu_Crashed) {
		fprintf(stderr, "firmware crashed at pc 0x%x\n", avr->pc);
		return 1;
	}
	return 0;
}
