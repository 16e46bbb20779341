#!/bin/sh
# aero_1_4.sh NUTATE CONFIG PLUGIN: an aero plugin built for ABI 1.4 (its
# ops table without the 1.5 flags) flies, its drag computed from the angle
# of attack the core gives it: the run completes and lands.
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
"$1" run "$2" -s "aero.plugin=$3" -o "$out" >"$out/log" 2>&1 ||
	{ cat "$out/log"; echo "FAIL: the 1.4 aero plugin does not fly"; exit 1; }
grep -q '^status = completed' "$out/summary.ini" && grep -q '^\[impact\]' "$out/summary.ini" ||
	{ echo "FAIL: no impact"; exit 1; }
echo "ok: an ABI 1.4 aero table flies"
