#!/bin/sh
# docs/mass/plots.sh NUTATE: the runs, tables and plots of docs/mass.md,
# made again with the program (run it from the source tree's top):
#
#   1. flies the four configs/ablation/ corners, ablating and constant
#      (-s 'mass.heated_area=0 ft^2'), the formulations and the splitting
#      integrators on them against converged references, the centre of
#      mass shifts, and the example plugin docs/examples/steady_loss.c
#      (compiled here with cc against core/include);
#   2. writes the tables to docs/mass/tables.md and replaces every block
#      of docs/mass.md between <!-- table NAME --> and <!-- /table --> with
#      the table of that name (the prose around them is kept);
#   3. draws docs/mass/*.svg and *.png with gnuplot.
#
# Needs cc, awk and gnuplot (apt-get install gcc gnuplot-nox).  About 5 s.
set -eu
nutate=$(realpath "$1")
top=$(pwd)
out=$top/docs/mass
doc=$top/docs/mass.md
[ -f "$top/configs/ablation/steep-low.ini" ] || {
	echo "plots.sh: run it from the source tree's top" >&2
	exit 2
}
work=$(mktemp -d)
[ -n "${KEEP:-}" ] || trap 'rm -rf "$work"' EXIT
cd "$work"

corners="steep-low steep-high shallow-low shallow-high"
# RK4 at 1/256 s: converged to 1e-5 ft in the impact (the configs' 1/16 s
# lands as close, but damps the coning)
fine='policy.step=1/256 s'
cols='time altitude downrange latitude longitude angle_of_attack omega1
omega2 omega3 mass Ixx Iyy Izz cm_x heating_rate heat_load dynamic_pressure'
cols=$(printf '%s' "$cols" | tr '\n' ' ')
# trajectory.csv's columns, by number
T=1 ALT=2 DR=3 LAT=4 LON=5 AOA=6 W1=7 W2=8 W3=9 M=10 IXX=11 IYY=12 IZZ=13
CMX=14 QDOT=15 Q=16 QBAR=17

# fly NAME CONFIG [-s ...]: a run into NAME/, its rows every 1/64 s
fly() {
	name=$1 config=$2
	shift 2
	"$nutate" run "$config" -s "$fine" -s "output.columns=$cols" \
		-s 'output.interval=1/64 s' -o "$name" "$@" >/dev/null
}
# last NAME COLUMN: the impact row's value (the last row, every digit)
last() { tail -n 1 "$1/trajectory.csv" | cut -d, -f"$2"; }
# impact NAME KEY: the number of a key of summary.ini's [impact]
impact() {
	awk -F' = ' -v k="$2" '/^\[/ { s = $0 == "[impact]" }
		s && $1 == k { split($2, a, " "); print a[1]; exit }' "$1/summary.ini"
}
# ini FILE SECTION KEY: the first number of a key of a config
ini() {
	awk -v s="[$2]" -v k="$3" '/^\[/ { in_s = $1 == s }
		in_s && $1 == k { print $3; exit }' "$1"
}
cfg() { echo "$top/configs/ablation/$1.ini"; }

echo "plots.sh: flying the corners ..." >&2
for c in $corners; do
	fly "abl-$c" "$(cfg "$c")"
	fly "con-$c" "$(cfg "$c")" -s 'mass.heated_area=0 ft^2'
	fly "desp-$c" "$(cfg "$c")" -s 'mass.ejecta=despun'
done

