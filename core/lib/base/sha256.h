/* sha256.h - SHA-256 (FIPS 180-4), for the provenance of result files:
 * the config and every plugin file a run used, by content. */
#ifndef NUTATE_SHA256_H
#define NUTATE_SHA256_H

#include <stddef.h>
#include <stdint.h>

typedef struct nt_sha256 {
	uint32_t h[8];
	uint64_t bytes;      /* hashed so far */
	unsigned char block[64];
	size_t used;         /* bytes in block */
	/* the compression of n blocks: the processor's SHA instructions
	 * where it has them (x86-64), else FIPS 180-4 in plain C */
	void (*compress)(uint32_t h[8], const unsigned char *p, size_t n);
} nt_sha256;

void nt_sha256_init(nt_sha256 *s);
/* The same with the plain C compression whatever the processor has (the
 * tests compare the two). */
void nt_sha256_init_plain(nt_sha256 *s);
/* 1 when nt_sha256_init takes the processor's SHA instructions. */
int nt_sha256_accelerated(void);
void nt_sha256_add(nt_sha256 *s, const void *data, size_t len);
/* The digest as 64 lowercase hex digits and a NUL, into hex. */
void nt_sha256_hex(nt_sha256 *s, char hex[65]);

/* The digest of len bytes at data, as hex. */
void nt_sha256_of(const void *data, size_t len, char hex[65]);

/* The digest of the regular file at path, as hex: 0, or -1 (hex "") when
 * it cannot be read. */
int nt_sha256_file(const char *path, char hex[65]);

#endif
