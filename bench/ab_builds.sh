#!/usr/bin/env bash
# Two builds of crater on the performance reference problem, alternated on one core: is B
# faster than A, and by how much, on a machine whose speed drifts (a shared VM's can drift by
# 30 % within the hour). Round r runs A then B (B then A when r is even)
# for STEPS steps each and prints B/A; the end gives the median B/A over the rounds, its
# quartiles and its range. Only the median of many short rounds means anything there: run it
# once with the same build as A and B to see the spread the machine alone gives.
#
#   bash bench/ab_builds.sh CRATER_A CRATER_B [ROUNDS] [STEPS]   (default 30 rounds, 2000 steps)
#
# Both builds step the same cached bed (prepared on first use); CPU picks the core
# (default 0). The figure is summary.json's particle_steps_per_s: the impact phase only.
set -euo pipefail
if [ $# -lt 2 ]; then
  sed -n '2,12p' "$0" | sed 's/^# \{0,1\}//'
  exit 2
fi
here=$(cd "$(dirname "$0")/.." && pwd)
a=$(realpath "$1")
b=$(realpath "$2")
rounds=${3:-30}
steps=${4:-2000}
for bin in "$a" "$b"; do
  [ -x "$bin" ] || { echo "ab_builds: $bin is not an executable" >&2; exit 2; }
done
scene="$here/scenes/bench/reference.yaml"
end=$(python3 -c "print($steps * 7.4e-8)")  # the scene's dt
pin=()
command -v taskset >/dev/null && pin=(taskset -c "${CPU:-0}")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export OMP_NUM_THREADS=1

# Particle-steps/s of one run of build $1.
speed() {
  rm -rf "$work/run"
  "${pin[@]}" "$1" run "$scene" --quiet --out "$work/run" --set "time.end=$end" >/dev/null
  python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["particle_steps_per_s"])' \
    "$work/run/summary.json"
}

"$a" run "$scene" --quiet --out "$work/run" --set time.end=1e-12 >/dev/null  # the bed, cached
ratios=()
for round in $(seq "$rounds"); do
  if [ $((round % 2)) -eq 1 ]; then
    sa=$(speed "$a"); sb=$(speed "$b")
  else
    sb=$(speed "$b"); sa=$(speed "$a")
  fi
  ratio=$(python3 -c "print($sb / $sa)")
  ratios+=("$ratio")
  printf 'round %d: A %.4g, B %.4g particle-steps/s, B/A %.3f\n' "$round" "$sa" "$sb" "$ratio"
done
python3 - "${ratios[@]}" <<'EOF'
import statistics, sys
r = sorted(float(x) for x in sys.argv[1:])
q = statistics.quantiles(r, n=4) if len(r) >= 2 else [r[0]] * 3
print(f"B/A over {len(r)} rounds: median {statistics.median(r):.3f}, "
      f"quartiles {q[0]:.3f} - {q[2]:.3f}, range {r[0]:.3f} - {r[-1]:.3f}")
EOF
