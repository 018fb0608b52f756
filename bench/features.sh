#!/usr/bin/env bash
# What the reference problem saves by not using a feature, each measured in one invocation:
#   - friction: `crater bench --features` (the same bed with and without friction, interleaved);
#   - frames and a movie: `crater run scenes/bench/reference.yaml` as shipped (no frames)
#     and with PNG frames plus an MP4 every 1e-4 s (15 of each), alternately, best of ROUNDS.
#
#   bash bench/features.sh [ROUNDS]     (default 2)
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
rounds=${1:-2}
crater="${CRATER_BUILD_DIR:-$here/build}/crater"
scene="$here/scenes/bench/reference.yaml"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export OMP_WAIT_POLICY=passive OMP_NUM_THREADS=1

"$crater" bench "$scene" --features --rounds "$rounds"

frames=(--set 'output.frames={interval: 1.0e-4, width: 960, height: 540, colour: force}'
        --set 'output.movie={fps: 30, width: 960, height: 540, interval: 1.0e-4}')
best_plain=0
best_frames=0
rate() { python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["particle_steps_per_s"])' "$1"; }
for round in $(seq "$rounds"); do
  "$crater" run "$scene" --quiet --out "$work/plain-$round" >/dev/null
  "$crater" run "$scene" --quiet --out "$work/frames-$round" "${frames[@]}" >/dev/null
  p=$(rate "$work/plain-$round/summary.json")
  f=$(rate "$work/frames-$round/summary.json")
  n=$(ls "$work/frames-$round/frames" | wc -l)
  printf 'round %d: no frames %.4g particle-steps/s; %d frames + movie %.4g\n' "$round" "$p" "$n" "$f"
  best_plain=$(python3 -c "print(max($best_plain, $p))")
  best_frames=$(python3 -c "print(max($best_frames, $f))")
done
printf 'crater run, best of %d: no frames %.4g, frames + movie %.4g particle-steps/s (no frames is %.3fx)\n' \
  "$rounds" "$best_plain" "$best_frames" "$(python3 -c "print($best_plain / $best_frames)")"