# coning NAME: per row, time, the coning rate (rad/s): the mean over one
# nutation period of the start, 2 pi I_t / (Ixx omega1) (2.51 s), of
# omega1 plus the rate at which (omega2, omega3) turns in body axes; and
# the torque-free body's, H1 / I_t = Ixx omega1 / I_t, 2 I_t = Iyy + Izz
coning() {
	awk -F, -v t_="$T" -v w1_="$W1" -v w2_="$W2" -v w3_="$W3" -v ix="$IXX" -v iy="$IYY" -v iz="$IZZ" '
	NR > 1 {
		n++; t[n] = $t_; it[n] = 2 * $ix * $w1_ / ($iy + $iz)
		if (n == 1) w = atan2(0, -1) * it[1] / ($ix * $w1_)
		if (n > 1) {
			d = atan2(pw2 * $w3_ - pw3 * $w2_,
				  pw2 * $w2_ + pw3 * $w3_)
			phi[n] = phi[n - 1] + d + ($w1_ + pw1) / 2 * (t[n] - t[n - 1])
		} else
			phi[n] = 0
		pw1 = $w1_; pw2 = $w2_; pw3 = $w3_
	}
	END {
		a = 1; b = 1
		for (i = 1; i <= n; i++) {
			if (t[i] - w / 2 < t[1] || t[i] + w / 2 > t[n]) continue
			while (t[a] < t[i] - w / 2) a++
			while (b < n && t[b] < t[i] + w / 2) b++
			printf "%.6f %.9f %.9f\n", t[i], (phi[b] - phi[a]) / (t[b] - t[a]), it[i]
		}
	}' "$1/trajectory.csv"
}
radius=$(ini "$(cfg steep-low)" planet radius) # ft
# crossrange NAME: R asin(cos(lat) sin(lon)) of the impact, ft, to the
# right of the track (north from latitude and longitude 0: east)
crossrange() {
	tail -n 1 "$1/trajectory.csv" | awk -F, -v r="$radius" \
		-v la="$LAT" -v lo="$LON" '{ d = atan2(0, -1) / 180
		x = cos($la * d) * sin($lo * d)
		printf "%.9f\n", r * atan2(x, sqrt(1 - x * x)) }'
}

tables=$work/tables.md
: >"$tables"
# table NAME: stdin as the table NAME of tables.md
table() {
	{
		printf '\n<!-- table %s -->\n' "$1"
		cat
		printf '<!-- /table -->\n'
	} >>"$tables"
}

# ---- the mass lost -----------------------------------------------------
{
	echo "| corner | heat load at impact | peak heating rate | mass at impact | mass lost | Ixx at impact | Iyy at impact |"
	echo "|---|---|---|---|---|---|---|"
	for c in $corners; do
		peak=$(awk -F, -v k="$QDOT" 'NR > 1 && $k > p { p = $k } END { printf "%.1f", p }' "abl-$c/trajectory.csv")
		awk -v c="$c" -v q="$(last "abl-$c" $Q)" -v p="$peak" \
			-v m="$(last "abl-$c" $M)" -v m0="$(ini "$(cfg "$c")" vehicle mass)" \
			-v ixx="$(last "abl-$c" $IXX)" -v iyy="$(last "abl-$c" $IYY)" 'BEGIN {
			printf "| %s | %.1f BTU/ft^2 | %s BTU/(ft^2 s) | %.3f slug | %.3f slug (%.2f %%) | %.3f slug ft^2 | %.2f slug ft^2 |\n",
				c, q, p, m, m0 - m, 100 * (m0 - m) / m0, ixx, iyy }'
	done
} | table mass-lost

# ---- ablating against constant -----------------------------------------
{
	echo "| corner | downrange | crossrange | impact time | impact speed | omega1 at impact | angle of attack at impact |"
	echo "|---|---|---|---|---|---|---|"
	for c in $corners; do
		awk -v c="$c" \
			-v dra="$(last "abl-$c" $DR)" -v drc="$(last "con-$c" $DR)" \
			-v cra="$(crossrange "abl-$c")" -v crc="$(crossrange "con-$c")" \
			-v ta="$(last "abl-$c" $T)" -v tc="$(last "con-$c" $T)" \
			-v va="$(impact "abl-$c" speed)" -v vc="$(impact "con-$c" speed)" \
			-v wa="$(last "abl-$c" $W1)" -v wc="$(last "con-$c" $W1)" \
			-v aa="$(last "abl-$c" $AOA)" -v ac="$(last "con-$c" $AOA)" 'BEGIN {
			printf "| %s | %+.2f ft | %+.3f ft | %+.2f ms | %+.2f ft/s | %.4f rad/s (%+.2f %%) | %.4f deg (%+.4f deg) |\n",
				c, dra - drc, cra - crc, 1000 * (ta - tc), va - vc, wa,
				100 * (wa - wc) / wc, aa, aa - ac }'
	done
} | table effect

