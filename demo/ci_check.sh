#!/usr/bin/env bash
# Builds CGAL's Polyhedron demo (from Debian's libcgal-demo sources) with the non-local
# smoothing plugin, starts it under Xvfb, smooths a noisy square tube with the plugin and
# checks that the points moved toward the tube's surface. Exits non-zero on any failure.
#
#   bash demo/ci_check.sh                 # from the repository root, as root (apt-get)
#
# Environment:
#   NONLOCAL_DEMO_BUILD_DIR  build directory (default: build-demo-ci in the repository)
#   NONLOCAL_DEMO_JOBS       parallel build jobs (default: 2)
#   NONLOCAL_DEMO_SKIP_APT=1 do not apt-get install (the packages are already there)
#   NONLOCAL_DEMO_SCREENSHOTS=DIR  also keep the dialog/result screenshots in DIR
#
# Three runs of the demo (and one for screenshots):
#  1. scripted: the demo's Qt Script command-line arguments ('qtscript:...') call the
#     plugin's scripting slots smooth_selected_item() and save_selected_item_as_xyz();
#  2. interactive: the menu action is triggered, the real dialog opens, a screenshot is
#     taken, Return is pressed (xdotool) to accept the defaults, the result is saved and
#     screenshot;
#  3. cancel: the progress dialog's Cancel button stops a long run, the points are unchanged.
set -euo pipefail

repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${NONLOCAL_DEMO_BUILD_DIR:-$repo/build-demo-ci}
jobs=${NONLOCAL_DEMO_JOBS:-2}
start=$(date +%s)
step() { echo "=== [$(( $(date +%s) - start )) s] $*"; }
fail() { echo "FAIL: $*" >&2; exit 1; }
# wait_window REGEX SECONDS: prints the id of a visible window whose name matches. Polls
# instead of `xdotool search --sync`, which aborts on an X error when a window it is
# looking at disappears meanwhile (the demo opens and closes transient windows).
# Matches the names itself: `xdotool search --name` misses the progress dialog.
wait_window() {
  local tries=$(( $2 * 2 )) w
  for (( ; tries > 0; tries-- )); do
    for w in $(xdotool search --onlyvisible --class Polyhedron_3 2> /dev/null); do
      [[ $(xdotool getwindowname "$w" 2> /dev/null) =~ $1 ]] && { echo "$w"; return 0; }
    done
    sleep 0.5
  done
  return 1
}

packages=(
  cmake make g++ python3
  libcgal-dev libcgal-qt5-dev libcgal-demo libeigen3-dev libtbb-dev libboost-dev
  qtbase5-dev qtscript5-dev libqt5svg5-dev libqt5opengl5-dev
  libgl1-mesa-dev libglu1-mesa-dev libgl1-mesa-dri
  xvfb xauth x11-utils xdotool imagemagick fonts-dejavu-core
)
if [[ "${NONLOCAL_DEMO_SKIP_APT:-0}" != 1 ]]; then
  step "apt-get install ${packages[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${packages[@]}" > /dev/null
fi

step "configure $build"
mkdir -p "$build"
cmake -S "$repo" -B "$build" -DCMAKE_BUILD_TYPE=Release \
  -DNONLOCAL_BUILD_DEMO_PLUGIN=ON -DNONLOCAL_BUILD_TESTS=OFF -DNONLOCAL_BUILD_EXAMPLES=OFF \
  -DNONLOCAL_BUILD_BENCHMARKS=OFF -DNONLOCAL_BUILD_TOOLS=OFF > "$build/ci_check.configure.log" 2>&1 \
  || { tail -40 "$build/ci_check.configure.log"; fail "configure"; }

step "build the demo core and the plugin (-j$jobs)"
cmake --build "$build" --target nonlocal_demo -j"$jobs" > "$build/ci_check.build.log" 2>&1 \
  || { grep -B2 -A10 -m5 "error" "$build/ci_check.build.log" || tail -40 "$build/ci_check.build.log"; fail "build"; }

demo_dir=$build/demo/Polyhedron
demo=$demo_dir/Polyhedron_3
[[ -x $demo ]] || fail "$demo was not built"
[[ -f $demo_dir/libnonlocal_smoothing_plugin.so ]] || fail "the plugin was not built"

work=$build/demo_check
rm -rf "$work" && mkdir -p "$work"
cd "$work"   # the demo reads autostart.js and writes nothing else in its working directory
# A noisy square tube (a cube without its z faces): seen along z, its outline shows the noise.
python3 "$repo/demo/scripts/make_noisy_cube.py" tube.xyz --open-ends --points 6000 --noise 0.005 --seed 1

