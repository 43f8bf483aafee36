#!/usr/bin/env bash
# Drives `iwdsim drive` with real X key events (xdotool) under Xvfb: holds the accelerator (Up)
# for 2 s, then quits with Escape. There is no window manager: the window is focused by hand.
#   xvfb-run -a tests/window/x11_keys.sh IWDSIM_EXE SCENARIO OUT_DIR
set -u
exe=$1 scenario=$2 out=$3
"$exe" drive "$scenario" -o "$out" --width 640 --height 360 > "$out.stdout" 2> "$out.stderr" &
pid=$!
wid=$(timeout 60 xdotool search --sync --name "iwdsim drive" | head -1)
[ -n "$wid" ] || { kill $pid; echo "no window"; exit 1; }
xdotool windowfocus --sync "$wid" 2>/dev/null || xdotool windowfocus "$wid"
sleep 0.5
xdotool keydown Up; sleep 2.0; xdotool keyup Up
sleep 0.3
xdotool key Escape
wait $pid
echo "drive exit $?"
