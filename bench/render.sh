#!/usr/bin/env bash
# Rendering benchmark (issue 4). Usage: bench/render.sh [FRAMES]   (default 30)
#  1. frames/s of the renderer alone: 40 000 spheres + the two generated cutters at 1280 x 800
#     (bench/render_bench.cpp);
#  2. the share of a whole run that rendering takes: the preview Dual-Rasp scene with its side camera at
#     1280 x 800 and 2000 fps (91 frames), read from summary.json (frames.share_of_step_loop: the wall
#     time spent capturing, saving and rendering frames over the wall time of the step loop), and the
#     same run without the camera for the difference in whole-run wall time.
set -euo pipefail
cd "$(dirname "$0")/.."
[ -x build/rasp_bench ] && [ -x build/sandbox ] || { tools/setup_deps.sh; tools/build.sh build Release; }
frames=${1:-30}
build/rasp_bench render "$frames"
field() { /usr/bin/python3 -c "import json,sys; j=json.load(open(sys.argv[1]))
for k in sys.argv[2].split('.'): j=j[k]
print(j)" "$1" "$2"; }
out=out/bench/render_run
# The bed is settled (and cached) before either timed run, so that neither pays for it.
build/sandbox run scenes/dual_rasp_preview.yaml -o $out/warm --quiet --set 'cameras=[]' --set time.duration=1.0e-5 \
  --set metrics.window.stop=1.0e-5
build/sandbox run scenes/dual_rasp_preview.yaml -o $out/none --quiet --set 'cameras=[]'
build/sandbox run scenes/dual_rasp_preview.yaml -o $out/camera --quiet --set 'cameras.0.resolution=[1280,800]'
printf "preview run, 1280 x 800 at 2000 fps: %s frames; capturing, saving and rendering them %.1f s of a %.1f s step loop (%.1f %%)\n" \
  "$(field $out/camera/summary.json frames.written)" "$(field $out/camera/summary.json frames.render_wall_time_s)" \
  "$(field $out/camera/summary.json step_loop_wall_time_s)" \
  "$(/usr/bin/python3 -c "import json; print(100*json.load(open('$out/camera/summary.json'))['frames']['share_of_step_loop'])")"
printf "whole run with the camera %.1f s (incl. the MP4), without %.1f s\n" \
  "$(field $out/camera/summary.json wall_time_s)" "$(field $out/none/summary.json wall_time_s)"
