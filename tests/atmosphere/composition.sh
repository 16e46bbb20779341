#!/bin/sh
# tests/atmosphere/composition.sh NUTATE SOURCE_ROOT: a plugin built on
# another through the real host (plugin ABI 1.4): the perturbed
# atmosphere of seed 0 flies the base's trajectory byte for byte, its
# base's section [atmosphere.base] reaches the base, a seed is the same
# flight twice and another seed another one, and a campaign drawing the
# seed spreads the impacts, each run flown again where mc.csv says.
nutate=$1
root=$2
. "$(dirname "$0")/../tools/checks.sh"
config=$root/configs/mc/steep-low-perturbed.ini
plain=$root/configs/mc/steep-low.ini

"$nutate" run "$config" -o "$tmp/p0" >/dev/null || fail "seed 0 exits $?"
"$nutate" run "$plain" -o "$tmp/base" >/dev/null || fail "the base exits $?"
cmp -s "$tmp/p0/trajectory.csv" "$tmp/base/trajectory.csv" ||
	fail "seed 0 does not fly the base's trajectory"
# the base's own section is read: a denser base lands elsewhere
"$nutate" run "$config" -s 'atmosphere.base.density0=3e-6 slug/ft^3' \
	-o "$tmp/dense" >/dev/null || fail "a denser base exits $?"
cmp -s "$tmp/p0/trajectory.csv" "$tmp/dense/trajectory.csv" &&
	fail "[atmosphere.base] density0 does not reach the base"
for run in 7:a 7:b 8:c; do
	"$nutate" run "$config" -s "atmosphere.seed=${run%:*}" \
		-o "$tmp/seed-${run#*:}" >/dev/null || fail "seed $run exits $?"
done
cmp -s "$tmp/seed-a/trajectory.csv" "$tmp/seed-b/trajectory.csv" ||
	fail "seed 7 is not the same flight twice"
cmp -s "$tmp/seed-a/trajectory.csv" "$tmp/seed-c/trajectory.csv" &&
	fail "seeds 7 and 8 fly the same"
cmp -s "$tmp/seed-a/trajectory.csv" "$tmp/p0/trajectory.csv" &&
	fail "seed 7 is not perturbed"

"$nutate" mc "$config" -n 40 -j 2 --no-plot -o "$tmp/mc" >/dev/null ||
	fail "the campaign exits $?"
sd=$(awk '/^sigma_downrange/ { print $3 }' "$tmp/mc/mc-summary.ini")
awk -v s="$sd" 'BEGIN { exit !(s > 0.5 && s < 500) }' ||
	fail "the campaign's downrange sigma is '$sd' ft"
"$nutate" mc "$config" --replay 17 -o "$tmp/r17" >/dev/null ||
	fail "--replay exits $?"
t=$(awk '/^\[impact\]/ { s = 1 } s && $1 == "time" { printf "%.6f", $3; exit }' \
	"$tmp/r17/summary.ini")
[ "$t" = "$(awk -F, '$1 == 17 { print $4 }' "$tmp/mc/mc.csv")" ] ||
	fail "run 17 replayed lands at t = $t s, not where mc.csv says"
# the base is made once with the model: its values cannot be dispersed
sed 's|^atmosphere.seed = .*|atmosphere.base.density0 = normal 2.5e-6 slug/ft^3 1e-7 slug/ft^3|' \
	"$config" >"$tmp/child.ini"
"$nutate" mc "$tmp/child.ini" -n 5 -o "$tmp/child" 2>"$tmp/err"
[ $? -eq 2 ] && grep -q "made once with the model" "$tmp/err" ||
	fail "dispersing the base's value is not refused with its reason"
finish "composition"