# dalpha ABL CON: per row of ABL, time and its angle of attack less CON's
# (interpolated in time), deg
dalpha() {
	awk -F, -v t_="$T" -v a_="$AOA" 'FNR == 1 { f++; next }
	f == 1 { n++; t[n] = $t_; a[n] = $a_; next }
	{
		while (j < n && t[j + 1] <= $t_) j++
		if (j < 1 || j >= n) next
		x = a[j] + (a[j + 1] - a[j]) * ($t_ - t[j]) / (t[j + 1] - t[j])
		printf "%s %.9g\n", $t_, $a_ - x
	}' "$2/trajectory.csv" "$1/trajectory.csv"
}
# turbulence NAME: the time of the 100,000 ft event (s)
turbulence() {
	awk -F' = ' '/^\[/ { s = $0 == "[event.turbulence]" }
		s && $1 == "time" { split($2, a, " "); print a[1]; exit }' "$1/summary.ini"
}
# coning_mean NAME T0 T1: the coning rate's mean over [T0, T1] (rad/s)
coning_mean() {
	awk -F, -v t0="$2" -v t1="$3" -v t_="$T" -v w1_="$W1" -v w2_="$W2" -v w3_="$W3" '
	NR > 1 && $t_ >= t0 && $t_ <= t1 {
		if (n++) {
			phi += atan2(w2 * $w3_ - w3 * $w2_, w2 * $w2_ + w3 * $w3_)
			phi += (w1 + $w1_) / 2 * ($t_ - t)
		} else
			ts = $t_
		t = $t_; w1 = $w1_; w2 = $w2_; w3 = $w3_
	}
	END { printf "%.9f\n", phi / (t - ts) }' "$1/trajectory.csv"
}
# periods_before NAME TE: TE less two nutation periods, 2 pi I_t / (Ixx
# omega1) at the start of NAME
periods_before() {
	sed -n 2p "$1/trajectory.csv" | awk -F, -v t="$2" -v ix="$IXX" \
		-v iy="$IYY" -v iz="$IZZ" -v w="$W1" '{ print t - 2 * atan2(0, -1) * ($iy + $iz) / ($ix * $w) }'
}
# it_change NAME T0 T1: the mean over [T0, T1] of the change (%) of the
# torque-free coning rate H1 / I_t = Ixx omega1 / I_t, I_t = (Iyy + Izz) / 2
it_change() {
	awk -F, -v t0="$2" -v t1="$3" -v t_="$T" -v ix="$IXX" -v w1="$W1" \
		-v iy="$IYY" -v iz="$IZZ" '
	NR == 2 { r0 = $ix * $w1 / ($iy + $iz) }
	NR > 1 && $t_ >= t0 && $t_ <= t1 {
		x = $ix * $w1 / ($iy + $iz) / r0 - 1
		if (n++) s += (x + p) / 2 * ($t_ - t); else ts = $t_
		t = $t_; p = x
	}
	END { printf "%+.3f %%\n", 100 * s / (t - ts) }' "$1/trajectory.csv"
}
{
	echo "| corner | 100,000 ft at | coning rate over the 2 nutation periods before: constant | ablating | change | H1 / I_t, its change (mean) | largest angle of attack difference |"
	echo "|---|---|---|---|---|---|---|"
	for c in $corners; do
		te=$(turbulence "abl-$c")
		t0=$(periods_before "con-$c" "$te")
		dalpha "abl-$c" "con-$c" >"dalpha-$c"
		awk -v c="$c" -v te="$te" \
			-v na="$(coning_mean "abl-$c" "$t0" "$te")" -v nc="$(coning_mean "con-$c" "$t0" "$te")" \
			-v ip="$(it_change "abl-$c" "$t0" "$te")" \
			-v da="$(awk '{ x = $2 < 0 ? -$2 : $2; if (x > m) { m = x; t = $1; v = $2 } } END { printf "%+.4f deg at %.1f s", v, t }' "dalpha-$c")" 'BEGIN {
			printf "| %s | %.2f s | %.5f rad/s | %.5f rad/s | %+.3f %% | %+.3f %% | %s |\n",
				c, te, nc, na, 100 * (na - nc) / nc,
				ip, da }'
	done
} | table coning

