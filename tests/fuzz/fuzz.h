/* fuzz.h - shared by the fuzz targets and the replay driver.
 *
 * Each target defines LLVMFuzzerTestOneInput().  Built with clang
 * -fsanitize=fuzzer (tests/fuzz/run-campaign.sh) it is driven by libFuzzer;
 * linked with fuzz-main.c (tests/fuzz/meson.build) it replays the corpus
 * files given on the command line, so the normal suite runs every committed
 * input without libFuzzer. */
#ifndef NUTATE_FUZZ_H
#define NUTATE_FUZZ_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

/* An invariant of the code under test: a violation is a bug, reported as
 * a crash so that libFuzzer keeps the input. */
#define FUZZ_CHECK(cond)                                                  \
	do {                                                              \
		if (!(cond)) {                                            \
			fprintf(stderr, "%s:%d: invariant failed: %s\n",  \
				__FILE__, __LINE__, #cond);               \
			abort();                                          \
		}                                                         \
	} while (0)

/* The input as a NUL-terminated string (embedded NULs end it early), and
 * the part after the first NUL, if any, as a second string. */
static inline char *fuzz_strdup(const uint8_t *data, size_t size)
{
	char *s = malloc(size + 1);
	if (!s)
		abort();
	for (size_t i = 0; i < size; i++)
		s[i] = (char)data[i];
	s[size] = '\0';
	return s;
}

#endif
