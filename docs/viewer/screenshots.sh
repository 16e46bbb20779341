#!/bin/sh
# screenshots.sh NUTATE [CHROMIUM]: the pictures of docs/viewer.md, made
# again from the runs the page describes (run from the source tree's top).
set -eu
nutate=$(realpath "$1")
chromium=${2:-chromium}
top=$(pwd)
out=$top/docs/viewer
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
ln -s "$top/configs" "$work/configs"
cd "$work"
shot() { # page, time, picture
	"$chromium" --headless --no-sandbox --disable-gpu --hide-scrollbars \
		--force-device-scale-factor=1 --window-size=1280,860 \
		--user-data-dir="$work/profile" --screenshot="$out/$3" \
		"file://$work/$1#t=$2" 2>/dev/null
}
"$nutate" run configs/thesis/steep-low.ini \
	-s 'initial.body_rates=20 0.5 0.3 rad/s' --view -o coning
shot coning/view.html 10 coning.png
shot coning/view.html 40.9262642735 impact.png
"$nutate" run configs/thesis/steep-low.ini --view -o sixteenth
"$nutate" run configs/thesis/steep-low.ini -s 'policy.step=1/256 s' \
	--view -o fine
"$nutate" view sixteenth fine -o two.html
shot two.html 36 two-steps.png
