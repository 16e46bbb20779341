#!/usr/bin/env bash
# CI for the library (docs/embedding.md): build nutate, install it into a
# staging directory, check what is installed and that libnutate exports
# the public API (nutate/nutate.h) and nothing else, build
# docs/examples/embed against the staged nutate.pc only (pkg-config, with
# the staging directory as sysroot), and run it with the staged library
# and plugins.  Ends with "N passed, N failed" and fails if any check
# failed.
set -uo pipefail
cd "$(dirname "$0")/.."
root=$PWD
build=$root/build-ci-embed
stage=$root/build-ci-embed-stage
example=$root/build-ci-embed-example
config=$root/configs/thesis/steep-low.ini
log=$root/ci-embed-check.log

. "$root/.ci/checks.sh"
finish() {
	rm -f "$log" "$root/build-ci-embed-native.ini"
	report
	exit
}

echo "=== build and stage nutate"
rm -rf "$build" "$stage" "$example"
check "nutate builds (-Dwerror=true)" \
	sh -c "meson setup '$build' -Dwerror=true -Dtests=false &&
	       ninja -j2 -C '$build'"
check "meson install into the staging directory" \
	env DESTDIR="$stage" meson install -C "$build"
[ "$failed" -eq 0 ] || finish

pc=$(find "$stage" -name nutate.pc | head -n 1)
export PKG_CONFIG_PATH=${pc%/*}
export PKG_CONFIG_SYSROOT_DIR=$stage
# pkg-config puts the sysroot in front of the paths it gives.
includedir=$(pkg-config --variable=includedir nutate)
libdir=$(pkg-config --variable=libdir nutate)
plugindir=$(pkg-config --variable=plugindir nutate)
lib=$libdir/libnutate.so.0

echo "=== the install tree"
(cd "$stage" && find . \( -type f -o -type l \) | sort)
check "nutate.pc, nutate/nutate.h and libnutate.so.0 are installed" \
	test -n "$pc" -a -f "$includedir/nutate/nutate.h" \
	-a -f "$includedir/nutate/plugin.h" -a -e "$lib"
check "libnutate.so.0 is the library's soname, libnutate.so links to it" \
	sh -c "objdump -p '$lib' | grep -q 'SONAME *libnutate.so.0\$' &&
	       test \"\$(readlink -f '$libdir/libnutate.so')\" = \
	            \"\$(readlink -f '$lib')\""

echo "=== pkg-config nutate"
cat "$pc"
echo "cflags: $(pkg-config --cflags nutate)"
echo "libs:   $(pkg-config --libs nutate)"
# Cflags: the staged includedir first (then inih's, from Requires.private,
# which the sysroot also prefixes); nothing outside the staging directory.
cflags=$(pkg-config --cflags nutate | xargs)
check "Cflags is -I<staged includedir>, all within the staging directory" \
	sh -c "case '$cflags ' in '-I$includedir '*) ;; *) exit 1 ;; esac &&
	       ! echo '$cflags' | tr ' ' '\n' | grep -v '^-I$stage/'"
check "Libs is -L<staged libdir> -lnutate" \
	test "$(pkg-config --libs nutate | xargs)" = "-L$libdir -lnutate"
check "plugindir ($plugindir) holds the built-in plugins" \
	test -f "$plugindir/quaternion.so" -a -f "$plugindir/exponential.so"
echo "libs of nutate-apps: $(pkg-config --libs nutate-apps)"
check "nutate-apps.pc: Libs is -L<staged libdir> -lnutate-apps -lnutate" \
	test "$(pkg-config --libs nutate-apps | xargs)" = \
	"-L$libdir -lnutate-apps -lnutate"

echo "=== the exported symbols"
nm -D --defined-only "$lib" | awk '{print $3}' | sort >"$root/ci-embed-exported.log"
# Every function nutate.h declares (NUTATE_API ... name(), possibly with
# the name on the next line).
awk '/^NUTATE_API/ {decl = 1} decl {text = text $0 " "}
     decl && /[;]/ {print text; text = ""; decl = 0}' \
	"$includedir/nutate/nutate.h" |
	sed -E 's/\(.*//; s/.*[ *]//' | sort -u >"$root/ci-embed-declared.log"
echo "$(wc -l <"$root/ci-embed-exported.log") exported, $(wc -l \
	<"$root/ci-embed-declared.log") declared in nutate.h"
check "libnutate.so exports only nutate_* symbols (no nt_* internals)" \
	sh -c "test -s '$root/ci-embed-exported.log' &&
	       ! grep -v '^nutate_' '$root/ci-embed-exported.log'"
check "every function nutate.h declares is exported, and only those" \
	diff "$root/ci-embed-declared.log" "$root/ci-embed-exported.log"
rm -f "$root/ci-embed-exported.log" "$root/ci-embed-declared.log"

echo "=== build docs/examples/embed against the staged library"
# The staging directory as sysroot: pkg-config's -I and -L point into it,
# and stay so when meson reconfigures.
printf "[properties]\nsys_root = '%s'\n" "$stage" >"$root/build-ci-embed-native.ini"
check "docs/examples/embed configures and builds (-Dwerror=true)" \
	sh -c "meson setup '$example' docs/examples/embed -Dwerror=true \
	       --native-file '$root/build-ci-embed-native.ini' \
	       --pkg-config-path '$PKG_CONFIG_PATH' &&
	       ninja -j2 -C '$example'"
[ "$failed" -eq 0 ] || finish
check "it includes the staged header and links the staged library only" \
	sh -c "grep -q -- '-I$includedir' '$example/compile_commands.json' &&
	       ! grep -q -- '$root/core' '$example/compile_commands.json' &&
	       ! grep -q -- '$build/' '$example/build.ninja'"

echo "=== run it (LD_LIBRARY_PATH=$libdir NUTATE_PLUGIN_PATH=$plugindir)"
embed=$example/embed
run() { LD_LIBRARY_PATH=$libdir NUTATE_PLUGIN_PATH=$plugindir "$embed" "$@"; }
check "the program loads the staged libnutate.so.0" \
	sh -c "LD_LIBRARY_PATH='$libdir' ldd '$embed' |
	       grep -F 'libnutate.so.0 => $lib'"
out=$root/build-ci-embed-out.txt
run "$config" >"$out" 2>&1
rc=$?
sed 's/^/    /' "$out"
check "it flies $config and exits 0" test "$rc" -eq 0
first=$(sed -n 's/^as given: impact //p' "$out")
second=$(sed -n 's/^at -74 deg: impact //p' "$out")
check "it prints two impacts, and they differ" \
	test -n "$first" -a -n "$second" -a "$first" != "$second"
check "it prints both evaluation counts" \
	test "$(grep -c 'right-hand-side evaluations' "$out")" -eq 2
# The first flight is the staged program's: the same impact time.
t_run=$(LD_LIBRARY_PATH=$libdir NUTATE_PLUGIN_PATH=$plugindir \
	"$(find "$stage" -path '*/bin/nutate' -type f | head -n 1)" \
	run "$config" -o "$root/build-ci-embed-out" 2>/dev/null |
	sed -n 's/^impact: t = \([0-9.]*\) s,.*/\1/p')
t_embed=$(echo "$first" | sed -n 's/^at t = \([0-9.]*\) s,.*/\1/p')
check "its first impact is that of 'nutate run' (t = $t_run s)" \
	test -n "$t_run" -a "$t_run" = "$t_embed"
check "a config that is not there: exit 1 and the message" \
	sh -c "! LD_LIBRARY_PATH='$libdir' '$embed' /no/such.ini 2>'$out' &&
	       grep -q '^embed: /no/such.ini: cannot read file' '$out'"
check "no argument: exit 2 and the usage" \
	sh -c "LD_LIBRARY_PATH='$libdir' '$embed'; test \$? -eq 2"

echo "=== a campaign through libnutate-apps (campaign.c)"
mc_config=$root/configs/mc/steep-low.ini
mc_lib=$root/build-ci-embed-mc-lib
mc_cli=$root/build-ci-embed-mc-cli
check "campaign flies 20 runs of $mc_config and exits 0" \
	sh -c "LD_LIBRARY_PATH='$libdir' NUTATE_PLUGIN_PATH='$plugindir' \
	       '$example/campaign' '$mc_config' 20 '$mc_lib' >'$out' &&
	       grep -q '20 runs.*20 ok' '$out'"
check "its mc.csv is that of 'nutate mc -n 20 --no-plot'" \
	sh -c "LD_LIBRARY_PATH='$libdir' NUTATE_PLUGIN_PATH='$plugindir' \
	       '$(find "$stage" -path '*/bin/nutate' -type f | head -n 1)' \
	       mc '$mc_config' -n 20 -o '$mc_cli' --no-plot >/dev/null &&
	       cmp '$mc_lib/mc.csv' '$mc_cli/mc.csv'"
check "a config without [dispersion]: exit 2 and the message" \
	sh -c "LD_LIBRARY_PATH='$libdir' NUTATE_PLUGIN_PATH='$plugindir' \
	       '$example/campaign' '$config' 20 '$mc_lib' 2>'$out';
	       test \$? -eq 2 && grep -q '^campaign: .*no value to disperse: a campaign needs a \[dispersion\] section' '$out'"
rm -rf "$out" "$root/build-ci-embed-out" "$mc_lib" "$mc_cli"

echo "=== the guide's code is the example's code"
check "docs/embedding.md shows the whole of docs/examples/embed" \
	python3 tests/docs/check-guide.py docs/embedding.md docs/examples \
	--root "$root" --whole embed/embed.c --whole embed/meson.build

finish
