#!/bin/sh
# tests/mc/sensitivity.sh NUTATE CONFIG: `nutate sensitivity`
# - the azimuth's derivative of the crossrange is the downrange's arc per
#   radian (a geometric fact the flights must reproduce, within 1 %);
# - the linear covariance predicts the footprint a 2000-run campaign of
#   the same [dispersion] flies: sigmas within 10 %, CEP50 within 15 %;
# - mc's regression of the impacts on the inputs agrees with the
#   derivatives, and mc --linear shows the same prediction; with fewer
#   runs than it has unknowns it says it has no fit;
# - an event's time, downrange and speed derivatives are what two plain
#   runs give;
# - its files (and none of an earlier analysis), tornado.dat's columns
#   with their unit, an output directory created with its parents (and
#   removed again by an analysis that writes nothing), and bad uses exit
#   2.
nutate=$1
config=$2
. "$(dirname "$0")/../tools/checks.sh"

# (the plot and gnuplot's log of a failed one, as an earlier analysis
# left them: not drawn again, they go)
mkdir "$tmp/s" && : >"$tmp/s/tornado.svg" && : >"$tmp/s/tornado-gnuplot.log"
"$nutate" sensitivity "$config" -o "$tmp/s" --no-plot >"$tmp/out" ||
	fail "sensitivity exits $?"
[ ! -e "$tmp/s/tornado.svg" ] && [ ! -e "$tmp/s/tornado-gnuplot.log" ] ||
	fail "an earlier analysis's plot or gnuplot log was left"
for f in sensitivity.csv linear-covariance.ini tornado.dat tornado.gp; do
	[ -s "$tmp/s/$f" ] || fail "no $f"
done
# tornado.dat names its columns and their unit, as footprint.dat does,
# and the plot's axes carry the unit
[ "$(head -n 1 "$tmp/s/tornado.dat")" = "# nutate sensitivity: row, change at +1 sigma, change at -1 sigma (ft) of the impact's downrange and crossrange" ] ||
	fail "tornado.dat's header: '$(head -n 1 "$tmp/s/tornado.dat")'"
[ "$(grep -c '^# index [01]: \(down\|cross\)range change (ft) at +1 and -1 sigma, by row$' \
	"$tmp/s/tornado.dat")" -eq 2 ] || fail "tornado.dat's blocks do not say their unit"
[ "$(grep -c "^set xlabel '\(down\|cross\)range change (ft)'$" "$tmp/s/tornado.gp")" -eq 2 ] ||
	fail "tornado.gp's axes have no unit"
n=$(awk -F, 'NR > 1' "$tmp/s/sensitivity.csv" | wc -l)
[ "$n" -eq 8 ] || fail "sensitivity.csv has $n inputs, not the config's 8"
# d crossrange / d azimuth (ft per deg) against downrange * pi / 180
awk -F, 'NR == FNR && /^downrange =/ && down == "" { split($0, a, " "); down = a[3]; next }
	FNR > 1 && $1 == "initial.azimuth" {
		want = down * 3.141592653589793 / 180; got = $9
		if (got < 0.99 * want || got > 1.01 * want) {
			print "FAIL: d crossrange / d azimuth " got " ft/deg, " \
			      "the arc is " want; exit 1 }
	}' "$tmp/s/linear-covariance.ini" "$tmp/s/sensitivity.csv" || failed=1

# an event's state moves as two plain runs say: the turbulence boundary's
# time, downrange and speed with the flight path angle at its mean and
# at +1 sigma (the config's other values are their distributions' means;
# the flight stays in its plane, so the downrange on the nominal track is
# summary.ini's)
"$nutate" run "$config" -o "$tmp/r0" >/dev/null &&
	"$nutate" run "$config" -s 'initial.flight_path_angle=-74.9 deg' \
	-o "$tmp/r1" >/dev/null || fail "the plain runs exit $?"
tev() { awk -v k="$2" '/^\[event.turbulence\]/ { s = 1 } s && $1 == k { print $3; exit }' \
	"$1/summary.ini"; }
for q in time downrange speed; do
	col=$(head -n 1 "$tmp/s/sensitivity.csv" | tr ',' '\n' |
		grep -n "^event turbulence $q at +1 sigma" | cut -d: -f1)
	plus=$(awk -F, -v c="$col" '$1 == "initial.flight_path_angle" { print $c }' \
		"$tmp/s/sensitivity.csv")
	a=$(tev "$tmp/r0" $q) b=$(tev "$tmp/r1" $q)
	awk -v p="$plus" -v a="$a" -v b="$b" 'BEGIN {
		d = b - a; exit !(p != "" && d != 0 && (p - d)^2 <= 1e-12 + 1e-8 * d^2) }' ||
		fail "turbulence $q at +1 sigma: '$plus', the runs say $b - $a"
done

"$nutate" mc "$config" -n 2000 --linear --no-plot -o "$tmp/mc" >/dev/null ||
	fail "the campaign exits $?"