# ---- the gas despun: the body keeps H = I omega ---------------------------
{
	echo "| corner | omega1 at impact, despun | against the surface's | Ixx(0) / Ixx - 1 at impact | coning rate over the 2 nutation periods before 100,000 ft, despun | against the constant body | downrange against the surface's |"
	echo "|---|---|---|---|---|---|---|"
	for c in $corners; do
		te=$(turbulence "abl-$c")
		t0=$(periods_before "con-$c" "$te")
		awk -v c="$c" -v wd="$(last "desp-$c" $W1)" -v ws="$(last "abl-$c" $W1)" \
			-v i="$(last "desp-$c" $IXX)" -v i0="$(sed -n 2p "desp-$c/trajectory.csv" | cut -d, -f$IXX)" \
			-v nd="$(coning_mean "desp-$c" "$t0" "$te")" -v nc="$(coning_mean "con-$c" "$t0" "$te")" \
			-v dd="$(last "desp-$c" $DR)" -v ds="$(last "abl-$c" $DR)" 'BEGIN {
			printf "| %s | %.4f rad/s | %+.2f %% | %+.2f %% | %.5f rad/s | %+.3f %% | %+.2f ft |\n",
				c, wd, 100 * (wd - ws) / ws, 100 * (i0 / i - 1), nd,
				100 * (nd - nc) / nc, dd - ds }'
	done
} | table despun

# ---- formulations and integrators on the ablating body ------------------
echo "plots.sh: formulations and integrators ..." >&2
ref='-s simulation.integrator=dop853 -s simulation.rtol=1e-13 -s simulation.atol=1e-13'
for c in $corners; do
	# shellcheck disable=SC2086
	fly "ref-abl-$c" "$(cfg "$c")" $ref
	# shellcheck disable=SC2086
	fly "ref-con-$c" "$(cfg "$c")" $ref -s 'mass.heated_area=0 ft^2'
done
# scheme LABEL OVERRIDES...: one row, the impact downrange's error against
# the reference, ablating / constant, at each corner
scheme() {
	label=$1
	shift
	row="| $label |"
	for c in $corners; do
		fly "s-abl" "$(cfg "$c")" "$@"
		fly "s-con" "$(cfg "$c")" "$@" -s 'mass.heated_area=0 ft^2'
		row="$row $(awk -v a="$(last s-abl $DR)" -v ra="$(last "ref-abl-$c" $DR)" \
			-v b="$(last s-con $DR)" -v rb="$(last "ref-con-$c" $DR)" \
			'function f(x) { return sprintf(x < 0.01 && x > -0.01 ? "%.1e" : "%.3f", x) }
			BEGIN { printf "%s / %s ft", f(a - ra), f(b - rb) }') |"
	done
	echo "$row"
}
f='formulation.unmodified.plugin'
{
	echo "| formulation, integrator, step | steep-low | steep-high | shallow-low | shallow-high |"
	echo "|---|---|---|---|---|"
	scheme 'quaternion, rk4, 1/16 s (the configs)' -s 'policy.step=1/16 s'
	scheme 'angular-momentum, rk4, 1/4 s' -s "$f=angular-momentum" -s 'policy.step=1/4 s'
	scheme 'quaternion-rate, rk4, 1/4 s' -s "$f=quaternion-rate" -s 'policy.step=1/4 s'
	scheme 'free-rigid-body, strang, 1/4 s' -s "$f=free-rigid-body" -s simulation.integrator=strang -s 'policy.step=1/4 s'
	scheme 'free-rigid-body, yoshida, 1/2 s' -s "$f=free-rigid-body" -s simulation.integrator=yoshida -s 'policy.step=1/2 s'
	scheme 'angular-momentum, dopri5, rtol 1e-9' -s "$f=angular-momentum" -s simulation.integrator=dopri5 -s simulation.rtol=1e-9 -s simulation.atol=1e-9 -s 'policy.step=1/4 s'
} | table formulations

