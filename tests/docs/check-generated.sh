#!/bin/sh
# check-generated.sh NUTATE FILE [--update] -- ARG...
# FILE (a committed file the program writes, such as docs/nutate.1) must
# be exactly what `NUTATE ARG...` prints; with --update, write it.
set -u
nutate=$1 file=$2
shift 2
update=
if [ "${1:-}" = --update ]; then update=1; shift; fi
[ "${1:-}" = -- ] && shift
tmp=$(mktemp) || exit 1
trap 'rm -f "$tmp"' EXIT
if ! "$nutate" "$@" >"$tmp"; then
	echo "'$nutate $*' failed"
	exit 1
fi
if [ -n "$update" ]; then
	cp "$tmp" "$file" && echo "wrote $file"
	exit
fi
if diff -u "$file" "$tmp"; then
	echo "$file is up to date"
	exit 0
fi
echo "$file is out of date (diff above: - committed, + generated)."
echo "Regenerate it with 'ninja -C BUILDDIR update-man-page' and commit it."
exit 1
