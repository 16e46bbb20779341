#!/bin/sh
# tests/cli/columns.sh NUTATE STEEP_LOW_INI: trajectory.csv's chosen
# columns ([output] columns): header, order and units; the describe list;
# refused names; and the re-entry columns against what they are made of:
# flight angles set up by the initial Euler angles, and g-load and
# Sutton-Graves heating recomputed from the NESC columns of the same run.
nutate=$1
config=$2
. "$(dirname "$0")/../tools/checks.sh"

"$nutate" run "$config" -o "$tmp/cols" \
	-s 'output.columns=time, mach altitude event_name' >/dev/null ||
	fail "run with chosen columns exits $?"
[ "$(head -n 1 "$tmp/cols/trajectory.csv")" = \
  "time [s],mach [1],altitude [ft],event_name" ] ||
	fail "chosen columns: header '$(head -n 1 "$tmp/cols/trajectory.csv")'"
[ "$(tail -n 1 "$tmp/cols/trajectory.csv" | cut -d, -f4)" = impact ] ||
	fail "chosen columns: the last row is not the impact's"
"$nutate" describe output | grep -q '^  Ah  *kg\*m^2/s / slug\*ft^2/s' ||
	fail "describe output does not list the columns with their units"
"$nutate" describe output | grep -q '^  heating_rate  *W/m^2 / BTU/(ft^2\*s)' ||
	fail "describe output does not list heating_rate with its units"
"$nutate" run "$config" -o "$tmp/bad" -s 'output.columns=time alt' 2>"$tmp/err"
[ $? -eq 2 ] && grep -q "no column named 'alt'" "$tmp/err" ||
	fail "an unknown column is not refused"
"$nutate" run "$config" -o "$tmp/cols" -s 'output.columns=time altitude' \
	--plot >/dev/null 2>&1
[ $? -eq 1 ] || fail "run --plot of chosen columns does not refuse to draw"

# nutate plot DIR finds the columns by name in any order, and draws the
# g-load when the file has it.
pick='omega3 omega2 omega1 g_load dynamic_pressure angle_of_attack speed'
"$nutate" run "$config" -o "$tmp/pick" \
	-s "output.columns=$pick downrange altitude time" >/dev/null ||
	fail "run for nutate plot exits $?"
"$nutate" plot "$tmp/pick" >/dev/null || fail "nutate plot DIR exits $?"
if command -v gnuplot >/dev/null 2>&1; then
	[ -e "$tmp/pick/trajectory.png" ] && [ ! -e "$tmp/pick/gnuplot.log" ] ||
		fail "nutate plot drew no picture, or left gnuplot.log after it"
fi
grep -q "using (\$10):(\$5) with lines lw 2 title 'dynamic pressure'" \
	"$tmp/pick/trajectory.gp" && grep -q "title 'g-load (g0)'" \
	"$tmp/pick/trajectory.gp" ||
	fail "nutate plot: dynamic pressure and g-load not found by name"
# A run that fails is drawn from the rows it kept, and says so; it still
# exits 1.
"$nutate" run "$config" -s 'policy.step=0.2 s' -s 'output.interval=0 s' \
	-o "$tmp/unstable" --plot >/dev/null 2>&1
[ $? -eq 1 ] || fail "run --plot of an unstable run does not exit 1"
grep -q "^data = \"trajectory.partial.csv\"" "$tmp/unstable/trajectory.gp" &&
	grep -q "incomplete: the rows of trajectory.partial.csv" \
	"$tmp/unstable/trajectory.gp" ||
	fail "an unstable run is not drawn from its partial trajectory"
"$nutate" plot "$tmp/none" 2>/dev/null
[ $? -eq 2 ] || fail "nutate plot of a directory without a run is not exit 2"

# Flight angles: a body set up along its velocity (heading 40 deg, path
# -75 deg) and rolled 30 deg has heading 40, no sideslip or angle of
# attack, and a bank of 30 deg; no nose radius, no heating value.
grep -v '^angle_of_attack' "$config" >"$tmp/euler.ini"
"$nutate" run "$tmp/euler.ini" -o "$tmp/euler" \
	-s 'output.columns=time heading sideslip bank angle_of_attack heating_rate' \
	-s 'initial.euler_angles=40 -75 30 deg' -s 'initial.azimuth=40 deg' \
	-s 'initial.body_rates=0 0 0 rad/s' >/dev/null || fail "euler run exits $?"
sed -n 2p "$tmp/euler/trajectory.csv" | awk -F, '
	function off(x, want) { d = x - want; return d < -1e-9 || d > 1e-9 }
	off($2, 40) || off($3, 0) || off($4, 30) || off($5, 0) || $6 != "" {
		print "FAIL: flight angles at t = 0: " $0; exit 1 }' || failed=1

