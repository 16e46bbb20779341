#!/usr/bin/env bash
# tests/bench/peers/run.sh - the peers benchmark in one command (issue 12;
# docs/performance.md, "Peers").  From any directory:
#
#     tests/bench/peers/run.sh
#
# 1. installs what it needs from Debian's packages when missing (as root),
# 2. builds nutate with -Dpeers=true in its own build directory
#    (build-peers; PEERS_BUILD overrides), so the product build never sees
#    GSL (GPL) or SUNDIALS,
# 3. flies every corner with every peer method (tests/bench/peers/peers:
#    GSL, CVODE, ARKODE, tolerances swept), the monolithic loops (RK4 with
#    the steps swept, strang at the bands of configs/splitting/) and nutate
#    itself (configs/thesis with steps swept, rk4 and the
#    error-controlled dopri5/dop853 with tolerances swept, every schedule in
#    configs/schedules, the splittings of configs/splitting with their band
#    steps scaled from 1/4 to 8 times), reading [cost] and [impact]
#    from each summary.ini, and each of those flights again through the
#    library API without output (tests/bench/peers/nutate_api), and the
#    fastest of those and the fastest peer again side by side, flight for
#    flight in one process (peers --pair),
# 4. counts instructions with callgrind: nutate against the monolithic loop
#    on steep-low, quaternion, RK4 at 1/16 s, and on the strang flight of
#    configs/splitting/strang-steep-low.ini,
# 5. regenerates the tables, the work-precision plots
#    (docs/performance/peers-*.png) and the "## Peers" section of
#    docs/performance.md (report.py; nothing else in the file is touched).
#
# Results (CSV, callgrind output, annotations) stay in
# $PEERS_BUILD/peers-results.  PEERS_QUICK=1 flies steep-low only and does
# not touch docs/ (a smoke test of the pipeline).
set -euo pipefail
cd "$(dirname "$0")/../../.."
root=$PWD
build=${PEERS_BUILD:-build-peers}
out=$build/peers-results
quick=${PEERS_QUICK:-0}

packages="meson ninja-build gcc libc6-dev pkg-config libinih-dev libcmocka-dev
	libgsl-dev libsundials-dev valgrind gnuplot-nox python3"
# shellcheck disable=SC2086
if ! dpkg -s $packages >/dev/null 2>&1; then
	if [ "$(id -u)" -ne 0 ]; then
		echo "run.sh: missing packages; run: sudo apt-get install" $packages >&2
		exit 2
	fi
	export DEBIAN_FRONTEND=noninteractive
	apt-get update -qq
	# shellcheck disable=SC2086
	apt-get install -y -qq $packages >/dev/null
fi

if [ ! -f "$build/build.ninja" ]; then
	meson setup "$build" -Dpeers=true -Dbuildtype=debugoptimized >/dev/null
else
	meson configure "$build" -Dpeers=true >/dev/null
fi
ninja -C "$build" >/dev/null
nutate=$build/core/nutate
peers=$build/tests/bench/peers/peers
mono=$build/tests/bench/peers/monolithic
api=$build/tests/bench/peers/nutate_api

rm -rf "$out"
mkdir -p "$out/runs"
corners="steep-low steep-high shallow-low shallow-high"
[ "$quick" = 1 ] && corners=steep-low

echo "run.sh: peers (GSL, CVODE, ARKODE) ..." >&2
: >"$out/peers.csv"
for c in $corners; do
	if [ -s "$out/peers.csv" ]; then
		"$peers" "$c" | tail -n +2 >>"$out/peers.csv"
	else
		"$peers" "$c" >>"$out/peers.csv"
	fi
done
echo "run.sh: monolithic loop ..." >&2
"$mono" >"$out/monolithic.csv"

# ---- nutate ------------------------------------------------------------------

