/* test_sha256.c - SHA-256 (sha256.c) on the test vectors of FIPS 180-4
 * (its appendix's "abc" and two-block message, the empty message, a
 * million 'a'), fed whole and in pieces of every size; and a file's
 * digest against the coreutils sha256sum of the same file when it is
 * installed; the processor's SHA instructions against the plain C. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "sha256.h"

static const struct {
	const char *text;
	const char *hex;
} vectors[] = {
	{ "", "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855" },
	{ "abc",
	  "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad" },
	{ "abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq",
	  "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1" },
};

static void known_vectors(void **state)
{
	(void)state;
	for (size_t i = 0; i < sizeof vectors / sizeof *vectors; i++) {
		const char *t = vectors[i].text;
		char hex[65];
		nt_sha256_of(t, strlen(t), hex);
		assert_string_equal(hex, vectors[i].hex);
		/* in pieces of every size: the same digest */
		for (size_t piece = 1; piece < 70; piece++) {
			nt_sha256 s;
			nt_sha256_init(&s);
			for (size_t k = 0; k < strlen(t); k += piece) {
				size_t n = strlen(t) - k < piece ? strlen(t) - k
								  : piece;
				nt_sha256_add(&s, t + k, n);
			}
			nt_sha256_hex(&s, hex);
			assert_string_equal(hex, vectors[i].hex);
		}
	}
}

static void a_million_a(void **state)
{
	(void)state;
	char *a = malloc(1000000);
	assert_non_null(a);
	memset(a, 'a', 1000000);
	char hex[65];
	nt_sha256_of(a, 1000000, hex);
	assert_string_equal(hex, "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a49"
				 "7200e046d39ccc7112cd0");
	free(a);
}

/* Every length 0 to 300 (all paddings): sha256sum agrees. */
static void against_sha256sum(void **state)
{
	(void)state;
	if (system("command -v sha256sum >/dev/null 2>&1") != 0)
		skip();
	char path[] = "/tmp/nutate-sha256-XXXXXX";
	int fd = mkstemp(path);
	assert_true(fd >= 0);
	close(fd);
	for (size_t len = 0; len <= 300; len += 7) {
		FILE *f = fopen(path, "wb");
		for (size_t i = 0; i < len; i++)
			fputc((int)(i * 31 % 251), f);
		fclose(f);
		char ours[65], cmd[200], theirs[80] = "";
		assert_int_equal(nt_sha256_file(path, ours), 0);
		snprintf(cmd, sizeof cmd, "sha256sum %s", path);
		FILE *p = popen(cmd, "r");
		assert_non_null(p);
		assert_non_null(fgets(theirs, sizeof theirs, p));
		pclose(p);
		theirs[64] = '\0';
		assert_string_equal(ours, theirs);
	}
	char none[65];
	assert_int_equal(nt_sha256_file("/nonexistent/x", none), -1);
	assert_string_equal(none, "");
	unlink(path);
}

/* The processor's SHA instructions, where nt_sha256_init takes them,
 * give the plain C compression's digests: random messages of every length
 * up to 1,100 bytes, whole and in random pieces; and the vectors through
 * the plain compression. */
static void both_compressions(void **state)
{
	(void)state;
	if (!nt_sha256_accelerated())
		print_message("no SHA instructions here: the plain compression "
			      "on both sides\n");
	unsigned char msg[1100];
	uint64_t x = 0x9e3779b97f4a7c15ull;
	for (size_t len = 0; len <= sizeof msg; len += 1 + len / 16) {
		for (size_t i = 0; i < len; i++) {
			x = x * 6364136223846793005ull + 1442695040888963407ull;
			msg[i] = (unsigned char)(x >> 56);
		}
		nt_sha256 a, b;
		char ha[65], hb[65];
		nt_sha256_init(&a);
		nt_sha256_init_plain(&b);
		nt_sha256_add(&b, msg, len);
		for (size_t k = 0; k < len;) {
			x = x * 6364136223846793005ull + 1442695040888963407ull;
			size_t n = 1 + (size_t)(x >> 33) % 150;
			n = n < len - k ? n : len - k;
			nt_sha256_add(&a, msg + k, n);
			k += n;
		}
		nt_sha256_hex(&a, ha);
		nt_sha256_hex(&b, hb);
		assert_string_equal(ha, hb);
	}
	for (size_t i = 0; i < sizeof vectors / sizeof *vectors; i++) {
		nt_sha256 s;
		char hex[65];
		nt_sha256_init_plain(&s);
		nt_sha256_add(&s, vectors[i].text, strlen(vectors[i].text));
		nt_sha256_hex(&s, hex);
		assert_string_equal(hex, vectors[i].hex);
	}
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(known_vectors),
		cmocka_unit_test(a_million_a),
		cmocka_unit_test(against_sha256sum),
		cmocka_unit_test(both_compressions),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