# g-load and heating: the same run written twice, as chosen columns and as
# the NESC columns (aero force in lbf, density in slug/ft^3, true airspeed
# in knots), each row recomputed from the second with the config's mass.
"$nutate" run "$config" -s 'vehicle.nose_radius=0.5 ft' \
	-s 'output.interval=0.5 s' -o "$tmp/re" \
	-s 'output.columns=time g_load heating_rate' >/dev/null ||
	fail "re-entry columns run exits $?"
"$nutate" run "$config" -s 'vehicle.nose_radius=0.5 ft' \
	-s 'output.interval=0.5 s' -o "$tmp/nesc" -s output.columns=nesc \
	>/dev/null || fail "nesc run exits $?"
mass=$(sed -n 's/^mass *= *\([0-9.e+]*\) *slug.*/\1/p' "$config")
paste -d, "$tmp/re/trajectory.csv" "$tmp/nesc/trajectory.csv" | awk -F, \
	-v mass="$mass" '
	NR == 1 { next }
	{
		lbf = 4.4482216152605; slug = 14.593902937206364
		f = sqrt($32^2 + $33^2 + $34^2) * lbf
		g = f / (mass * slug * 9.80665)
		rho = $29 * slug / 0.3048^3; v = $40 * 1852 / 3600
		q = 1.7415e-4 * sqrt(rho / (0.5 * 0.3048)) * v^3
		q /= 1055.05585262 / 0.3048^2
		if ($2 - g > 1e-9 * (g + 1e-30) || g - $2 > 1e-9 * (g + 1e-30) ||
		    $3 - q > 1e-9 * q || q - $3 > 1e-9 * q) {
			print "FAIL: row " NR ": g " $2 " against " g \
			      ", heating " $3 " against " q; bad = 1; exit 1
		}
		n++
	}
	END { if (!bad && n < 80) { print "FAIL: only " n " rows"; exit 1 } }' ||
	failed=1

# The heat load is the heating rate integrated with the state, by the
# run's method (RK4 at 1/16 s): with a row at every step, Simpson's rule
# over pairs of equal steps of the rows' heating rates gives it to 1e-8
# (up to the first band edge, where the steps part).
"$nutate" run "$config" -s 'vehicle.nose_radius=0.5 ft' \
	-s 'output.interval=0 s' -s 'output.columns=time heating_rate heat_load' \
	-o "$tmp/heat" >/dev/null || fail "heat load run exits $?"
awk -F, 'NR == 2 && $3 != 0 { print "FAIL: heat load at t = 0: " $3; exit 1 }
	NR > 1 { k = NR - 2; t[k] = $1; q[k] = $2; Q[k] = $3 }
	NR > 1 && k >= 2 && k % 2 == 0 && !parted {
		h1 = t[k - 1] - t[k - 2]; h2 = t[k] - t[k - 1]
		if (h1 - h2 > 1e-12 || h2 - h1 > 1e-12) { parted = 1; next }
		sum += (t[k] - t[k - 2]) / 6 * (q[k - 2] + 4 * q[k - 1] + q[k])
		d = Q[k] - sum; if (d < 0) d = -d
		if (d > 1e-8 * sum) {
			print "FAIL: heat load " Q[k] " at t = " t[k] ", rows give " sum
			exit 1
		}
		n++
	}
	END { if (n < 200 || sum < 10) { print "FAIL: " n " pairs, " sum; exit 1 } }' \
	"$tmp/heat/trajectory.csv" || failed=1

# The Sutton-Graves constant is a parameter of its unit, kg^0.5/m: twice
# the constant (given in slug^0.5/ft) doubles every heating rate and the
# heat load; a constant of another dimension is refused with its key.
k2=$(awk 'BEGIN { printf "%.17g", 2 * 1.7415e-4 * 0.3048 / sqrt(0.45359237 * 9.80665 / 0.3048) }')
"$nutate" run "$config" -s 'vehicle.nose_radius=0.5 ft' \
	-s "vehicle.heating_constant=$k2 slug^0.5/ft" \
	-s 'output.interval=0 s' -s 'output.columns=time heating_rate heat_load' \
	-o "$tmp/heat2" >/dev/null || fail "heating constant run exits $?"
paste -d, "$tmp/heat/trajectory.csv" "$tmp/heat2/trajectory.csv" | awk -F, '
	NR > 2 { for (i = 2; i <= 3; i++) { r = $(i + 3) / $i
		if (r < 2 - 1e-12 || r > 2 + 1e-12) {
			print "FAIL: twice the constant gives " r " times column " i
			exit 1 } } n++ }
	END { if (n < 600) { print "FAIL: " n " rows compared"; exit 1 } }' ||
	failed=1
"$nutate" run "$config" -s 'vehicle.nose_radius=0.5 ft' \
	-s 'vehicle.heating_constant=1.7e-4 kg/m' -o "$tmp/heat3" \
	>/dev/null 2>"$tmp/heat3.err"
[ $? -eq 2 ] && grep -q "heating_constant" "$tmp/heat3.err" &&
	grep -q "kg^0.5/m" "$tmp/heat3.err" ||
	fail "a heating constant in kg/m is not refused: $(cat "$tmp/heat3.err")"

finish "trajectory columns"