# --linear: the same prediction beside the campaign's, and on its plot
lin_mc=$(awk '/^\[linear\]/ { s = 1 } s && $1 == "sigma_downrange" { print $3; exit }' \
	"$tmp/mc/mc-summary.ini")
lin_s=$(awk '$1 == "sigma_downrange" { print $3; exit }' "$tmp/s/linear-covariance.ini")
awk -v a="$lin_mc" -v b="$lin_s" 'BEGIN { exit !(a > 0 && (a - b)^2 < 1e-12 * b^2) }' ||
	fail "mc --linear predicts sigma_downrange $lin_mc, sensitivity $lin_s"
grep -q "index 8 with lines.*linear prediction" "$tmp/mc/footprint.gp" ||
	fail "the footprint does not draw the linear prediction"
[ -s "$tmp/mc/sensitivity.csv" ] || fail "mc --linear wrote no sensitivity.csv"
value() { awk -v k="$2" '$1 == k { print $3; exit }' "$1"; }
for k in sigma_downrange sigma_crossrange cep50_mean; do
	lin=$(value "$tmp/s/linear-covariance.ini" $k)
	mc=$(value "$tmp/mc/mc-summary.ini" $k)
	tol=0.10; [ $k = cep50_mean ] && tol=0.15
	awk -v a="$lin" -v b="$mc" -v t="$tol" -v k="$k" 'BEGIN {
		if (!(a > 0 && b > 0 && a < b * (1 + t) && a > b * (1 - t))) {
			print "FAIL: " k ": linear " a ", Monte Carlo " b; exit 1 } }' ||
		failed=1
done

# mc's regression of the impacts on the inputs finds the same slopes as
# the derivatives (the dominant ones, within 1 %), and fits the footprint
slope() { awk -v k="$1" -v c="$2" '/^\[inputs\]/ { s = 1 }
	s && $1 == k { print $(c + 2); exit }' "$tmp/mc/mc-summary.ini"; }
deriv() { awk -F, -v k="$1" -v c="$2" '$1 == k { print $c }' \
	"$tmp/s/sensitivity.csv"; }
for pair in "initial.flight_path_angle 3 5" "initial.azimuth 4 9"; do
	set -- $pair
	a=$(slope "$1" "$2") b=$(deriv "$1" "$3")
	awk -v a="$a" -v b="$b" 'BEGIN { exit !(b != 0 && (a - b) / b < 0.01 &&
		(b - a) / b < 0.01) }' ||
		fail "$1: mc's slope $a, the derivative $b"
done
awk '/^\[inputs\]/ { s = 1 } s && $1 == "r2" { exit !($3 > 0.99 && $4 > 0.99) }' \
	"$tmp/mc/mc-summary.ini" || fail "the input fit's R^2 is not above 0.99"
# fewer ok runs than the fit's unknowns (8 inputs and a constant): no fit,
# said so, and not a fit of zeros
"$nutate" mc "$config" -n 6 -j 1 -o "$tmp/few" --no-plot >/dev/null ||
	fail "a 6-run campaign exits $?"
grep -q '^rows = ; undefined: fewer ok runs than inputs + 2' \
	"$tmp/few/mc-summary.ini" ||
	fail "6 ok runs and 8 inputs: [inputs] is not undefined"

"$nutate" sensitivity "$(dirname "$config")/../thesis/steep-low.ini" \
	-o "$tmp/n" 2>"$tmp/err"
[ $? -eq 2 ] && grep -q "no value to disperse" "$tmp/err" ||
	fail "a config without [dispersion] is not refused with exit 2"
"$nutate" sensitivity "$config" --bad 2>/dev/null
[ $? -eq 2 ] || fail "an unknown option is not refused with exit 2"
# the output directory is created with its parents, as mc's is; a file in
# its place is refused, with exit 2, before anything flies
"$nutate" sensitivity "$config" -o "$tmp/p/q/r" --no-plot >/dev/null &&
	[ -s "$tmp/p/q/r/sensitivity.csv" ] ||
	fail "-o DIR/SUB/SUB: the directory and its parents are not created"
# an analysis that writes nothing (its flights do not land) leaves no
# directory it made
"$nutate" sensitivity "$config" -o "$tmp/none/q" --no-plot \
	-s 'simulation.max_time=1 s' >/dev/null 2>&1
[ $? -eq 1 ] && [ ! -e "$tmp/none" ] ||
	fail "a failed analysis left the directories it made: $(ls -R "$tmp/none" 2>&1)"
: >"$tmp/plain"
"$nutate" sensitivity "$config" -o "$tmp/plain" --no-plot 2>"$tmp/err"
[ $? -eq 2 ] && grep -q "'$tmp/plain': it is not a directory" "$tmp/err" ||
	fail "-o FILE is not refused with exit 2: $(cat "$tmp/err")"

finish "sensitivity"
