#!/bin/sh
# describe_by_path.sh NUTATE PLUGINS TESTPLUGINS: `nutate describe PATH`
# (a name with a '/') describes the plugins of that file, as a config's
# `plugin = PATH` loads it: each plugin of a file of several, the file's
# own plugin when the search path has one of its name, a relative path
# from the current directory; a broken or missing file is refused with
# the reason (exit 2).
nutate=$(realpath "$1") # absolute: the test changes directory
plugins=$2
testplugins=$3
failed=0
fail() { echo "FAIL: $*"; failed=1; }
tmp=$(mktemp -d) || exit 1
trap 'rm -rf "$tmp"' EXIT

out=$("$nutate" describe "$plugins/band-policies.so") ||
	fail "describe band-policies.so exits $?"
for p in altitude-bands adaptive; do
	case $out in *"$p (policy plugin, version "*) ;;
	*) fail "describe band-policies.so: no $p in '$out'" ;; esac
done

cp "$plugins/exponential.so" "$tmp/other.so"
out=$(NUTATE_PLUGIN_PATH=$plugins "$nutate" describe "$tmp/other.so") ||
	fail "describe other.so exits $?"
case $out in "exponential (atmosphere plugin, "*"file: $tmp/other.so"*) ;;
*) fail "describe other.so: '$out'" ;; esac
out=$(cd "$tmp" && "$nutate" describe ./other.so) ||
	fail "describe ./other.so exits $?"
case $out in *"file: ./other.so"*) ;; *) fail "describe ./other.so: '$out'" ;; esac

# refused: the reason, also when the scan of the search path refused it
for path in "$testplugins/null_create.so"; do
	for search in "" "$testplugins"; do
		err=$(NUTATE_PLUGIN_PATH=$search "$nutate" describe "$path" 2>&1 >/dev/null)
		rc=$?
		[ $rc -eq 2 ] || fail "describe $path exits $rc"
		case $err in "nutate: $path: descriptor 'null-create' has no create"*) ;;
		*) fail "describe $path (search path '$search'): '$err'" ;; esac
	done
done
err=$("$nutate" describe "$tmp/no-such.so" 2>&1 >/dev/null)
[ $? -eq 2 ] || fail "describe no-such.so does not exit 2"
case $err in "nutate: $tmp/no-such.so: cannot read plugin: No such file"*) ;;
*) fail "describe no-such.so: '$err'" ;; esac
[ $failed -eq 0 ] && echo "ok: describe by path"
exit $failed
