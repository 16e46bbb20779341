# tests/tools/checks.sh - sourced by the shell tests: fail() records a
# failure with its reason, $tmp is a scratch directory removed at exit;
# the test ends with `finish NAME`, which prints ok or exits 1.
failed=0
fail() { echo "FAIL: $*"; failed=1; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
finish() {
	[ "$failed" -eq 0 ] && echo "ok: $1"
	exit "$failed"
}