# the order of the splitting integrators: fixed steps on steep-low
{
	echo "| step | strang, ablating | strang, constant | yoshida, ablating | yoshida, constant |"
	echo "|---|---|---|---|---|"
	c=steep-low
	for integ in strang yoshida; do
		for body in abl con; do
			for h in 1/4 1/8 1/16; do
				if [ $body = abl ]; then
					fly s "$(cfg $c)" -s "$f=free-rigid-body" -s simulation.integrator=$integ -s "policy.step=$h s"
				else
					fly s "$(cfg $c)" -s "$f=free-rigid-body" -s simulation.integrator=$integ -s "policy.step=$h s" -s 'mass.heated_area=0 ft^2'
				fi
				echo "$integ $body $h $(last s $DR) $(last "ref-$body-$c" $DR)"
			done
		done
	done | awk '{ e[$1, $2, $3] = $4 - $5; if (!seen[$3]++) h[++n] = $3 }
	END {
		split("strang abl strang con yoshida abl yoshida con", k, " ")
		for (i = 1; i <= n; i++) {
			row = "| " h[i] " s |"
			for (j = 1; j <= 8; j += 2) {
				x = e[k[j], k[j + 1], h[i]]
				row = row sprintf(" %#.3g ft", x)
				if (i > 1) {
					p = e[k[j], k[j + 1], h[i - 1]]
					row = row sprintf(" (order %.2f)", log(p / x) / log(2))
				}
				row = row " |"
			}
			print row
		}
	}'
} | table splitting-order

# ---- the centre of mass -------------------------------------------------
echo "plots.sh: centre of mass shifts ..." >&2
l=$(ini "$(cfg steep-low)" vehicle length)
d=$(ini "$(cfg steep-low)" vehicle diameter)
# the thesis cone: theta_h = atan(d / 2l), S = pi sqrt(l^2 + d^2/2), and
# the centre of pressure aft of the reference point by Cp/Cn d
awk -v l="$l" -v d="$d" 'BEGIN {
	th = atan2(d, 2 * l); tn = sin(th) / cos(th)
	x = d * tn / cos(th)^2 / 3000
	printf "| theta_h | Cp/Cn d = (1/3000) tan(theta_h) / cos^2(theta_h) d |\n|---|---|\n"
	printf "| %.4f deg | %.3e ft (%.4f in) |\n", th * 180 / atan2(0, -1), x, 12 * x }' | table margin
# gyro NAME: per row, time, altitude and the gyroscopic stability factor
# s_g = H1^2 / (4 I_t (-k)) of a statically unstable body, k the restoring
# moment per radian of alpha about the centre of mass,
# 2 f qbar S (d tan(theta_h) / 3000 + cm_x cos^2(theta_h)) (f = 10 below
# 100,000 ft); 1e9 where the body is statically stable
gyro() {
	awk -F, -v l="$l" -v d="$d" -v t_="$T" -v alt_="$ALT" -v qb_="$QBAR" \
		-v w1_="$W1" -v ixx_="$IXX" -v iyy_="$IYY" -v izz_="$IZZ" -v cm_="$CMX" '
	BEGIN { th = atan2(d, 2 * l); tn = sin(th) / cos(th)
		S = atan2(0, -1) * sqrt(l * l + d * d / 2) }
	NR > 1 {
		f = $alt_ < 100000 ? 10 : 1
		k = 2 * f * $qb_ * S * (d * tn / 3000 + $cm_ * cos(th)^2)
		h = $ixx_ * $w1_; it = ($iyy_ + $izz_) / 2
		printf "%s %s %.6g\n", $t_, $alt_, k < 0 ? h * h / (4 * it * -k) : 1e9
	}' "$1/trajectory.csv"
}
shifts="-0.1 -0.01 0 0.01 0.1"
for c in $corners; do
	for s in $shifts; do
		fly "cm$s-$c" "$(cfg "$c")" -s "mass.cm_shift=$s ft"
		gyro "cm$s-$c" >"cm$s-$c.gyro"
	done
