#!/bin/sh
# broken_by_name.sh NUTATE CONFIG TESTPLUGINS: a plugin whose file on the
# search path was refused, named by its name, is reported with that file
# and the reason, by `nutate check` and by `nutate describe`; a name that
# no file declares is still unknown.
nutate=$1
config=$2
dir=$3
failed=0
fail() { echo "FAIL: $*"; failed=1; }
export NUTATE_PLUGIN_PATH="$dir"
# expect STATUS WANT... -- ARG...: exits STATUS, and stderr has each WANT
expect() {
	status=$1
	shift
	wants=
	while [ "$1" != "--" ]; do
		wants="$wants$1
"
		shift
	done
	shift
	err=$("$nutate" "$@" 2>&1 >/dev/null)
	rc=$?
	[ $rc -eq "$status" ] || fail "'$*' exits $rc, not $status: $err"
	printf '%s' "$wants" | while IFS= read -r want; do
		case $err in *"$want"*) ;; *) echo "FAIL: '$*' says '$err', without '$want'"; exit 1 ;; esac
	done || failed=1
}
why="plugin 'null-create' is in a broken file, which was skipped: $dir/null_create.so: descriptor 'null-create' has no create"
expect 2 "[atmosphere]: $why" -- check "$config" -s atmosphere.plugin=null-create
expect 2 "nutate: $why" -- describe null-create
expect 2 "second_bad.so: descriptor 'second-bad' has no create" -- describe second-bad-good
expect 2 "nutate: no plugin or section named 'no-such' (see 'nutate plugins')" -- describe no-such
expect 2 "unknown plugin 'no-such'" -- check "$config" -s atmosphere.plugin=no-such
[ $failed -eq 0 ] && echo "ok: broken plugins named by name"
exit $failed
