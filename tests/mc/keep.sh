#!/bin/sh
# tests/mc/keep.sh NUTATE CONFIG: `nutate mc --keep` keeps the
# trajectories of the listed runs, or of the N worst by a quantity (the
# runs farthest from the campaign's mean, found here from mc.csv), each
# landing where its mc.csv row says; a run outside the campaign, or
# listed twice, is refused before anything flies; a campaign that keeps
# no run leaves no empty runs/; --force removes every file of the
# campaign it replaces (only those); a campaign not drawn (--no-plot)
# leaves no picture of an earlier stage.
nutate=$1
config=$2
. "$(dirname "$0")/../tools/checks.sh"

"$nutate" mc "$config" -n 12 -j 1 --no-plot -o "$tmp/w" \
	--keep 'worst 2 downrange' >"$tmp/out" || fail "the campaign exits $?"
# the two rows farthest from the mean downrange (column 14 of mc.csv)
want=$(awk -F, 'NR > 1 && $10 == "ok" { d[$1] = $14; s += $14; n++ }
	END { m = s / n
		for (k = 0; k < 2; k++) { b = ""
			for (r in d) if (!(r in used) && (b == "" ||
			    (d[r] - m)^2 > (d[b] - m)^2)) b = r
			used[b] = 1; printf "%s%s", k ? " " : "", b }
		print "" }' "$tmp/w/mc.csv")
got=$(sed -n 's/^kept: 2 runs in .*runs\/: //p' "$tmp/out")
[ "$got" = "$want" ] || fail "kept '$got', the two worst by downrange are '$want'"
for r in $want; do
	t=$(awk '/^\[impact\]/ { s = 1 } s && $1 == "time" { printf "%.6f", $3; exit }' \
		"$tmp/w/runs/run-$r/summary.ini")
	row=$(awk -F, -v r="$r" '$1 == r { print $11 }' "$tmp/w/mc.csv")
	[ -n "$t" ] && [ "$t" = "$row" ] ||
		fail "kept run $r lands at t = '$t' s, mc.csv says '$row'"
	[ -s "$tmp/w/runs/run-$r/trajectory.csv" ] ||
		fail "kept run $r has no trajectory"
done

"$nutate" mc "$config" -n 12 -j 1 --no-plot -o "$tmp/l" --keep 0,5 \
	>/dev/null || fail "--keep 0,5 exits $?"
[ -s "$tmp/l/runs/run-0/trajectory.csv" ] &&
	[ -s "$tmp/l/runs/run-5/trajectory.csv" ] &&
	[ "$(ls "$tmp/l/runs" | wc -l)" -eq 2 ] ||
	fail "--keep 0,5 did not keep exactly runs 0 and 5"

# --force replaces the campaign, its kept runs too
"$nutate" mc "$config" -n 12 -j 1 --no-plot -o "$tmp/l" --force --keep 1 \
	>/dev/null || fail "--force --keep 1 exits $?"
[ "$(ls "$tmp/l/runs")" = "run-1" ] ||
	fail "--force left the replaced campaign's runs: $(ls "$tmp/l/runs")"
# and every file it wrote that the new one does not write again: the
# --linear files, and the plots and gnuplot's log of a failed plot (put
# here as an earlier campaign's, a machine without gnuplot draws none)
"$nutate" mc "$config" -n 12 -j 1 --no-plot -o "$tmp/r" --linear \
	>/dev/null || fail "--linear exits $?"
for f in footprint.svg histograms.png mc-gnuplot.log tornado.svg \
	tornado-gnuplot.log notes.txt; do
	: >"$tmp/r/$f"
done
"$nutate" mc "$config" -n 10 -j 1 --no-plot -o "$tmp/r" --force \
	>/dev/null || fail "--force exits $?"
left=$(cd "$tmp/r" && ls)
[ "$left" = "$(printf '%s\n' footprint.dat footprint.gp histograms.dat \
	histograms.gp mc-provenance.ini mc-summary.ini mc.csv notes.txt)" ] ||
	fail "--force left the replaced campaign's files:" $left
# a resumed campaign not drawn again keeps no picture of its first part
: >"$tmp/r/footprint.svg" && : >"$tmp/r/mc-gnuplot.log"
"$nutate" mc "$config" -n 12 -j 1 --no-plot -o "$tmp/r" --resume \
	>/dev/null 2>&1 || fail "--resume exits $?"
[ ! -e "$tmp/r/footprint.svg" ] && [ ! -e "$tmp/r/mc-gnuplot.log" ] &&
	[ -s "$tmp/r/footprint.dat" ] ||
	fail "--resume --no-plot left the pictures of the campaign's first part"
# a run whose model is refused (an error row) has no files, and the
# line says only the runs kept
failures=$(dirname "$0")/failures.ini
"$nutate" mc "$failures" -n 40 -j 1 --no-plot -o "$tmp/f" >/dev/null
e=$(awk -F, '$4 == "error" { print $1; exit }' "$tmp/f/mc.csv")
o=$(awk -F, '$4 == "ok" { print $1; exit }' "$tmp/f/mc.csv")
"$nutate" mc "$failures" -n 40 -j 1 --no-plot -o "$tmp/f" --force \
	--keep "$o,$e" >"$tmp/out" 2>"$tmp/err" || fail "--keep $o,$e exits $?"
grep -q "^kept: 1 run in .*runs/: $o\$" "$tmp/out" &&
	grep -q "run $e has no files: its model is refused" "$tmp/err" &&
	[ "$(ls "$tmp/f/runs")" = "run-$o" ] ||
	fail "the error row $e was said kept, or the ok row $o was not"
# no run with files: no runs/ left empty
"$nutate" mc "$failures" -n 40 -j 1 --no-plot -o "$tmp/f" --force \
	--keep "$e" >"$tmp/out" 2>/dev/null || fail "--keep $e exits $?"
grep -q "^kept: no run\$" "$tmp/out" && [ ! -e "$tmp/f/runs" ] ||
	fail "--keep of an error row alone left: $(ls -a "$tmp/f/runs" 2>&1)"

"$nutate" mc "$config" -n 12 -o "$tmp/x" --keep 3,12 2>"$tmp/err"
[ $? -eq 2 ] && grep -q "run 12 is not in this campaign of 12 runs" \
	"$tmp/err" && [ ! -e "$tmp/x/mc.csv" ] ||
	fail "a run outside the campaign is not refused before flying"
for bad in 'worst 0 downrange' 'worst 3 altitude' '2,,3' 'x' '3,5,3'; do
	"$nutate" mc "$config" -n 12 -o "$tmp/y" --keep "$bad" 2>/dev/null
	[ $? -eq 2 ] || fail "--keep '$bad' is not refused with exit 2"
done

finish "keep"
