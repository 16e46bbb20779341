#!/bin/sh
# tests/mc/replay.sh NUTATE CONFIG: `nutate mc CONFIG --replay I` flies run
# I of a campaign alone and lands where mc.csv's row I says (time,
# latitude, longitude and speed to the digits mc.csv prints); the
# `nutate run` command it prints does the same; bad uses exit 2.
nutate=$1
config=$2
. "$(dirname "$0")/../tools/checks.sh"

"$nutate" mc "$config" -n 6 -j 1 --no-plot -o "$tmp/campaign" >/dev/null ||
	fail "the campaign exits $?"
# time latitude longitude speed of row I of mc.csv, or of a summary.ini
# rounded as mc.csv writes them
row() { awk -F, -v i="$1" '$1 == i { print $11, $12, $13, $16 }' \
	"$tmp/campaign/mc.csv"; }
flown() {
	awk '/^\[/ { s = $0 } s == "[impact]" && ($1 == "time" ||
		$1 == "latitude" || $1 == "longitude" || $1 == "speed") {
		v[$1] = $3 }
		END { printf "%.6f %.9f %.9f %.4f\n", v["time"], v["latitude"],
			v["longitude"], v["speed"] }' "$1/summary.ini"
}
for i in 0 4; do
	"$nutate" mc "$config" --replay "$i" -o "$tmp/r$i" >"$tmp/out$i" ||
		fail "--replay $i exits $?"
	[ "$(flown "$tmp/r$i")" = "$(row "$i")" ] ||
		fail "replay $i lands at '$(flown "$tmp/r$i")', mc.csv says '$(row "$i")'"
	[ -s "$tmp/r$i/trajectory.csv" ] || fail "replay $i wrote no trajectory"
	# the printed command flies the same run
	cmd=$(sed -n 's/^replay of run [0-9]*: //p' "$tmp/out$i")
	[ -n "$cmd" ] || fail "replay $i printed no command"
	eval "set -- ${cmd#nutate run }"
	"$nutate" run "$@" -o "$tmp/c$i" >/dev/null || fail "the printed command exits $?"
	[ "$(flown "$tmp/c$i")" = "$(row "$i")" ] ||
		fail "the printed command of run $i lands elsewhere"
done
# the runs differ: replaying run 0 as run 4 would not pass
[ "$(row 0)" != "$(row 4)" ] || fail "runs 0 and 4 are the same"

"$nutate" mc "$config" --replay x -o "$tmp/x" 2>/dev/null
[ $? -eq 2 ] || fail "--replay x is not refused with exit 2"
"$nutate" mc "$config" --replay 3 -n 2 -o "$tmp/z" 2>"$tmp/err"
[ $? -eq 2 ] && grep -q "a campaign of 2 runs (-n) has the runs 0 to 1" \
	"$tmp/err" && [ ! -e "$tmp/z" ] ||
	fail "--replay 3 -n 2, a run outside the campaign, is not refused"
"$nutate" mc "$(dirname "$config")/../thesis/steep-low.ini" --replay 1 \
	-o "$tmp/y" 2>"$tmp/err"
[ $? -eq 2 ] && grep -q "no value to disperse" "$tmp/err" ||
	fail "--replay of a config without [dispersion] is not refused"

finish "replay"
