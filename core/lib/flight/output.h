/* output.h - the files a run leaves: DIR/trajectory.csv and
 * DIR/summary.ini.  The trajectory is written as trajectory.partial.csv
 * while the run goes and renamed to trajectory.csv only when the run
 * completed; the summary is written to a temporary name and renamed, so
 * a file that looks complete always is. */
#ifndef NUTATE_OUTPUT_H
#define NUTATE_OUTPUT_H

#include <stdio.h>

#include "simulation.h"

/* Two doubles in the lanes of a vector (the compiler's: SSE2 on
 * x86-64). */
typedef double nt_pair __attribute__((vector_size(2 * sizeof(double))));

/* The lock file a run holds in its output directory (flock). */
#define NT_OUTPUT_LOCK ".nutate.lock"

typedef struct nt_output {
	char dir[512];
	int lock_fd; /* NT_OUTPUT_LOCK, held from open to finish */
	FILE *trajectory;
	char *rows;       /* rows not yet written to it (output.c) */
	size_t rows_used; /* their bytes */
	int imperial;
	const nt_settings *settings;
	const nt_model *model; /* the one flown: its formulations' names */
	/* The directory as messages name it: "[output] directory" when it
	 * is the model's, else "output directory" (the caller's). */
	const char *what;
	/* The units of the chosen columns, as the rows convert them: the
	 * places (in the chosen order) of the numbers divided by their unit,
	 * with its value in SI, and of those written in degrees; the rest
	 * (time in s, ratios, SI units) are written as the flight holds
	 * them.  in_table_order: the chosen columns are the table's first
	 * ones, in its order (the default), so the row's values are its
	 * cells without being gathered. */
	unsigned char divided[NT_OUT_COLUMNS], in_degrees[NT_OUT_COLUMNS];
	double divisor[NT_OUT_COLUMNS];
	size_t n_divided, n_in_degrees;
	/* The same as each chosen column's divisor and factor (1 where it
	 * has none: x / 1 * 1 is x, to the bit), for rows of which more
	 * than half the columns convert (all_convert): then every column
	 * is divided and multiplied, two columns by one vector operation,
	 * where a loop over the places of each kind cost four times as
	 * many instructions a column. */
	nt_pair unit_divisor[NT_OUT_COLUMNS / 2], unit_factor[NT_OUT_COLUMNS / 2];
	int all_convert;
	int in_table_order;
	int any_amplitude;            /* an amplitude column is chosen */
	int any_reentry;              /* a re-entry column is chosen */
	/* Of the k-th chosen column: where the run of number columns from
	 * it ends (one past its last), 0 for a name column; the row's
	 * numbers go to the cell writer a run at a time. */
	unsigned char run_end[NT_OUT_COLUMNS];
} nt_output;

/* Every number column of row r of model m in SI, in nt_out_columns'
 * order (the formulation as its index in m, the event 1 on an event's
 * row; the text columns' places are left, what the run cannot give is
 * NaN); the amplitudes and the re-entry columns only when asked. */
void nt_column_values(double v[NT_OUT_COLUMNS], const nt_event_record *r,
		      const nt_model *m, int with_amplitudes,
		      int with_reentry);

/* What the run could not give, in v (of nt_column_values) as NaN, an
 * empty cell of the file: Mach without a speed of sound, the angle of
 * attack at no air speed.  (The observer's SI rows keep their 0.) */
void nt_column_unknowns(double v[NT_OUT_COLUMNS], const nt_event_record *r);

/* Create DIR (and parents), take its lock (refused, NT_EINVAL, while
 * another run holds it), remove results of an earlier run, open the
 * partial trajectory and write its header. */
int nt_output_open(nt_output *out, const nt_settings *s, const nt_model *m,
		   nt_err *err);

/* The observer that writes trajectory rows. */
nt_observer nt_output_observer(nt_output *out);

/* Close the trajectory (renamed when the run completed) and write the
 * summary, provenance (its [provenance] section, or NULL) at its end.  A
 * write failure (disk full) is reported in err and turns a completed
 * result into a failed one. */
int nt_output_finish(nt_output *out, nt_result *res, const char *config,
		     const char *provenance, nt_err *err);

#endif
