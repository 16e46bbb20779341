#!/bin/sh
# tests/mc/until.sh NUTATE CONFIG: `nutate mc --until 'cep90 rel 2%'`
# stops at the first step whose 95 % interval of CEP90 is within 2 % of
# it (a campaign of one step fewer is not), at the same run for -j 1 and
# -j 2 and after a resume, with the same files; a target the run limit
# cannot meet exits 1 and says so; a bad target exits 2.
nutate=$1
config=$2
. "$(dirname "$0")/../tools/checks.sh"
undated() { grep -v '^date = ' "$1"; }

"$nutate" mc "$config" -n 100000 --until 'cep90 rel 2%' -j 1 --no-plot \
	-o "$tmp/a" >"$tmp/out" || fail "--until exits $?"
n=$(awk '$1 == "runs" { print $3; exit }' "$tmp/a/mc-summary.ini")
grep -q "^until_met = yes" "$tmp/a/mc-summary.ini" || fail "until_met is not yes"
[ "$n" -ge 2000 ] && [ "$n" -lt 100000 ] || fail "stopped at '$n' runs"
[ "$(($(wc -l <"$tmp/a/mc.csv") - 1))" -eq "$n" ] || fail "mc.csv has not $n rows"
# the interval at the stop is within 2 %, one step before it is not
# [confidence] cep90_mean = LO HI ft: half its width; [cep]: the value
half() { awk '$1 == "cep90_mean" && NF == 5 { print ($4 - $3) / 2 }' "$1"; }
value() { awk '/^\[cep\]/ { s = 1 } s && $1 == "cep90_mean" { print $3; exit }' "$1"; }
w=$(half "$tmp/a/mc-summary.ini") v=$(value "$tmp/a/mc-summary.ini")
awk -v w="$w" -v v="$v" 'BEGIN { exit !(w / v <= 0.02) }' ||
	fail "at $n runs the half width $w is not within 2 % of $v"
"$nutate" mc "$config" -n $((n - 1000)) -j 1 --no-plot -o "$tmp/b" >/dev/null ||
	fail "the campaign one step before exits $?"
w=$(half "$tmp/b/mc-summary.ini") v=$(value "$tmp/b/mc-summary.ini")
awk -v w="$w" -v v="$v" 'BEGIN { exit !(w / v > 0.02) }' ||
	fail "at $((n - 1000)) runs the target was met already ($w of $v)"

"$nutate" mc "$config" -n 100000 --until 'cep90 rel 2%' -j 2 --no-plot \
	-o "$tmp/c" >/dev/null || fail "--until -j 2 exits $?"
"$nutate" mc "$config" -n 3000 -j 1 --no-plot -o "$tmp/d" >/dev/null &&
	"$nutate" mc "$config" -n 100000 --until 'cep90 rel 2%' --resume \
	--no-plot -o "$tmp/d" >/dev/null || fail "--until --resume exits $?"
for d in c d; do
	cmp -s "$tmp/a/mc.csv" "$tmp/$d/mc.csv" &&
		[ "$(undated "$tmp/a/mc-summary.ini")" = \
		  "$(undated "$tmp/$d/mc-summary.ini")" ] ||
		fail "the campaign of $d differs from the first"
done

"$nutate" mc "$config" -n 2000 --until 'cep90 rel 0.5%' --no-plot \
	-o "$tmp/e" >/dev/null 2>"$tmp/err"
[ $? -eq 1 ] && grep -q "was not met within the 2000 runs" "$tmp/err" &&
	grep -q "^until_met = no" "$tmp/e/mc-summary.ini" ||
	fail "an unreachable target does not exit 1 with its reason"
# no run reaches the ground: no interval, said so, never a nan
"$nutate" mc "$config" -n 1000 --until 'cep90 rel 50%' --no-plot \
	-o "$tmp/g" -s 'simulation.max_time=1 s' >"$tmp/out" 2>"$tmp/err"
[ $? -eq 1 ] && grep -q "undefined: 0 ok impacts" "$tmp/out" &&
	! grep -qiw nan "$tmp/out" ||
	fail "with no ok impact the interval is not said to be undefined"
# the nominal run's status said once, not "failed: failed:"
grep -q "^nominal run: failed: formulation" "$tmp/out" &&
	grep -q "did not reach the ground: failed: formulation" "$tmp/err" &&
	! grep -q "failed: failed" "$tmp/out" "$tmp/err" ||
	fail "the nominal run's failure is not said once"
for bad in 'cep90 rel 0%' 'cep95 rel 1%' 'cep90 1%'; do
	"$nutate" mc "$config" -n 2000 --until "$bad" -o "$tmp/f" 2>/dev/null
	[ $? -eq 2 ] || fail "--until '$bad' is not refused with exit 2"
done
finish "until"
