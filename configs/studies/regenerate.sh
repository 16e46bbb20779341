#!/bin/sh
# configs/studies/regenerate.sh [NUTATE]: regenerate docs/study-results/
# and every table and plot of docs/thesis-reproduction.md from the study
# files in configs/studies/ (see docs/study.md).
#
#   1. nutate study configs/studies/all.ini -o DIR, into a fresh directory:
#      every table (Markdown, CSV) and every plot (gnuplot: PNG and SVG);
#   2. the fresh directory replaces docs/study-results/;
#   3. every block of docs/thesis-reproduction.md between
#        <!-- table STUDY/CASE/KIND -->  and  <!-- /table -->
#      is replaced by the block of the same name in docs/study-results/*.md
#      (the prose around the blocks is kept as it is).
#
# NUTATE defaults to build/core/nutate.  Needs gnuplot for the plots
# (apt-get install gnuplot-nox).  About a minute on two cores.
set -eu
root=$(cd "$(dirname "$0")/../.." && pwd)
cd "$root"
nutate=${1:-build/core/nutate}
results=docs/study-results
doc=docs/thesis-reproduction.md

if ! command -v gnuplot >/dev/null 2>&1; then
	echo "regenerate.sh: gnuplot not found (apt-get install gnuplot-nox);" \
	     "the plots of $doc would be missing" >&2
	exit 1
fi
fresh=$(mktemp -d "${TMPDIR:-/tmp}/nutate-results-XXXXXX")
trap 'rm -rf "$fresh"' EXIT
if ! "$nutate" study configs/studies/all.ini -o "$fresh"; then
	echo "regenerate.sh: nutate study failed; $results is unchanged" >&2
	exit 1
fi
rm -rf "$results"
mkdir -p "$results"
cp "$fresh"/* "$results"/

# Copy the generated tables into the document.
awk -v doc="$doc" '
	FILENAME != doc {
		if ($0 ~ /^<!-- table [^ ]+ -->$/) { id = $3; body = ""; inside = 1; next }
		if ($0 == "<!-- /table -->") { table[id] = body; inside = 0; next }
		if (inside) body = body $0 "\n"
		next
	}
	$0 ~ /^<!-- table [^ ]+ -->$/ {
		print
		if (!($3 in table)) {
			printf "regenerate.sh: %s: no table %s in %s\n", doc, $3,
			    "the results" > "/dev/stderr"
			missing = 1
		} else {
			printf "%s", table[$3]
		}
		skipping = 1
		next
	}
	$0 == "<!-- /table -->" { skipping = 0; print; next }
	!skipping { print }
	END { exit missing }
' "$results"/*.md "$doc" >"$fresh/doc.md"
mv "$fresh/doc.md" "$doc"
echo "regenerate.sh: wrote $results/ and the tables of $doc"
