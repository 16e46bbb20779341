#!/bin/sh
# tests/mc/launcher.sh NUTATE CONFIG MPI: a build without MPI (MPI is
# "false") that an MPI launcher starts as one of several ranks refuses,
# with exit 2 and one line saying why, before it flies or writes
# anything, and so does --replay; a launcher's single rank, or --no-mpi,
# flies as usual.
# Skipped (77) in an MPI build, where the same variables join an MPI job.
nutate=$1
config=$2
[ "$3" = false ] || { echo "skip: an MPI build joins the launcher's job"; exit 77; }
. "$(dirname "$0")/../tools/checks.sh"
# what mpirun, srun and hydra tell their ranks; none is this test's own
unset OMPI_COMM_WORLD_SIZE PMIX_RANK PMI_RANK PMI_SIZE MPI_LOCALNRANKS \
	MV2_COMM_WORLD_SIZE

for var in OMPI_COMM_WORLD_SIZE=2 PMI_SIZE=4 MV2_COMM_WORLD_SIZE=3 \
	PMIX_RANK=0 PMI_RANK=1 MPI_LOCALNRANKS=2; do
	env "$var" "$nutate" mc "$config" -n 4 -j 1 --no-plot -o "$tmp/many" \
		>"$tmp/out" 2>"$tmp/err"
	rc=$?
	[ "$rc" -eq 2 ] || fail "$var: exit $rc, not 2"
	[ "$(wc -l <"$tmp/err")" -eq 1 ] &&
		grep -q "^nutate: mc: started by an MPI launcher, but this nutate is built without MPI: build it with meson -Dmpi=true, or run it without the launcher$" "$tmp/err" ||
		fail "$var: the message is '$(cat "$tmp/err")'"
	[ ! -s "$tmp/out" ] && [ ! -e "$tmp/many" ] ||
		fail "$var: it flew before refusing"
done

# --replay flies one run: refused under several ranks too, in any build
OMPI_COMM_WORLD_SIZE=2 "$nutate" mc "$config" --replay 2 -o "$tmp/replay" \
	>"$tmp/out" 2>"$tmp/err"
rc=$?
[ "$rc" -eq 2 ] || fail "--replay under a launcher: exit $rc, not 2"
grep -qx "nutate: mc: --replay flies one run of the campaign: run it without the MPI launcher (or with --no-mpi)" "$tmp/err" ||
	fail "--replay under a launcher: the message is '$(cat "$tmp/err")'"
[ ! -e "$tmp/replay" ] || fail "--replay under a launcher: it flew"

rows() { awk -F, 'NR > 1' "$1/mc.csv" | wc -l; }
for var in OMPI_COMM_WORLD_SIZE=1 "PMI_SIZE=1 PMI_RANK=0"; do
	dir=$tmp/one-$(echo "$var" | tr ' =' '__')
	env $var "$nutate" mc "$config" -n 4 -j 1 --no-plot -o "$dir" \
		>/dev/null 2>"$tmp/err" || fail "$var: exit $?: $(cat "$tmp/err")"
	[ "$(rows "$dir")" -eq 4 ] || fail "$var: mc.csv has not 4 rows"
done
OMPI_COMM_WORLD_SIZE=2 "$nutate" mc "$config" -n 4 -j 1 --no-plot --no-mpi \
	-o "$tmp/alone" >/dev/null 2>"$tmp/err" ||
	fail "--no-mpi under a launcher: exit $?: $(cat "$tmp/err")"

finish "launcher"
