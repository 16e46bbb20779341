#!/usr/bin/env bash
# CI for the plugin SDK (docs/plugin-guide.md): build nutate, install it
# into a staging directory, build docs/examples against the staged SDK
# only (pkg-config, with the staging directory as sysroot), and fly the
# example configs with the staged program.  Ends with "N passed, N failed"
# and fails if any check failed.
set -uo pipefail
cd "$(dirname "$0")/.."
root=$PWD
build=$root/build-ci-sdk
stage=$root/build-ci-sdk-stage
examples=$root/build-ci-sdk-examples

log=$root/ci-sdk-check.log
. "$root/.ci/checks.sh"
finish() {
	rm -f "$log"
	report
	exit
}

echo "=== build and stage nutate"
rm -rf "$build" "$stage" "$examples" "$root/build-ci-sdk-out"
check "nutate builds (-Dwerror=true)" \
	sh -c "meson setup '$build' -Dwerror=true -Dtests=false &&
	       ninja -C '$build'"
check "meson install into the staging directory" \
	env DESTDIR="$stage" meson install -C "$build"
[ "$failed" -eq 0 ] || finish

pc=$(find "$stage" -name nutate-plugin.pc | head -n 1)
bin=$(find "$stage" -path '*/bin/nutate' -type f | head -n 1)
export PKG_CONFIG_PATH=${pc%/*}
export PKG_CONFIG_SYSROOT_DIR=$stage
# pkg-config puts the sysroot in front of the paths it gives.
plugindir=$(pkg-config --variable=plugindir nutate-plugin) # in $stage
installdir=${plugindir#"$stage"}                           # as compiled in
# The staged program links the staged libnutate.so (an installed one finds
# it through its rpath, which points at the prefix, not at the stage).
export LD_LIBRARY_PATH="${plugindir%/*}${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
includedir=$(pkg-config --variable=includedir nutate-plugin)

echo "=== the install tree"
(cd "$stage" && find . -type f | sort)
check "the program, headers and pkg-config file are installed" \
	test -x "$bin" -a -f "$includedir/nutate/plugin.h" \
	-a -f "$includedir/nutate/rotation.h" -a -n "$pc"
check "the built-in plugins are in <libdir>/nutate-<ABI major>" \
	sh -c "ls '$plugindir'/*.so && test -f '$plugindir/quaternion.so' &&
	       test '${plugindir##*/}' = 'nutate-$(pkg-config \
	       --variable=abi_major nutate-plugin)'"

echo "=== pkg-config nutate-plugin"
cat "$pc"
echo "cflags: $(pkg-config --cflags nutate-plugin)"
echo "libs:   '$(pkg-config --libs nutate-plugin)'"
check "Cflags is -I<staged includedir>, and there are no libs" \
	test "$(pkg-config --cflags nutate-plugin | xargs)" = \
	"-I$includedir" -a -z "$(pkg-config --libs nutate-plugin | xargs)"
abi=$(awk '$2 == "NT_ABI_MAJOR" {print $3}' "$includedir/nutate/plugin.h")
check "abi_major ($(pkg-config --variable=abi_major nutate-plugin)) is plugin.h's NT_ABI_MAJOR ($abi)" \
	test "$(pkg-config --variable=abi_major nutate-plugin)" = "$abi"
check "the program's compiled-in plugin directory is plugindir ($installdir)" \
	sh -c "'$bin' plugins | grep '^search path:' | grep -qF ' $installdir'"

echo "=== build docs/examples against the staged SDK"
# The staging directory as sysroot: pkg-config's -I and plugindir point
# into it, and stay so when meson reconfigures.
printf "[properties]\nsys_root = '%s'\n" "$stage" >"$root/build-ci-sdk-native.ini"
check "docs/examples configures and builds (-Dwerror=true)" \
	sh -c "meson setup '$examples' docs/examples -Dwerror=true \
	       --native-file '$root/build-ci-sdk-native.ini' \
	       --pkg-config-path '$PKG_CONFIG_PATH' -Dnutate='$bin' &&
	       ninja -C '$examples'"
[ "$failed" -eq 0 ] || finish
check "examples include the staged headers, not the source tree's" \
	sh -c "grep -q -- '-I$includedir' '$examples/compile_commands.json' &&
	       ! grep -q -- '$root/core/include' '$examples/compile_commands.json'"
for so in "$examples"/*.so; do
	check "${so##*/} exports only nt_plugin_query" \
		test "$(nm -D --defined-only "$so" | awk '{print $3}')" = \
		nt_plugin_query
done

