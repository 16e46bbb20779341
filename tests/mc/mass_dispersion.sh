#!/bin/sh
# tests/mc/mass_dispersion.sh NUTATE CONFIG: a campaign that disperses the
# ablation plugin's parameters (configs/mc/ablation-steep-low.ini)
# - `nutate sensitivity`: the mass lost goes as heated_area /
#   heat_of_ablation, so their elasticities of the impact speed are
#   equal and opposite (within 5 %: the central differences see the
#   curvature of 1/H), and a larger heated area (a lighter body) lands
#   slower;
# - `nutate mc`: the drawn values are within their distributions'
#   bounds, and mc.csv is byte-identical for -j 1 and -j 2.
nutate=$1
config=$2
. "$(dirname "$0")/../tools/checks.sh"

"$nutate" sensitivity "$config" -o "$tmp/s" --no-plot >/dev/null ||
	fail "sensitivity exits $?"
awk -F, '$1 == "mass.heated_area" { a = $3 * $17; da = $17 }
	$1 == "mass.heat_of_ablation" { h = $3 * $17 }
	END {
		if (!(da < 0)) { print "FAIL: d speed / d heated_area " da \
			" ft/s per ft^2 (a lighter body lands slower)"; exit 1 }
		d = a + h; if (d < 0) d = -d
		if (!(d < 0.05 * -a)) { print "FAIL: elasticities of the " \
			"speed " a " and " h " ft/s are not opposite"; exit 1 }
		print "elasticities of the impact speed: heated_area " a \
		      " ft/s, heat_of_ablation " h " ft/s"
	}' "$tmp/s/sensitivity.csv" || failed=1

for j in 1 2; do
	"$nutate" mc "$config" -n 40 -j $j -o "$tmp/mc$j" --no-plot \
		>/dev/null 2>&1 || fail "mc -j $j exits $?"
done
cmp -s "$tmp/mc1/mc.csv" "$tmp/mc2/mc.csv" ||
	fail "mc.csv differs between -j 1 and -j 2"
awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) {
		if ($i ~ /^mass.heated_area/) a = i
		if ($i ~ /^mass.heat_of_ablation/) h = i
		if ($i == "status") st = i }
		if (!a || !h) { print "FAIL: mc.csv has no mass columns"; exit 1 }
		next }
	$st != "ok" { print "FAIL: run " $1 " " $st; exit 1 }
	$a < 10 || $a > 14 || $h < 60 || $h > 140 {
		print "FAIL: run " $1 " drew area " $a ", heat " $h; exit 1 }
	{ n++ }
	END { if (n != 40) { print "FAIL: " n " runs"; exit 1 } }' \
	"$tmp/mc1/mc.csv" || failed=1
finish "mass dispersion"