# The fields of one summary.ini as a CSV row tail (status ... amp_min,note).
summary_row() {
	awk -v wall="$2" -v cpu="$3" '
	/^\[/ { sec = $0; next }
	sec == "[run]" && $1 == "status" { status = $3 }
	sec == "[impact]" && $1 == "time" { ti = $3 }
	sec == "[impact]" && $1 == "speed" { sp = $3 }
	sec == "[impact]" && $1 == "position" { x = $3; y = $4; z = $5 }
	sec == "[event.turbulence]" && $1 == "time" { t1 = $3 }
	sec == "[cost]" && $1 == "rhs_evaluations" { rhs = $3 }
	sec == "[cost]" && $1 == "steps" { steps = $3 }
	END {
		ok = status == "completed" && x != ""
		printf "%s,%s,%s,%s,%s,%s,%s,%s,%s,%s,%s,", ok ? "ok" : "failed",
		       rhs, steps, wall, cpu, t1, ti, sp, x, y, z
	}' "$1"
}

# Reference impact positions (the spec's table), for the error column.
ref_xyz() {
	case $1 in
	steep-low) echo "20899583.4330 6.4942 127115.4145" ;;
	steep-high) echo "20899569.0420 6.7152 129459.8761" ;;
	shallow-low) echo "20894914.1771 -0.2673 459681.9925" ;;
	shallow-high) echo "20894583.7619 1.9758 474463.2963" ;;
	esac
}