done
{
	echo "| corner | cm_shift | centre of mass at impact | angle of attack at impact | downrange change | s_g first below 1 |"
	echo "|---|---|---|---|---|---|"
	for c in $corners; do
		for s in $shifts; do
			awk -v c="$c" -v s="$s" -v cm="$(last "cm$s-$c" $CMX)" \
				-v a="$(last "cm$s-$c" $AOA)" -v dr="$(last "cm$s-$c" $DR)" \
				-v dr0="$(last "cm0-$c" $DR)" \
				-v g="$(awk '$3 < 1 { printf "%.2f s, %.0f ft", $1, $2; exit }' "cm$s-$c.gyro")" 'BEGIN {
				printf "| %s | %s ft | %+.5f ft | %.3f deg | %+.1f ft | %s |\n",
					c, s, cm, a, dr - dr0, g == "" ? "never" : g }'
		done
	done
} | table cm-shift

# ---- the example plugin -------------------------------------------------
echo "plots.sh: the example mass plugin ..." >&2
mkdir -p plugin
cc -std=c17 -Wall -Wextra -Werror -shared -fPIC -I"$top/core/include" \
	-o plugin/steady-loss.so "$top/docs/examples/steady_loss.c"
plugins="$work/plugin${NUTATE_PLUGIN_PATH:+:$NUTATE_PLUGIN_PATH}"
# steady NAME RATE FLOOR [-s ...]: steep-low with docs/examples/steady_loss.c
steady() {
	name=$1 rate=$2 floor=$3
	shift 3
	NUTATE_PLUGIN_PATH=$plugins "$nutate" run "$top/configs/thesis/steep-low.ini" \
		-s mass.plugin=steady-loss -s "mass.rate=$rate slug/s" \
		-s "mass.floor=$floor slug" -s "output.columns=$cols" -o "$name" "$@"
}
# the run as the page shows it: its command, in a directory of its own
mkdir -p shown
{
	echo '```'
	(cd shown && NUTATE_PLUGIN_PATH=$plugins "$nutate" run \
		"$top/configs/thesis/steep-low.ini" -s mass.plugin=steady-loss \
		-s 'mass.rate=0.1 slug/s' -s 'mass.floor=40 slug')
	echo '```'
} | table steady-run
steady vacuum 0.1 40 -s 'atmosphere.density0=0 slug/ft^3' >/dev/null
steady vacuum-floor 0.25 40 -s 'atmosphere.density0=0 slug/ft^3' >/dev/null
{
	echo "| rate | floor | floor reached at | mass at impact | Ixx at impact | omega1 at impact | omega1 at the start |"
	echo "|---|---|---|---|---|---|---|"
	for r in vacuum:0.1 vacuum-floor:0.25; do
		name=${r%:*} rate=${r#*:}
		awk -v rate="$rate" -v m="$(last "$name" $M)" -v i="$(last "$name" $IXX)" \
			-v w="$(last "$name" $W1)" -v i0="$(sed -n 2p "$name/trajectory.csv" | cut -d, -f$IXX)" \
			-v w0="$(sed -n 2p "$name/trajectory.csv" | cut -d, -f$W1)" -v t="$(last "$name" $T)" \
			-v m0="$(sed -n 2p "$name/trajectory.csv" | cut -d, -f$M)" 'BEGIN {
			tb = (m0 - 40) / rate
			printf "| %s slug/s | 40 slug | %s | %.3f slug | %.4f slug ft^2 | %.6f rad/s | %.6f rad/s |\n",
				rate, tb < t ? sprintf("%.0f s", tb) : "never", m, i, w, w0 }'
	done
} | table steady

