#!/bin/sh
# check-plugin-table.sh NUTATE README.md: the README's table of plugins
# lists every plugin the build ships, with its kind, and no other: the
# `name | kind` pairs of its "## Plugins" table are those `nutate plugins`
# prints (NUTATE_PLUGIN_PATH at the build's plugins).
nutate=$1
readme=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$nutate" plugins | awk 'NR > 1 && $1 != "broken:" && $1 != "search" {
	print $1, $2 }' | sort -u >"$tmp/built"
awk '/^## Plugins/ { on = 1; next } /^## / { on = 0 }
	on && /^\| `/ { gsub(/[`|]/, " "); print $1, $2 }' "$readme" |
	sort >"$tmp/readme"
if ! [ -s "$tmp/built" ]; then
	echo "FAIL: nutate plugins lists nothing"
	exit 1
fi
if ! cmp -s "$tmp/built" "$tmp/readme"; then
	echo "FAIL: the README's plugin table (-) is not what the build ships (+):"
	diff "$tmp/readme" "$tmp/built"
	exit 1
fi
echo "ok: the README lists the $(wc -l <"$tmp/built") shipped plugins"