# scale_bands CONFIG FACTOR: CONFIG with the step of every [policy] band
# (band = ALTITUDE UNIT FORMULATION STEP s, or below FORMULATION STEP s)
# times FACTOR.
scale_bands() {
	awk -v k="$2" '
	/^\[/ { policy = ($0 ~ /^\[policy\]/) }
	policy && /^band *=/ && $NF == "s" {
		$(NF - 1) = sprintf("%.6g", $(NF - 1) * k)
	}
	{ print }' "$1"
}

n_run=0
# nutate_point CORNER METHOD FORMULATION KIND PARAM CONFIG [-s KEY=VALUE]...
# Flies CONFIG (up to 3 times when a flight takes under 50 ms, keeping the
# fastest wall and CPU time of the summaries) and appends one CSV row.
nutate_point() {
	local corner=$1 method=$2 form=$3 kind=$4 param=$5 config=$6
	shift 6
	local dir=$out/runs/run$((n_run += 1)) wall="" cpu="" w c
	for _ in 1 2 3; do
		if ! "$nutate" run "$config" -o "$dir" "$@" >/dev/null 2>&1; then
			break
		fi
		w=$(awk '/^wall_time/ {print $3}' "$dir/summary.ini")
		c=$(awk '/^cpu_time/ {print $3}' "$dir/summary.ini")
		wall=$(awk -v a="$wall" -v b="$w" 'BEGIN {print (a == "" || b + 0 < a + 0) ? b : a}')
		cpu=$(awk -v a="$cpu" -v b="$c" 'BEGIN {print (a == "" || b + 0 < a + 0) ? b : a}')
		awk -v w="$w" 'BEGIN {exit !(w + 0 < 0.05)}' || break
	done
	local row sets=()
	if [ -f "$dir/summary.ini" ]; then
		row=$(summary_row "$dir/summary.ini" "$wall" "$cpu")
	else
		row="failed,,,,,,,,,,,"
	fi
	nutate_row "$corner" nutate "$method" "$form" "$kind" "$param" "$row"
	rm -rf "$dir"
	# the same flight through the library, no output (nutate_api)
	while [ $# -gt 0 ]; do
		[ "$1" = -s ] && sets+=("$2") && shift
		shift
	done
	row=$(NUTATE_PLUGIN_PATH=$build/plugins "$api" "$config" \
		${sets[@]+"${sets[@]}"} 2>/dev/null) || row="failed,,,,,,,,,,,"
	# the note: how to fly it again (config|set|...), for the side by side
	local how=$config
	for v in ${sets[@]+"${sets[@]}"}; do how="$how|$v"; done
	nutate_row "$corner" nutate-api "$method" "$form" "$kind" "$param" \
		"$row" "$how"
}

# nutate_row CORNER TOOL METHOD FORMULATION KIND PARAM ROW [NOTE]: one CSV
# row of nutate.csv, with the impact's distance from the spec's reference;
# NOTE (no commas) in the last column.
nutate_row() {
	local note=${8:-}
	# shellcheck disable=SC2046
	set -- "$1" "$2" "$3" "$4" "$5" "$6" "$7" $(ref_xyz "$1")
	echo "$1,$2,$3,$4,$5,$6,$7" | awk -F, -v OFS=, -v note="$note" \
		-v rx="$8" -v ry="$9" -v rz="${10}" '{
		err = ""
		if ($7 == "ok")
			err = sprintf("%.6g", sqrt(($15 - rx)^2 + ($16 - ry)^2 + ($17 - rz)^2))
		print $1, $2, $3, $4, $5, $6, $7, $8, $9, $10, $11, $12, $13, $14,
		      $15, $16, $17, err, 0, "", note
	}' >>"$out/nutate.csv"
}

echo "run.sh: nutate sweeps and schedules ..." >&2
head -n 1 "$out/monolithic.csv" >"$out/nutate.csv"
# the sweeps of common.h: steps 4 s .. 1/1024 s, tolerances 1e-1 .. 1e-13
steps=$(awk 'BEGIN {for (i = 0; i <= 48; i++) printf "%.17g ", 2^(2 - i / 4)}')
tols=$(awk 'BEGIN {for (i = 0; i <= 48; i++) printf "%.6g ", 10^(-1 - i / 4)}')
# the splittings' band steps: a quarter of those configured to 8 times
# them, four a factor of two
scales=$(awk 'BEGIN {for (i = -8; i <= 12; i++) printf "%.6g ", 2^(i / 4)}')
mkdir -p "$out/splitting"
for c in $corners; do
	thesis=configs/thesis/$c.ini
	angmom=configs/formulations/angular-momentum-$c.ini
	for h in $steps; do
		nutate_point "$c" rk4 quaternion step "$h" "$thesis" -s "policy.step=$h s"
		nutate_point "$c" rk4 angular-momentum step "$h" "$angmom" -s "policy.step=$h s"
	done
	for integ in dopri5 dop853; do
		for tol in $tols; do
			for pair in "quaternion $thesis" "angular-momentum $angmom"; do
				# shellcheck disable=SC2086
				set -- $pair
				nutate_point "$c" "$integ" "$1" tol "$tol" "$2" \
					-s "simulation.integrator=$integ" \
					-s "simulation.rtol=$tol" -s "simulation.atol=$tol"
			done
		done
	done
	for f in configs/schedules/*-"$c".ini; do
		[ -f "$f" ] || continue
		nutate_point "$c" "$(basename "$f" "-$c.ini")" schedule point 0 "$f"
	done
	# the splittings swept as the peers' steps are: every band's step
	# scaled by the factor (a config of its own in $out/splitting)
	for f in configs/splitting/*-"$c".ini; do
		[ -f "$f" ] || continue
		name=$(basename "$f" "-$c.ini")
		for k in $scales; do
			scaled=$out/splitting/$name-$c-$k.ini
			scale_bands "$f" "$k" >"$scaled"
			nutate_point "$c" "$name" splitting scale "$k" "$scaled"
		done
	done
done

# The fastest of nutate's library and the fastest peer, within 1 ft and
# within 0.01 ft, again side by side: flight for flight in one process
# (peers --pair), so that both meet the same slow spells of the machine.
echo "run.sh: the fastest, side by side ..." >&2
echo "threshold_ft,corner,peer,formulation,param,peer_wall_s,nutate_wall_s,fastest_ratio,median_ratio,rounds" \
	>"$out/pairs.csv"
python3 tests/bench/peers/report.py "$out" --winners |
	while IFS=$'\t' read -r thr corner peer form param how; do
		IFS='|' read -r -a fly <<<"$how"
		row=$(NUTATE_PLUGIN_PATH=$build/plugins "$peers" --pair \
			"$corner" "$peer" "$form" "$param" "${fly[@]}" \
			2>/dev/null) || row="$corner,$peer,$form,$param,,,,,"
		echo "$thr,$row" >>"$out/pairs.csv"
	done

# ---- instruction counts -------------------------------------------------------

echo "run.sh: callgrind ..." >&2
cg_total() { awk '/^(summary|totals):/ {print $2; exit}' "$1"; }
# cg_row RUN DIR: RUN's row of callgrind.csv, its steps and evaluations
# from the summary.ini of the nutate run in $out/cg-DIR.
cg_row() {
	local summary=$out/cg-$2/summary.ini
	echo "$1,$(cg_total "$out/callgrind.$1"),$(awk '/^steps/ {print $3}' \
		"$summary"),$(awk '/^rhs_evaluations/ {print $3}' "$summary")"
}
# cg_mono_row RUN: the same from the monolithic loop's CSV, $out/cg-RUN.csv.
cg_mono_row() {
	local csv=$out/cg-$1.csv
	echo "$1,$(cg_total "$out/callgrind.$1"),$(awk -F, 'NR == 2 {print $9}' \
		"$csv"),$(awk -F, 'NR == 2 {print $8}' "$csv")"
}
valgrind --tool=callgrind --toggle-collect=nt_simulate \
	--callgrind-out-file="$out/callgrind.nutate" \
	"$nutate" run configs/thesis/steep-low.ini -o "$out/cg-nutate" \
	>/dev/null 2>"$out/callgrind-nutate.log"
valgrind --tool=callgrind --toggle-collect=nt_simulate \
	--callgrind-out-file="$out/callgrind.nutate-quiet" \
	"$nutate" run configs/thesis/steep-low.ini -o "$out/cg-nutate-quiet" \
	-s "output.interval=1000 s" >/dev/null 2>"$out/callgrind-nutate-quiet.log"
valgrind --tool=callgrind --toggle-collect=mono_fly \
	--callgrind-out-file="$out/callgrind.mono" \
	"$mono" steep-low quaternion 0.0625 >"$out/cg-mono.csv" \
	2>"$out/callgrind-mono.log"
# the same RK4 flight with the angular-momentum formulation, against the
# loop on the same equations
valgrind --tool=callgrind --toggle-collect=nt_simulate \
	--callgrind-out-file="$out/callgrind.nutate-am" \
	"$nutate" run configs/formulations/angular-momentum-steep-low.ini \
	-o "$out/cg-nutate-am" -s "output.interval=1000 s" \
	-s "policy.step=1/16 s" >/dev/null 2>"$out/callgrind-nutate-am.log"
valgrind --tool=callgrind --toggle-collect=mono_fly \
	--callgrind-out-file="$out/callgrind.mono-am" \
	"$mono" steep-low angular-momentum 0.0625 >"$out/cg-mono-am.csv" \
	2>"$out/callgrind-mono-am.log"
# the strang flight of configs/splitting/strang-steep-low.ini: nutate run
# (rows at the events), the flight alone (bench_throughput, no observer)
# and the monolithic strang loop
valgrind --tool=callgrind --toggle-collect=nt_simulate \
	--callgrind-out-file="$out/callgrind.nutate-strang" \
	"$nutate" run configs/splitting/strang-steep-low.ini \
	-o "$out/cg-nutate-strang" -s "output.interval=1000 s" \
	>/dev/null 2>"$out/callgrind-nutate-strang.log"
NUTATE_PLUGIN_PATH=$build/plugins valgrind --tool=callgrind \
	--toggle-collect=nt_simulate \
	--callgrind-out-file="$out/callgrind.nutate-strang-bare" \
	"$build/tests/bench/bench_throughput" \
	configs/splitting/strang-steep-low.ini 1 \
	>/dev/null 2>"$out/callgrind-nutate-strang-bare.log"
valgrind --tool=callgrind --toggle-collect=mono_strang_fly \
	--callgrind-out-file="$out/callgrind.mono-strang" \
	"$mono" steep-low strang bands >"$out/cg-mono-strang.csv" \
	2>"$out/callgrind-mono-strang.log"
# the same flight at a sixteenth of every band's step (about 470 steps):
# the four events spread thin, what a step itself costs either way
scale_bands configs/splitting/strang-steep-low.ini 0.0625 \
	>"$out/strang-steep-low-16.ini"
"$nutate" run "$out/strang-steep-low-16.ini" -o "$out/cg-nutate-strang-16" \
	-s "output.interval=1000 s" >/dev/null
NUTATE_PLUGIN_PATH=$build/plugins valgrind --tool=callgrind \
	--toggle-collect=nt_simulate \
	--callgrind-out-file="$out/callgrind.nutate-strang-16" \
	"$build/tests/bench/bench_throughput" "$out/strang-steep-low-16.ini" 1 \
	>/dev/null 2>"$out/callgrind-nutate-strang-16.log"
valgrind --tool=callgrind --toggle-collect=mono_strang_fly \
	--callgrind-out-file="$out/callgrind.mono-strang-16" \
	"$mono" steep-low strang bands 0.0625 >"$out/cg-mono-strang-16.csv" \
	2>"$out/callgrind-mono-strang-16.log"
for k in nutate nutate-quiet mono nutate-am mono-am nutate-strang \
	nutate-strang-bare mono-strang nutate-strang-16 mono-strang-16; do
	callgrind_annotate --auto=no --inclusive=yes "$out/callgrind.$k" \
		>"$out/annotate-$k-inclusive.txt" 2>/dev/null
	callgrind_annotate --auto=no "$out/callgrind.$k" \
		>"$out/annotate-$k-self.txt" 2>/dev/null
done
{
	echo "run,instructions,steps,rhs_evaluations"
	cg_row nutate nutate
	cg_row nutate-quiet nutate-quiet
	cg_mono_row mono
	cg_row nutate-am nutate-am
	cg_mono_row mono-am
	cg_row nutate-strang nutate-strang
	cg_row nutate-strang-bare nutate-strang # the same flight's counts
	cg_row nutate-strang-16 nutate-strang-16
	cg_mono_row mono-strang
	cg_mono_row mono-strang-16
} >"$out/callgrind.csv"

# ---- the machine --------------------------------------------------------------

{
	echo "cpu=$(lscpu | sed -n 's/^Model name: *//p' | head -n 1)"
	echo "cores=$(nproc)"
	echo "gcc=$(gcc --version | head -n 1)"
	echo "gsl=$(dpkg-query -W -f '${Version}' libgsl-dev)"
	echo "sundials=$(dpkg-query -W -f '${Version}' libsundials-dev)"
	echo "sundials_api=$(sed -n 's/^#define SUNDIALS_VERSION "\(.*\)"/\1/p' \
		/usr/include/sundials/sundials_config.h)"
	echo "cvode_so=$(basename "$(readlink -f /usr/lib/x86_64-linux-gnu/libsundials_cvode.so)")"
	echo "arkode_so=$(basename "$(readlink -f /usr/lib/x86_64-linux-gnu/libsundials_arkode.so)")"
	echo "valgrind=$(valgrind --version)"
	echo "buildtype=$(meson introspect --buildoptions "$build" |
		python3 -c 'import json,sys; print(next(o["value"] for o in json.load(sys.stdin) if o["name"] == "buildtype"))')"
	echo "load=$(cut -d' ' -f1-3 /proc/loadavg)"
	echo "date=$(date -u +%Y-%m-%d)"
} >"$out/machine.txt"

echo "run.sh: report ..." >&2
if [ "$quick" = 1 ]; then
	python3 tests/bench/peers/report.py "$out" --no-docs
else
	python3 tests/bench/peers/report.py "$out"
fi
case $out in
/*) echo "run.sh: done; results in $out" >&2 ;;
*) echo "run.sh: done; results in $root/$out" >&2 ;;
esac
