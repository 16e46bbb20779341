/* mc_mpi.c - the ranks of a distributed `nutate mc` campaign talk over
 * MPI_COMM_WORLD (built with meson -Dmpi=true only; see mc.h).
 *
 * Only three collectives are needed: rank 0 broadcasts which runs are
 * already done (--resume), gathers each round's rows, and every rank
 * learns whether any rank wants to stop. */
#include <limits.h>
#include <mpi.h>
#include <stdlib.h>
#include <string.h>

#include "mc.h"

static int bcast(void *ctx, void *buf, size_t bytes)
{
	(void)ctx;
	char *p = buf;
	while (bytes) {
		int n = bytes > INT_MAX ? INT_MAX : (int)bytes;
		if (MPI_Bcast(p, n, MPI_BYTE, 0, MPI_COMM_WORLD) != MPI_SUCCESS)
			return -1;
		p += n;
		bytes -= (size_t)n;
	}
	return 0;
}

static int gather(void *ctx, const void *mine, size_t bytes, void *all,
		  const size_t *counts)
{
	(void)ctx;
	int rank, size;
	MPI_Comm_rank(MPI_COMM_WORLD, &rank);
	MPI_Comm_size(MPI_COMM_WORLD, &size);
	int *rc = NULL, *displ = NULL, ok = 1;
	if (rank == 0) {
		rc = malloc((size_t)size * sizeof *rc);
		displ = malloc((size_t)size * sizeof *displ);
		size_t off = 0;
		ok = rc && displ;
		for (int r = 0; ok && r < size; r++) {
			ok = counts[r] <= INT_MAX && off <= INT_MAX;
			if (ok) {
				rc[r] = (int)counts[r];
				displ[r] = (int)off;
			}
			off += counts[r];
		}
		ok = ok && off <= INT_MAX;
	}
	/* Every rank must enter the gather; a rank-0 failure is reported
	 * after it (counts of zero). */
	if (rank == 0 && !ok) {
		free(rc), free(displ);
		rc = calloc((size_t)size, sizeof *rc);
		displ = calloc((size_t)size, sizeof *displ);
	}
	int r = MPI_Gatherv(mine, bytes > INT_MAX ? 0 : (int)bytes, MPI_BYTE,
			    all, rc, displ, MPI_BYTE, 0, MPI_COMM_WORLD);
	free(rc), free(displ);
	return r == MPI_SUCCESS && ok && bytes <= INT_MAX ? 0 : -1;
}

static int any(void *ctx, int flag)
{
	(void)ctx;
	int in = flag != 0, out = 1;
	if (MPI_Allreduce(&in, &out, 1, MPI_INT, MPI_LOR, MPI_COMM_WORLD) !=
	    MPI_SUCCESS)
		return 1;
	return out;
}

int nt_mc_mpi_start(nt_mc_comm *c, nutate_error *err)
{
	if (MPI_Init(NULL, NULL) != MPI_SUCCESS)
		return nutate_error_set(err, "MPI_Init failed");
	*c = (nt_mc_comm){ .bcast = bcast, .gather = gather, .any = any };
	MPI_Comm_rank(MPI_COMM_WORLD, &c->rank);
	MPI_Comm_size(MPI_COMM_WORLD, &c->size);
	return 0;
}

void nt_mc_mpi_end(nt_mc_comm *c)
{
	(void)c;
	MPI_Finalize();
}