# Own Xvfb with a known display, so that xdotool and import can reach it.
export HOME=$work/home XDG_RUNTIME_DIR=$work/runtime
mkdir -p "$HOME" "$XDG_RUNTIME_DIR" && chmod 700 "$XDG_RUNTIME_DIR"
display_number=$(( 90 + RANDOM % 400 ))
while [[ -e /tmp/.X11-unix/X$display_number || -e /tmp/.X$display_number-lock ]]; do
  display_number=$(( display_number + 1 ))
done
export DISPLAY=:$display_number
Xvfb "$DISPLAY" -screen 0 1280x900x24 -nolisten tcp > xvfb.log 2>&1 &
xvfb_pid=$!
demo_pid=
cleanup() {
  [[ -n $demo_pid ]] && kill "$demo_pid" 2> /dev/null || true
  kill "$xvfb_pid" 2> /dev/null || true
}
trap cleanup EXIT
for _ in $(seq 50); do xdpyinfo > /dev/null 2>&1 && break; sleep 0.2; done
xdpyinfo > /dev/null 2>&1 || fail "Xvfb did not start on $DISPLAY"

# Starts the demo in the background (demo_pid), logging to $1: waits until the X server accepts
# clients, and retries when Qt could not connect to it (seen once on a loaded machine right after
# the previous demo, killed, had left: "qt.qpa.xcb: could not connect to display").
start_demo() {
  local log=$1
  shift
  local attempt
  for attempt in 1 2 3; do
    for _ in $(seq 50); do xdpyinfo > /dev/null 2>&1 && break; sleep 0.2; done
    "$demo" "$@" > "$log" 2>&1 &
    demo_pid=$!
    sleep 3
    if kill -0 "$demo_pid" 2> /dev/null || ! grep -q "could not connect to display" "$log"; then
      return 0
    fi
    echo "warning: the demo could not connect to $DISPLAY (attempt $attempt), retrying"
    wait "$demo_pid" 2> /dev/null || true
    demo_pid=
    sleep 2
  done
  return 1
}

# Fresh demo settings: independent of a user's (plugin blacklist, loaders, ...), with a window
# that fits the screen and points large enough to be seen on the screenshots.
export XDG_CONFIG_HOME=$work/config
mkdir -p "$XDG_CONFIG_HOME/GeometryFactory"
printf '[General]\npoints_size=3\n\n[MainWindow]\npos=@Point(0 0)\nsize=@Size(1280 900)\n' \
  > "$XDG_CONFIG_HOME/GeometryFactory/Polyhedron_3 demo.conf"

# 1. Scripted run. The demo's own XYZ IO plugin reads the file; ours is found next to the
# executable and is the script object `nonlocal_smoothing_plugin`.
step "scripted run: smooth_selected_item(K=30, theta=0.02, 1 iteration, scheme 1)"
script_smooth='if(!nonlocal_smoothing_plugin.smooth_selected_item(30, 0.02, 1, 1)) throw "smoothing failed";'
script_save='if(!nonlocal_smoothing_plugin.save_selected_item_as_xyz("'$work'/scripted.xyz")) throw "saving failed";'
for _ in $(seq 50); do xdpyinfo > /dev/null 2>&1 && break; sleep 0.2; done
timeout 600 "$demo" --no-autostart tube.xyz "qtscript:$script_smooth" "qtscript:$script_save" \
  'qtscript:quit()' > scripted.log 2>&1 || { tail -30 scripted.log; fail "scripted demo run"; }
grep "Non-local smoothing:" scripted.log || { tail -30 scripted.log; fail "no smoothing report"; }
python3 "$repo/demo/scripts/compare_point_sets.py" --open-ends tube.xyz scripted.xyz \
  || fail "scripted run: the points were not smoothed"

# 2. Screenshots of the input and of the menu (cosmetic: only warns on failure).
step "screenshots of the input and of Operations > Point Set Processing"
ortho='viewer.SetOrthoProjection(true)'   # the tube seen along z as a square outline
start_demo menu.log --no-autostart tube.xyz "qtscript:$ortho" || echo "warning: the demo did not start"
if wait_window "CGAL Polyhedron Demo" 60 > /dev/null; then
  sleep 2
  import -window root before.png
  # Menu positions for the 1280x900 window set above.
  xdotool mousemove 121 10 click 1 && sleep 1 && xdotool mousemove 175 59 click 1 && sleep 1 \
    && import -window root -crop 560x110+0+0 +repage menu.png \
    || echo "warning: no menu screenshot"
else
  echo "warning: the main window did not show up for the screenshots"
fi
kill "$demo_pid" 2> /dev/null || true
wait "$demo_pid" 2> /dev/null || true
demo_pid=