# The guide's build without meson (section 3.7), as it is written there:
# the same plugin, with nothing but nt_plugin_query exported.
cc_line=$(grep '^cc -shared .* two_layer\.c' docs/plugin-guide.md)
cc_dir=$root/build-ci-sdk-cc
rm -rf "$cc_dir" && mkdir -p "$cc_dir" && cp docs/examples/two_layer.c "$cc_dir/"
check "the guide's cc line builds two-layer.so ($cc_line)" \
	sh -c "test -n '$cc_line' && cd '$cc_dir' && $cc_line &&
	       test \"\$(nm -D --defined-only two-layer.so | awk '{print \$3}')\" = \
	       nt_plugin_query &&
	       '$bin' describe ./two-layer.so | grep -q '^two-layer (atmosphere'"
rm -rf "$cc_dir"

echo "=== the examples' tests (staged nutate, NUTATE_PLUGIN_PATH=$examples:$plugindir)"
meson test -C "$examples" --print-errorlogs 2>&1 | tee "$root/ci-sdk-test.log" |
	tail -n 16
ok=$(awk '/^Ok:/ {print $2}' "$root/ci-sdk-test.log" | tail -n 1)
bad=$(awk '/^(Fail|Timeout|Unexpected Pass):/ {s += $NF} END {print s + 0}' \
	"$root/ci-sdk-test.log")
passed=$((passed + ${ok:-0}))
failed=$((failed + ${bad:-0}))
[ "${ok:-0}" -gt 0 ] || { echo "FAIL: no example test ran"; failed=$((failed + 1)); }

# The guide's sample of `meson test` (section 3.10) lists every test the
# examples have, and no other: a test added to docs/examples/meson.build
# is added there too.
guide_tests=$(sed -n 's|^ *[0-9]*/[0-9]* \([a-z0-9-]*\)  *OK .*|\1|p' \
	docs/plugin-guide.md | sort)
example_tests=$(meson test -C "$examples" --list 2>/dev/null |
	grep -v '^ninja' | sort)
check "the plugin guide lists the examples' $(echo "$example_tests" | wc -l) tests" \
	test "$guide_tests" = "$example_tests" -a \
	"$(grep -c "^ *[0-9]*/$(echo "$example_tests" | wc -l) " docs/plugin-guide.md)" \
	= "$(echo "$example_tests" | wc -l)"

check "the plugin guide's example outputs are the staged program's" \
	env NUTATE_PLUGIN_PATH="$examples:$plugindir" python3 \
	tests/docs/check-outputs.py --program "$bin" --root "$root" \
	docs/plugin-guide.md

echo "=== install the examples next to the built-in plugins"
check "meson install puts the examples into plugindir" \
	sh -c "meson install -C '$examples' &&
	       test -f '$plugindir/two-layer.so' -a -f '$plugindir/q-switch.so'"
out=$root/build-ci-sdk-out/examples
check "the staged nutate lists them, and nothing broken" \
	sh -c "NUTATE_PLUGIN_PATH='$plugindir' '$bin' plugins | tee /dev/stderr |
	       grep -q '^two-layer .*atmosphere' &&
	       ! NUTATE_PLUGIN_PATH='$plugindir' '$bin' plugins | grep -q '^broken'"
check "the staged nutate flies all four examples from plugindir" \
	env NUTATE_PLUGIN_PATH="$plugindir" sh docs/examples/check-run.sh "$bin" \
	"$out" run docs/examples/configs/steep-low-examples.ini -- \
	run.status=completed event.layer.time event.q-switch.time \
	run.formulation_switches=1 impact.formulation=fine

echo "=== what a user needs beside the program, installed"
share=$(find "$stage" -path '*/share/nutate' -type d | head -n 1)
check "the configs, docs, manual page and completion are installed" \
	test -f "$share/configs/thesis/steep-low.ini" -a \
	-f "$share/docs/config-reference.md" -a \
	-n "$(find "$stage" -path '*/man1/nutate.1')" -a \
	-n "$(find "$stage" -path '*/completions/nutate')"
elsewhere=$(mktemp -d)
check "the staged nutate flies without a config, from anywhere" \
	sh -c "cd '$elsewhere' && NUTATE_PLUGIN_PATH='$plugindir' '$bin' run \
	       -o out >/dev/null && test -s out/trajectory.csv"
check "and an installed config, its table beside it, from anywhere" \
	sh -c "cp '$root/tests/aero/case06-table.ini' \
	       '$root/tests/aero/cd01.csv' '$elsewhere/' && cd / &&
	       NUTATE_PLUGIN_PATH='$plugindir' '$bin' run \
	       '$share/configs/thesis/steep-low.ini' -o '$elsewhere/thesis' \
	       >/dev/null && NUTATE_PLUGIN_PATH='$plugindir' '$bin' run \
	       '$elsewhere/case06-table.ini' -o '$elsewhere/table' >/dev/null"
rm -rf "$elsewhere"

echo "=== the guide's code is the examples' code"
check "every code block of docs/plugin-guide.md is in docs/examples" \
	python3 tests/docs/check-guide.py docs/plugin-guide.md docs/examples \
	--root "$root"

rm -f "$root/ci-sdk-test.log" "$root/build-ci-sdk-native.ini"
finish