cp "$tables" "$out/tables.md"
# the tables into the document, in place of the blocks of the same name
if [ -f "$doc" ]; then
	awk -v tables="$tables" '
	BEGIN {
		while ((getline line < tables) > 0) {
			if (line ~ /^<!-- table /) { name = line; body[name] = "" }
			else if (line ~ /^<!-- \/table -->/) name = ""
			else if (name != "") body[name] = body[name] line "\n"
		}
	}
	/^<!-- table / { print; printf "%s", body[$0]; skip = 1; if (!($0 in body)) { print "plots.sh: no table for " $0 > "/dev/stderr"; bad = 1 }; next }
	/^<!-- \/table -->/ { skip = 0 }
	!skip { print }
	END { exit bad }' "$doc" >"$work/mass.md"
	cp "$work/mass.md" "$doc"
fi

# ---- the plots -----------------------------------------------------------
echo "plots.sh: plots ..." >&2
# coning-CORNER: time, the coning rate's change (%) and the torque-free
# one, I_t(constant) / I_t - 1 (%), above 100,000 ft
for c in $corners; do
	coning "abl-$c" >"abl-$c.coning"
	coning "con-$c" >"con-$c.coning"
	# the same rows before the first event: joined line by line
	awk -v te="$(turbulence "abl-$c")" 'FNR == 1 { f++ }
		f == 1 { r[FNR] = $2; i[FNR] = $3; next }
		$1 <= te { printf "%s %.6f %.6f\n", $1, 100 * ($2 / r[FNR] - 1), 100 * ($3 / i[FNR] - 1) }' \
		"con-$c.coning" "abl-$c.coning" >"coning-$c"
done
cat >plots.gp <<EOF
if (!exists("fmt")) fmt = 'svg'
# PNG: libgd's png terminal (small files), else pngcairo.
pngterm = strstrt(' '.GPVAL_TERMINALS.' ', ' png ') ? 'png' : 'pngcairo'
term(w, h) = fmt eq 'png' ? sprintf("set terminal %s size %d,%d font 'sans,9'", pngterm, w * 4 / 5, h * 4 / 5) : sprintf("set terminal svg size %d,%d dynamic font 'sans,11'", w, h)
common = "set grid; set key font ',9'; set datafile separator ','"
corners = '$corners'
color(i) = word('#1f77b4 #d62728 #2ca02c #ff7f0e #9467bd', i)
csv(r, c) = r.'-'.c.'/trajectory.csv'

# mass and inertia against time
eval term(1000, 760)
set output '$out/mass-inertia.'.fmt
eval common
set xlabel 'time (s)'
set key top left Left reverse samplen 2
set multiplot layout 2,2 title 'The ablating body of configs/ablation/ (RK4 at 1/256 s)'
set ylabel 'stagnation-point heating rate (BTU/(ft^2 s))'
plot for [i = 1:4] csv('abl', word(corners, i)) using $T:$QDOT skip 1 every 4 with lines lw 1.4 lc rgb color(i) title word(corners, i)
set ylabel 'mass (slug)'
plot for [i = 1:4] csv('abl', word(corners, i)) using $T:$M skip 1 every 4 with lines lw 1.4 lc rgb color(i) notitle
set ylabel 'Ixx (slug ft^2)'
plot for [i = 1:4] csv('abl', word(corners, i)) using $T:$IXX skip 1 every 4 with lines lw 1.4 lc rgb color(i) notitle
set ylabel 'Iyy (slug ft^2)'
plot for [i = 1:4] csv('abl', word(corners, i)) using $T:$IYY skip 1 every 4 with lines lw 1.4 lc rgb color(i) notitle
unset multiplot

