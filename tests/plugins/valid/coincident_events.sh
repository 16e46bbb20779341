#!/bin/sh
# coincident_events.sh NUTATE CONFIG PLUGIN: events taken at one state
# share one record, made again after a regime a record reads changes.
# The guarded-atmo plugin's event 'boundary' changes nothing of the air.
# At 100,000 ft it is taken at the turbulence's state, just before the
# turbulence; at 900,000 ft it is never reached, and the flight is the
# same bit for bit. The turbulence's row (with the aero loads, g_load)
# and its summary section must be the same in both: a record made for
# the boundary and kept for the turbulence would hold the loads of the
# regime before it, a tenth of them.
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
for b in 100000 900000; do
	"$1" run "$2" -s "atmosphere.plugin=$3" -s "atmosphere.boundary=$b ft" \
		-s "output.columns=time,altitude,g_load,dynamic_pressure" \
		-s "output.interval=1000 s" -o "$out/$b" >"$out/log" 2>&1 ||
		{ cat "$out/log"; echo "FAIL: the run with the boundary at $b ft"; exit 1; }
	# the rows: the start, [the boundary,] the turbulence, the impact
	tail -n 2 "$out/$b/trajectory.csv" | head -n 1 >"$out/row-$b"
	sed -n '/^\[event.turbulence\]/,/^$/p' "$out/$b/summary.ini" >"$out/ini-$b"
	[ -s "$out/ini-$b" ] || { echo "FAIL: no turbulence at $b ft"; exit 1; }
done
grep -q '^\[event.boundary\]' "$out/100000/summary.ini" &&
	! grep -q '^\[event.boundary\]' "$out/900000/summary.ini" ||
	{ echo "FAIL: the boundary not taken at 100,000 ft alone"; exit 1; }
[ "$(tail -n 3 "$out/100000/trajectory.csv" | head -n 1 | cut -d, -f1)" = \
  "$(cut -d, -f1 "$out/row-100000")" ] ||
	{ echo "FAIL: the boundary and the turbulence are not at one state"; exit 1; }
cmp -s "$out/row-100000" "$out/row-900000" && cmp -s "$out/ini-100000" "$out/ini-900000" ||
	{ diff "$out/row-100000" "$out/row-900000"; diff "$out/ini-100000" "$out/ini-900000"
	  echo "FAIL: the turbulence's record differs when the boundary is taken with it"; exit 1; }
echo "ok: one record for events at one state, made again after the aero's regime changes"
