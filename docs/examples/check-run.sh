#!/bin/sh
# check-run.sh - run the nutate program and check what it did.
#
#   check-run.sh NUTATE OUTDIR COMMAND [ARG...] -- [CHECK...]
#
# runs `NUTATE COMMAND ARG...` (for `run`, with `-o OUTDIR` added) and then
# each CHECK; SECTION.KEY reads OUTDIR/summary.ini:
#   exit=N                 the exit status is N (default: 0)
#   output:TEXT            standard output contains TEXT
#   error:TEXT             standard error contains TEXT
#   SECTION.KEY            the key is present
#   SECTION.KEY=VALUE      its value is exactly VALUE
#   SECTION.KEY>NUMBER     its first number is greater than NUMBER
#   SECTION.KEY~X,TOL      its first number is within TOL of X, where X is
#                          a number or `default`: the same key of the
#                          built-in default case (`nutate run`, no config)
# Prints one line per check; exits 1 if any failed.
set -u
nutate=$1 out=$2 cmd=$3
shift 3
set -- "$@" --
args=
while [ "$1" != -- ]; do
	args="$args '$(printf %s "$1" | sed "s/'/'\\\\''/g")'"
	shift
done
shift # the CHECKs remain, and maybe the -- added above
rm -rf "$out"
mkdir -p "$out"
if [ "$cmd" = run ]; then
	args="$args -o '$out'"
fi
eval "\"\$nutate\" \"\$cmd\" $args" >"$out.stdout" 2>"$out.stderr"
status=$?
cat "$out.stdout"
cat "$out.stderr" >&2

# value FILE SECTION KEY: the value of KEY in [SECTION] of an INI file.
value() {
	awk -v s="$2" -v k="$3" '
		/^\[/ { sec = substr($0, 2, length($0) - 2); next }
		sec == s {
			split($0, kv, "=")
			key = kv[1]; gsub(/[ \t]/, "", key)
			if (key == k) {
				v = substr($0, index($0, "=") + 1)
				sub(/^[ \t]+/, "", v); sub(/[ \t]+$/, "", v)
				print v; found = 1; exit
			}
		}
		END { exit found ? 0 : 1 }' "$1"
}

passed=0 failed=0 want_exit=0
ok() { echo "ok: $1"; passed=$((passed + 1)); }
bad() { echo "FAIL: $1"; failed=$((failed + 1)); }

# section_key TEXT: split "event.layer.time" into $sec=event.layer $key=time
section_key() {
	sec=${1%.*} key=${1##*.}
}

for c in "$@"; do
	case $c in
	exit=*) want_exit=${c#exit=} ;;
	esac
done
if [ "$status" -eq "$want_exit" ]; then
	ok "exit status $status"
else
	bad "exit status $status, expected $want_exit"
fi

for c in "$@"; do
	case $c in
	exit=* | --) ;;
	output:*)
		if grep -qF -- "${c#output:}" "$out.stdout"; then ok "$c"
		else bad "$c: not in the output"; fi ;;
	error:*)
		if grep -qF -- "${c#error:}" "$out.stderr"; then ok "$c"
		else bad "$c: not in the error output"; fi ;;
	*=*)
		section_key "${c%%=*}"
		want=${c#*=}
		if v=$(value "$out/summary.ini" "$sec" "$key") &&
			[ "$v" = "$want" ]; then ok "$c"
		else bad "$c: got '${v:-(absent)}'"; fi ;;
	*\>*)
		section_key "${c%%>*}"
		if v=$(value "$out/summary.ini" "$sec" "$key") &&
			awk -v a="${v%% *}" -v b="${c#*>}" \
				'BEGIN { exit !(a + 0 > b + 0) }'; then ok "$c ($v)"
		else bad "$c: got '${v:-(absent)}'"; fi ;;
	*~*)
		section_key "${c%%~*}"
		x=${c#*~} tol=${x#*,} x=${x%%,*}
		if [ "$x" = default ]; then
			if [ ! -f "$out.default/summary.ini" ]; then
				mkdir -p "$out.default"
				"$nutate" run -o "$out.default" >/dev/null 2>&1
			fi
			x=$(value "$out.default/summary.ini" "$sec" "$key") ||
				x=nan
			x=${x%% *}
		fi
		if v=$(value "$out/summary.ini" "$sec" "$key") &&
			awk -v a="${v%% *}" -v b="$x" -v t="$tol" \
				'BEGIN { d = a - b; if (d < 0) d = -d
					 exit !(d <= t + 0) }'; then
			ok "$c ($v, reference $x)"
		else bad "$c: got '${v:-(absent)}', reference $x"; fi ;;
	*)
		section_key "$c"
		if v=$(value "$out/summary.ini" "$sec" "$key"); then ok "$c ($v)"
		else bad "$c: absent"; fi ;;
	esac
done
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
