/* output_columns.h - the columns trajectory.csv can hold, by name: the
 * vocabulary of `[output] columns` (output_columns.c), read by the
 * settings to validate a choice and by the output to write it. */
#ifndef NUTATE_OUTPUT_COLUMNS_H
#define NUTATE_OUTPUT_COLUMNS_H

#include <stddef.h>

/* What a column measures, which fixes its unit in si and imperial. */
typedef enum nt_column_kind {
	NT_COL_TIME, NT_COL_LENGTH, NT_COL_DEG, NT_COL_SPEED,
	NT_COL_PRESSURE, NT_COL_ONE, NT_COL_RATE, NT_COL_ACCEL,
	NT_COL_MOMENTUM, NT_COL_RAD, NT_COL_TEXT, NT_COL_G, NT_COL_HEAT_FLUX,
	NT_COL_INDEX, /* a number standing for a name; its header has the key */
	NT_COL_HEAT_LOAD, NT_COL_MASS, NT_COL_INERTIA
} nt_column_kind;

typedef struct nt_out_column {
	const char *name;
	nt_column_kind kind;
	const char *what;
} nt_out_column;

/* The table, in the default order: the first NT_OUT_DEFAULT are the
 * default columns, all numbers; then up to NT_OUT_AMPLITUDES_END the
 * amplitudes and phases of `[output] amplitudes`; then the columns chosen
 * only by name: the re-entry ones and the names as text.  Indices: */
enum { NT_OUT_DEFAULT = 34, NT_OUT_AMPLITUDES_END = 41, NT_OUT_COLUMNS = 54 };
enum { NT_COLUMN_FORMULATION = 31, NT_COLUMN_EVENT = 33,
       NT_COLUMN_G_LOAD = 41, NT_COLUMN_HEADING, NT_COLUMN_SIDESLIP,
       NT_COLUMN_BANK, NT_COLUMN_HEATING, NT_COLUMN_HEAT_LOAD,
       NT_COLUMN_MASS, NT_COLUMN_IXX, NT_COLUMN_IYY, NT_COLUMN_IZZ,
       NT_COLUMN_CM_X, NT_COLUMN_FORMULATION_NAME,
       NT_COLUMN_EVENT_NAME };
/* The columns after the amplitudes that are numbers (re-entry, body). */
enum { NT_OUT_REENTRY = NT_COLUMN_FORMULATION_NAME - NT_OUT_AMPLITUDES_END };
extern const nt_out_column nt_out_columns[NT_OUT_COLUMNS];

/* The unit of a kind in the header ("" for text), and the SI value of
 * one such unit (1 for text; degrees are written as radians times
 * 180/pi, as everywhere in nutate's files). */
const char *nt_out_column_unit(nt_column_kind k, int imperial);
double nt_out_column_scale(nt_column_kind k, int imperial);

/* The value si of a column of kind k in the file's unit, scale being
 * nt_out_column_scale(k, ...): degrees are radians times 180/pi, as
 * everywhere in nutate's files, the rest are divided by their unit. */
static inline double nt_out_column_in_file(nt_column_kind k, double si,
					   double scale)
{
	return k == NT_COL_DEG ? si * (180 / 3.14159265358979323846)
			       : si / scale;
}

/* The choice of `[output] columns = text` as indices into nt_out_columns,
 * *n of them: "default" (with the amplitudes when amplitudes is set) or
 * names separated by commas or blanks, each once; amplitudes adds the
 * amplitude columns not chosen.  -1 with a message in msg naming the bad word. */
int nt_out_columns_choose(const char *text, int amplitudes,
			  unsigned char pick[NT_OUT_COLUMNS], size_t *n,
			  char *msg, size_t len);

#endif