# 3. Interactive run: the menu action opens the real dialog; Return accepts its defaults.
# The dialog's exec() runs inside the 'qtscript:' argument: the next argument (saving) is
# only evaluated once the dialog is closed and the smoothing done.
step "interactive run: the action's dialog, accepted with Return"
# The Infos dock is hidden: it shows the input file's absolute path, which belongs to this machine
# and not on a screenshot.
start_demo interactive.log --no-autostart tube.xyz "qtscript:$ortho" 'qtscript:main_window.infoDockWidget.hide()' \
  'qtscript:actionNonlocalSmoothing.trigger()' \
  'qtscript:nonlocal_smoothing_plugin.save_selected_item_as_xyz("'$work'/interactive.xyz")' \
  || { tail -30 interactive.log; fail "the demo did not start"; }
dialog=$(wait_window "Non-local Position Smoothing" 120) \
  || { tail -30 interactive.log; fail "the dialog did not open"; }
sleep 1
import -window root dialog.png
import -window "$dialog" dialog_only.png || echo "warning: no screenshot of the dialog alone"
# No window manager: the modal dialog has the keyboard focus (checked, not assumed).
[[ $(xdotool getwindowfocus getwindowname) == "Non-local Position Smoothing" ]] \
  || xdotool windowfocus --sync "$dialog"
xdotool key Return
for _ in $(seq 600); do
  [[ -s interactive.xyz ]] && break
  kill -0 "$demo_pid" 2> /dev/null || break
  sleep 1
done
[[ -s interactive.xyz ]] || { tail -30 interactive.log; fail "interactive run: no result saved"; }
sleep 2
import -window root result.png
kill "$demo_pid" 2> /dev/null || true
wait "$demo_pid" 2> /dev/null || true
demo_pid=
grep "Non-local smoothing:" interactive.log || { tail -30 interactive.log; fail "no smoothing report"; }
python3 "$repo/demo/scripts/compare_point_sets.py" --open-ends tube.xyz interactive.xyz \
  || fail "interactive run: the points were not smoothed"

# 4. Cancel: a point set large enough to take a while (100k points: minutes in 2026-12; if the
# library gets much faster, raise it); the progress dialog's Cancel button (clicked by
# xdotool) must stop the run and leave every point where it was.
step "cancel run: Cancel in the progress dialog leaves the points unchanged"
python3 "$repo/demo/scripts/make_noisy_cube.py" big.xyz --open-ends --points 100000 --noise 0.005 --seed 2
start_demo cancel.log --no-autostart big.xyz \
  'qtscript:print("smooth_selected_item returned " + nonlocal_smoothing_plugin.smooth_selected_item(50, 0.025, 1, 1))' \
  'qtscript:nonlocal_smoothing_plugin.save_selected_item_as_xyz("'$work'/cancelled.xyz")' \
  'qtscript:quit()' || { tail -30 cancel.log; fail "the demo did not start"; }
# The progress dialog's title is the application's name.
progress=$(wait_window "^Polyhedron_3 demo$" 120) \
  || { tail -30 cancel.log; fail "no progress dialog"; }
sleep 0.5
eval "$(xdotool getwindowgeometry --shell "$progress")"
xdotool mousemove --window "$progress" $(( WIDTH - 52 )) $(( HEIGHT - 24 )) click 1
timeout 120 tail --pid="$demo_pid" -f /dev/null || fail "the demo did not stop after Cancel"
wait "$demo_pid" 2> /dev/null || true
demo_pid=
grep -q "cancelled; the points are unchanged" cancel.log \
  || { tail -30 cancel.log; fail "the run was not cancelled (finished before the click?)"; }
grep -q "smooth_selected_item returned false" cancel.log || fail "cancelled run did not return false"
python3 "$repo/demo/scripts/compare_point_sets.py" --unchanged big.xyz cancelled.xyz \
  || fail "cancel run: points moved"

# Before/after close-up of the viewer (same camera: both runs start from the same view).
if [[ -f before.png ]]; then
  # ImageMagick's default font (Helvetica, from gsfonts) is not installed: name one that is.
  convert -respect-parentheses -font DejaVu-Sans \
          \( before.png -crop 380x380+627+140 +repage -gravity north -splice 0x30 \
               -pointsize 20 -annotate +0+4 "noisy input (6000 points)" \) \
          \( result.png -crop 380x380+627+140 +repage -gravity north -splice 0x30 \
               -pointsize 20 -annotate +0+4 "smoothed (dialog defaults)" \) \
          -bordercolor white -border 5 +append before_after.png \
    || echo "warning: no before/after image"
fi

if [[ -n "${NONLOCAL_DEMO_SCREENSHOTS:-}" ]]; then
  mkdir -p "$NONLOCAL_DEMO_SCREENSHOTS"
  cp dialog.png result.png $(ls menu.png dialog_only.png before_after.png 2> /dev/null) "$NONLOCAL_DEMO_SCREENSHOTS"/
fi
step "demo plugin check passed (screenshots in $work)"
# Three checks: scripted run, dialog run, cancel (any failure exited above).
echo "demo: 3 passed, 0 failed"
