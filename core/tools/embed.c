/* embed.c - build-time tool: write a file's bytes as a C string constant,
 * so that `nutate run` with no config flies the built-in default case
 * even when installed away from the source tree.
 * Usage: embed INPUT OUTPUT SYMBOL */
#include <stdio.h>

int main(int argc, char **argv)
{
	if (argc != 4)
		return 2;
	FILE *in = fopen(argv[1], "rb"), *out = fopen(argv[2], "w");
	if (!in || !out)
		return 1;
	fprintf(out, "/* generated from %s */\nconst char %s[] = {\n", argv[1],
		argv[3]);
	/* bytes above 127 (UTF-8 text) as octal character constants, which
	 * a signed char holds without an overflow warning */
	for (int c, n = 0; (c = fgetc(in)) != EOF; n++)
		fprintf(out, c < 128 ? "%d,%s" : "'\\%03o',%s", c,
			n % 16 == 15 ? "\n" : "");
	fprintf(out, "0 };\n");
	return fclose(out) != 0 || ferror(in);
}