# the angle of attack, constant and ablating
eval term(1000, 420)
set output '$out/alpha.'.fmt
reset
eval common
set xlabel 'time (s)'
set multiplot layout 1,2 title 'Angle of attack of the constant and the ablating body (RK4 at 1/256 s)'
set ylabel 'angle of attack (deg)'
set key bottom right samplen 2
plot csv('con', 'steep-low') using $T:$AOA skip 1 every 4 with lines lw 1.2 lc rgb color(1) title 'steep-low, constant', \
     csv('abl', 'steep-low') using $T:$AOA skip 1 every 4 with lines lw 1.2 dt 2 lc rgb color(2) title 'steep-low, ablating', \
     csv('con', 'shallow-high') using $T:$AOA skip 1 every 4 with lines lw 1.2 lc rgb color(3) title 'shallow-high, constant', \
     csv('abl', 'shallow-high') using $T:$AOA skip 1 every 4 with lines lw 1.2 dt 2 lc rgb color(4) title 'shallow-high, ablating'
set ylabel 'ablating less constant (deg)'
set datafile separator whitespace
set key top left Left reverse samplen 2
set xrange [20:*]
plot for [i = 1:4] 'dalpha-'.word(corners, i) using 1:2 every 4 with lines lw 1.3 lc rgb color(i) title word(corners, i)
unset multiplot

# the spin and the coning rate
eval term(1000, 420)
set output '$out/spin.'.fmt
reset
eval common
set xlabel 'time (s)'
set key top left Left reverse samplen 2
set multiplot layout 1,2 title 'Spin and coning rate: the ablating body against the constant one (RK4 at 1/256 s)'
set ylabel 'omega1 (rad/s)'
set format y '%.1f'
plot for [i = 1:4] csv('abl', word(corners, i)) using $T:$W1 skip 1 every 4 with lines lw 1.4 lc rgb color(i) title word(corners, i), \
     for [i = 1:4] csv('desp', word(corners, i)) using $T:$W1 skip 1 every 4 with lines lw 1.2 dt 2 lc rgb color(i) notitle, \
     NaN with lines lw 1.4 lc rgb '#555555' title 'ejecta = surface (and constant)', \
     NaN with lines lw 1.2 dt 2 lc rgb '#555555' title 'ejecta = despun'
set format y '%g'
set ylabel 'ablating against constant (%)'
set datafile separator whitespace
set key top left Left reverse samplen 2
set xrange [0:45]
plot for [i = 1:4] 'coning-'.word(corners, i) using 1:2 every 4 with lines lw 1.4 lc rgb color(i) notitle, \
     for [i = 1:4] 'coning-'.word(corners, i) using 1:3 every 4 with lines lw 1.2 dt 2 lc rgb color(i) notitle, \
     NaN with lines lw 1.4 lc rgb '#555555' title 'coning rate, above 100,000 ft', \
     NaN with lines lw 1.2 dt 2 lc rgb '#555555' title 'H1 / I_t, torque-free'
unset multiplot

# the centre of mass, steep-low
eval term(1000, 420)
set output '$out/cm-shift.'.fmt
reset
eval common
set xlabel 'time (s)'
set key top left Left reverse samplen 2
shifts = '$shifts'
set multiplot layout 1,2 title 'steep-low: the centre of mass moved by cm\_shift at the minimum mass (RK4 at 1/256 s)'
set ylabel 'angle of attack (deg)'
set logscale y
set yrange [0.05:180]
plot for [i = 1:5] 'cm'.word(shifts, i).'-steep-low/trajectory.csv' using $T:$AOA skip 1 every 4 with lines lw 1.3 lc rgb color(i) title 'cm\_shift = '.word(shifts, i).' ft'
set ylabel 'gyroscopic stability factor s_g'
set datafile separator whitespace
set yrange [0.01:1000]
set xrange [30:*]
plot for [i = 1:2] 'cm'.word(shifts, i).'-steep-low.gyro' using 1:3 every 4 with lines lw 1.3 lc rgb color(i) title 'cm\_shift = '.word(shifts, i).' ft', \
     1 with lines lw 1 dt 2 lc rgb '#555555' title 's_g = 1'
unset multiplot
EOF
gnuplot plots.gp
gnuplot -e "fmt='png'" plots.gp
echo "plots.sh: wrote $out/tables.md and the plots" >&2
cat "$tables"
