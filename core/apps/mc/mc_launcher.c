/* mc_launcher.c - whether an MPI launcher started this process, from the
 * environment it gives its ranks.  Compiled with and without MPI: a build
 * with MPI joins the job (cmd_mc.c, mc_mpi.c); a build without refuses a
 * job of more than one rank, whose ranks would each fly the whole
 * campaign, the same one, into the same directory. */
#include <stdlib.h>

#include "mc.h"

/* The number in a launcher's size variable, or 2 (more than one, as far
 * as anyone can tell) when it is not a count. */
static int ranks_in(const char *s)
{
	char *end;
	long n = strtol(s, &end, 10);
	return end != s && !*end && n >= 1 ? (n > 2 ? 2 : (int)n) : 2;
}

int nt_mc_launched_ranks(void)
{
	/* The launchers that say how many ranks they started: Open MPI's
	 * mpirun, PMI (srun --mpi=pmi2, MPICH's hydra), MVAPICH. */
	static const char *const sizes[] = { "OMPI_COMM_WORLD_SIZE",
					     "PMI_SIZE",
					     "MV2_COMM_WORLD_SIZE", NULL };
	/* Those that name only this rank, or the ranks on this host:
	 * PMIx (srun --mpi=pmix), PMI, hydra. */
	static const char *const others[] = { "PMIX_RANK", "PMI_RANK",
					      "MPI_LOCALNRANKS", NULL };
	int ranks = 0;
	for (size_t i = 0; sizes[i]; i++) {
		const char *s = getenv(sizes[i]);
		int n = s ? ranks_in(s) : 0;
		if (n > ranks)
			ranks = n;
	}
	for (size_t i = 0; !ranks && others[i]; i++)
		if (getenv(others[i]))
			ranks = 2;
	return ranks;
}
