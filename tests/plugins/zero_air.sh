#!/bin/sh
# zero_air.sh NUTATE CONFIG PLUGIN: an atmosphere whose temperature,
# pressure and speed of sound are -0 below 300,000 ft (bad_air) flies as
# one whose are 0 (the thesis' exponential atmosphere: none of them): -0
# is 0, not a number below 0, and the trajectory is the same to the bit.
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
sed '/^\[atmosphere\]/a\
field = temperature\
field = pressure\
field = speed_of_sound\
value = minus-zero' "$2" >"$out/minus-zero.ini"
"$1" run "$2" -o "$out/zero" >"$out/log" 2>&1 ||
	{ cat "$out/log"; echo "FAIL: the run with 0"; exit 1; }
"$1" run "$out/minus-zero.ini" -s "atmosphere.plugin=$3" \
	-o "$out/minus-zero" >"$out/log" 2>&1 ||
	{ cat "$out/log"; echo "FAIL: -0 was refused"; exit 1; }
cmp "$out/zero/trajectory.csv" "$out/minus-zero/trajectory.csv" ||
	{ echo "FAIL: -0 flies otherwise than 0"; exit 1; }
echo "ok: -0 is 0: the flight is the one with 0"
