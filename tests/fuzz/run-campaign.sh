#!/usr/bin/env bash
# run-campaign.sh - a libFuzzer campaign over nutate's fuzz targets.
#
#   tests/fuzz/run-campaign.sh [SECONDS] [TARGET...]
#   tests/fuzz/run-campaign.sh merge [TARGET...]   (only redo the merge of
#                                                  the last campaign)
#
# Builds the targets with meson in a build of their own (-Dfuzz=true: each
# target linked with libFuzzer; the library, the applications and the
# plugins compiled by clang with -fsanitize=fuzzer-no-link,address,
# undefined), so that it builds what the normal build builds, generated
# sources included.  Then every target is fuzzed for
# SECONDS (default 600) seconds, all targets in parallel and niced, starting
# from its committed corpus tests/fuzz/TARGET/, and the build's suite
# fuzz-regress replays the committed inputs through the libFuzzer binaries.
# At the end the corpus is
# minimised (-merge=1, on edge coverage: -use_counters=0) back into
# tests/fuzz/TARGET/: the seed-* and regress-* files are always kept, then
# what adds edges, smallest first, up to FUZZ_CAP (200) files.  Crashing inputs are left in
# WORK/artifacts/TARGET/ and make the script fail: fix the bug, then copy
# the input to tests/fuzz/TARGET/regress-WHAT so the suite replays it.
#
# Environment: CC (a clang with libFuzzer; default clang-14 or clang),
# FUZZ_WORK (default build-fuzz), FUZZ_CAP (200), FUZZ_MAX_LEN (4096),
# FUZZ_MERGE=0 to leave the committed corpus alone, FUZZ_SEED (libFuzzer's
# -seed; default a random one).
# Prints one line per target: executions, coverage, corpus, crashes.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
cd "$root"

secs=${1:-600}
shift || true
merge_only=0
[ "$secs" = merge ] && merge_only=1
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(fuzz-config fuzz-params fuzz-table fuzz-baseline fuzz-mc-row)
work=${FUZZ_WORK:-$root/build-fuzz}
cap=${FUZZ_CAP:-200}
max_len=${FUZZ_MAX_LEN:-4096}
merge=${FUZZ_MERGE:-1}

if [ -z "${CC:-}" ]; then
	for c in clang-14 clang; do
		command -v "$c" >/dev/null && CC=$c && break
	done
fi
if [ -z "${CC:-}" ]; then
	echo "run-campaign: no clang; apt-get install -y clang-14 libclang-rt-14-dev" >&2
	exit 2
fi

mkdir -p "$work/artifacts"
export NUTATE_PLUGIN_PATH="$work/build/plugins"
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
status=0
if [ "$merge_only" = 0 ]; then
# ---- build -------------------------------------------------------------------
if [ ! -f "$work/build/build.ninja" ]; then
	CC=$CC meson setup "$work/build" -Dfuzz=true -Ddebug=true \
		-Doptimization=1 -Db_sanitize=address,undefined -Db_lundef=false \
		-Dc_args='-fsanitize=fuzzer-no-link -fno-sanitize-recover=all -fno-omit-frame-pointer' \
		-Dpython=disabled -Dbrowser=disabled >"$work/setup.log" 2>&1 ||
		{ tail -n 30 "$work/setup.log" >&2; exit 2; }
fi
# the targets and the plugins, not the rest of the suite
mapfile -t plugins < <(ninja -C "$work/build" -t targets all |
	grep -o '^plugins/[^/:]*\.so:' | tr -d :)
ninja -C "$work/build" "${targets[@]/#/tests/fuzz/}" "${plugins[@]}" \
	>"$work/build.log" 2>&1 ||
	{ tail -n 30 "$work/build.log" >&2; exit 2; }
meson test -C "$work/build" --no-rebuild --num-processes 2 "${targets[@]}" \
	>"$work/replay.log" 2>&1 ||
	{ tail -n 30 "$work/replay.log" >&2; echo "run-campaign: the committed inputs fail (log $work/replay.log)" >&2; exit 1; }

# ---- fuzz ------------------------------------------------------------------
pids=()
for t in "${targets[@]}"; do
	rm -rf "$work/corpus/$t" "$work/artifacts/$t"
	mkdir -p "$work/corpus/$t" "$work/artifacts/$t"
	cp "tests/fuzz/$t"/* "$work/corpus/$t/" 2>/dev/null || true
	dict=()
	[ -f "tests/fuzz/$t.dict" ] && dict=(-dict="tests/fuzz/$t.dict")
	[ -n "${FUZZ_SEED:-}" ] && dict+=(-seed="$FUZZ_SEED")
	nice -n 10 "$work/build/tests/fuzz/$t" "$work/corpus/$t" "${dict[@]}" \
		-max_total_time="$secs" -max_len="$max_len" -timeout=10 \
		-rss_limit_mb=2048 -print_final_stats=1 \
		-artifact_prefix="$work/artifacts/$t/" >"$work/$t.log" 2>&1 &
	pids+=($!)
done
for i in "${!targets[@]}"; do
	wait "${pids[$i]}" || status=1
done
fi

# ---- minimise into the committed corpus -------------------------------------
for t in "${targets[@]}"; do
	log="$work/$t.log"
	execs=$(awk '/stat::number_of_executed_units/ {print $2}' "$log" | tail -n 1)
	last=$(grep -E '^#[0-9]+' "$log" | tail -n 1 || true)
	crashes=$(find "$work/artifacts/$t" -type f | wc -l)
	if [ "$merge" = 1 ] && [ "$crashes" -eq 0 ]; then
		min="$work/min/$t"
		rm -rf "$min"
		mkdir -p "$min"
		cp "tests/fuzz/$t"/seed-* "tests/fuzz/$t"/regress-* "$min/" 2>/dev/null || true
		nice -n 10 "$work/build/tests/fuzz/$t" -merge=1 -use_counters=0 -max_len="$max_len" "$min" \
			"$work/corpus/$t" >"$work/$t.merge.log" 2>&1
		# Over the cap: drop the largest inputs the merge added.
		find "$min" -type f ! -name 'seed-*' ! -name 'regress-*' -printf '%s %p\n' |
			sort -n | awk -v keep="$cap" -v fixed="$(find "$min" -type f \( -name 'seed-*' -o -name 'regress-*' \) | wc -l)" \
			'NR > keep - fixed {print $2}' | xargs -r rm -f
		find "tests/fuzz/$t" -type f ! -name 'seed-*' ! -name 'regress-*' -delete
		find "$min" -type f ! -name 'seed-*' ! -name 'regress-*' -exec cp {} "tests/fuzz/$t/" \;
	fi
	added=$(grep -h 'MERGE-OUTER: .* new files' "$work/$t.merge.log" 2>/dev/null || true)
	echo "$t: $([ "$merge_only" = 1 ] && echo "merge of the last campaign" || echo "$secs s"), ${execs:-?} executions, final: ${last:-?}; corpus $(ls "tests/fuzz/$t" | wc -l) files; crashes: $crashes (log $log)${added:+; merge: ${added#MERGE-OUTER: }}"
	[ "$crashes" -eq 0 ] || status=1
done
exit $status
