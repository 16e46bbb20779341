#!/bin/sh
# check-reference.sh NUTATE REFERENCE [--update]
# docs/config-reference.md must be exactly `nutate describe --markdown`;
# with --update, write it.
set -u
nutate=$1 reference=$2
tmp=$(mktemp) || exit 1
trap 'rm -f "$tmp"' EXIT
if ! "$nutate" describe --markdown >"$tmp"; then
	echo "'$nutate describe --markdown' failed"
	exit 1
fi
if [ "${3:-}" = --update ]; then
	cp "$tmp" "$reference" && echo "wrote $reference"
	exit
fi
if diff -u "$reference" "$tmp"; then
	echo "$reference is up to date"
	exit 0
fi
echo "$reference is out of date (diff above: - committed, + generated)."
echo "Regenerate it with 'ninja -C BUILDDIR update-config-reference' and"
echo "commit it.  (Plugins installed in the plugin install directory are"
echo "listed too: a plugin of your own there shows up in the diff.)"
exit 1
