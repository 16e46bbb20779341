#!/bin/sh
# tests/cli/cli.sh NUTATE VERSION: the program's conventions: --version,
# `help`, `COMMAND --help` for every command (exit 0, every option listed
# in its synopsis), "did you mean" for a mistyped command or name to
# describe (exit 2), long options, run --plot's files, a run that leaves
# no picture of an earlier run in its directory, the bash completion of
# commands, options, plugin names and config keys, and a standard output
# that cannot be written (exit 1, said).
nutate=$1
version=$2
failed=0
fail() { echo "FAIL: $*"; failed=1; }

out=$("$nutate" --version) || fail "--version exits $?"
case $out in "nutate $version "*"plugin ABI "*) ;; *) fail "--version says '$out'" ;; esac

"$nutate" help >/dev/null || fail "help exits $?"
for cmd in run check study regress mc sensitivity plot plugins describe; do
	out=$("$nutate" "$cmd" --help) || fail "$cmd --help exits $?"
	case $out in "usage: nutate $cmd"*) ;; *) fail "$cmd --help: '$out'" ;; esac
	[ "$("$nutate" help "$cmd")" = "$out" ] ||
		fail "help $cmd differs from $cmd --help"
	# every flag of the synopsis has its line under "options:"
	for flag in $(echo "$out" | head -n 1 | grep -o '\[-[-a-z]*' | tr -d '['); do
		echo "$out" | grep -q "^  $flag" || fail "$cmd --help: no line for $flag"
	done
	[ "$("$nutate" "$cmd" -h)" = "$out" ] || fail "$cmd -h differs from --help"
done

err=$("$nutate" stuy 2>&1)
[ $? -eq 2 ] || fail "an unknown command does not exit 2"
case $err in *"did you mean 'study'"*) ;; *) fail "no suggestion: '$err'" ;; esac
"$nutate" >/dev/null 2>&1
[ $? -eq 2 ] || fail "no command does not exit 2"
# A mistyped name to describe gets the nearest plugin or section, as the
# same plugin name in a config does.
for typo in thesis-con:thesis-cone outpt:output; do
	err=$("$nutate" describe "${typo%:*}" 2>&1)
	[ $? -eq 2 ] || fail "describe ${typo%:*} does not exit 2"
	case $err in
	*"no plugin or section named '${typo%:*}'; did you mean '${typo#*:}'?"*) ;;
	*) fail "describe ${typo%:*}: no suggestion: '$err'" ;;
	esac
done

# Long options: --set X and --output=DIR fly as -s X and -o DIR do.
tmp=$(mktemp -d) || exit 1
trap 'rm -rf "$tmp"' EXIT
"$nutate" run -s "policy.step=1/8 s" -o "$tmp/short" >/dev/null ||
	fail "run -s -o exits $?"
"$nutate" run --set "policy.step=1/8 s" --output="$tmp/long" >/dev/null ||
	fail "run --set --output= exits $?"
cmp -s "$tmp/short/trajectory.csv" "$tmp/long/trajectory.csv" ||
	fail "long options fly another trajectory"
"$nutate" mc --runs=x 2>/dev/null
[ $? -eq 2 ] || fail "mc --runs=x is not refused as -n x is"
# An option's number out of its range is refused (exit 2) with the range,
# before the config is read.
refused() { # WANT ARG...: exits 2, and stderr has WANT
	want=$1
	shift
	err=$("$nutate" "$@" 2>&1 >/dev/null)
	[ $? -eq 2 ] || fail "'$*' does not exit 2"
	case $err in *"$want"*) ;; *) fail "'$*' says '$err'" ;; esac
}
for j in 0 4097 -1 2.5; do
	refused "-j '$j': expected a number of workers from 1 to 4096" \
		mc no-such.ini -j "$j"
done
# the range in the digits it takes: "1e8" read as if 1e3 were taken
for n in 0 1e3 100000001; do
	refused "-n '$n': expected a number of runs from 1 to 100000000" \
		mc no-such.ini -n "$n"
done
for p in 0 100 150 -1; do
	refused "--until 'cep90 rel $p%': expected 'STAT rel P%' with P above 0 and below 100" \
		mc no-such.ini --until "cep90 rel $p%"
done

# --plot: the script beside trajectory.csv, and its pictures with gnuplot.
"$nutate" run -o "$tmp/plot" --plot >/dev/null || fail "run --plot exits $?"
[ -s "$tmp/plot/trajectory.gp" ] || fail "run --plot wrote no trajectory.gp"
if command -v gnuplot >/dev/null 2>&1; then
	[ -s "$tmp/plot/trajectory.png" ] && [ -s "$tmp/plot/trajectory.svg" ] ||
		fail "run --plot drew no trajectory.png and .svg"
fi
# a later run into the directory leaves no picture of the earlier one
# beside its results (gnuplot.log: the messages of a plot that failed)
"$nutate" run -o "$tmp/plot" --view >/dev/null || fail "run --view exits $?"
: >"$tmp/plot/gnuplot.log"
"$nutate" run -o "$tmp/plot" -s 'initial.speed=12100 ft/s' >/dev/null ||
	fail "run exits $?"
left=$(cd "$tmp/plot" && ls)
[ "$left" = "$(printf '%s\n' summary.ini trajectory.csv)" ] ||
	fail "a run left the earlier run's pictures beside its results:" $left
"$nutate" run -s output.columns=nesc -o "$tmp/nesc" --plot >/dev/null 2>&1
[ $? -eq 1 ] || fail "run --plot of NESC columns does not refuse to draw"

# The bash completion script, written from the same table.
if command -v bash >/dev/null 2>&1; then
	"$nutate" help --bash-completion >"$tmp/completion" ||
		fail "help --bash-completion exits $?"
	got=$(bash -c '
		source "$1"
		comp() { COMP_WORDS=("$2" "${@:3}")
			COMP_CWORD=$(( ${#COMP_WORDS[@]} - 1 ))
			COMPREPLY=(); _nutate; echo "${COMPREPLY[*]}"; }
		comp "$1" "$2" m
		comp "$1" "$2" mc --r
		comp "$1" "$2" describe expon
		comp "$1" "$2" run x.ini -s initial.spe
		comp "$1" "$2" run x.ini --set atmosphere.halv' _ \
		"$tmp/completion" "$nutate")
	want="mc
--runs --resume --replay
exponential
initial.speed=
atmosphere.halving_altitude="
	[ "$got" = "$want" ] || fail "completion: got '$got'"
fi

# What a command writes on a full disk is lost: said, and not exit 0; a
# standard output closed from the start and never written loses nothing.
if [ -w /dev/full ]; then
	for args in "describe thesis-cone" "plugins" "help" "run -o $tmp/full"; do
		# shellcheck disable=SC2086 # the words are the arguments
		err=$("$nutate" $args 2>&1 >/dev/full)
		[ $? -eq 1 ] || fail "$args > /dev/full does not exit 1"
		case $err in
		*"nutate: cannot write the standard output: No space left on device"*) ;;
		*) fail "$args > /dev/full: '$err'" ;;
		esac
	done
fi
"$nutate" mc --runs=x >&- 2>/dev/null
[ $? -eq 2 ] || fail "a refusal with stdout closed is not exit 2"

[ $failed -eq 0 ] && echo "ok: the command-line conventions"
exit $failed
