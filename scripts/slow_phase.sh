#!/bin/sh
# The slow phase (docs/reproduction.md#the-slow-phase): the 9 mm glass disk of
# scenes/reproduction/penetration.yaml on its 18 D x 15 D primary bed (10,163 grains), seed 5
# (one of the beds that hold the 9 mm disk at every speed of the penetration sweep), at a slow
# (5 m/s) and a fast (65 m/s) impact, each at the scene's restitution e = 0.5 and at e = 0.1
# and 0.9 (walls.restitution follows contact.restitution). Six runs into
# runs/slow_phase/<case>, at the scene's set-up (k_n = 4e6 N/m, dt = t_c/50, its stop
# criteria and 60 ms cap), sampled every 50 us so that the mean force over a sample interval
# resolves the impact. Every 20th stored state (1 ms) is exported to <case>/grains/ so that
# the grains' kinetic energy can be split into the bed's and the ejecta's (the last state of
# a run that ends between two samples lies off that grid and is not exported). Then
# scripts/slow_phase.py draws media/reproduction/slow_phase.png and prints the table.
#   sh scripts/slow_phase.sh [path/to/crater]
set -e
CRATER=${1:-build/crater}
OUT=runs/slow_phase
BED="--set projectile.diameter=9e-3 --set domain.width=0.162 --set bed.count=10163 --set bed.seed=5"
for v in 5 65; do
  for e in 0.5 0.1 0.9; do
    case=v${v}_e${e}
    start=$(date +%s)
    nice -n 19 "$CRATER" run scenes/reproduction/penetration.yaml $BED \
      --set "projectile.velocity=[0,-$v]" --set contact.restitution=$e \
      --set output.interval=5e-5 --set output.states=true --out "$OUT/$case" --quiet
    echo "$case: $(( $(date +%s) - start )) s wall"
    mkdir -p "$OUT/$case/grains"
    n=$(ls "$OUT/$case/states" | wc -l)
    i=0
    while [ $i -lt "$n" ]; do
      if ! nice -n 19 "$CRATER" export "$OUT/$case" --state "$(awk "BEGIN{print $i * 5e-5}")" \
        --format csv --grains --out "$OUT/$case/grains/$(printf %05d $i).csv" >/dev/null; then
        [ $i -eq $((n - 1)) ] || exit 1
        echo "$case: its last state lies between two samples: not exported"
      fi
      i=$((i + 20))
    done
    rm -r "$OUT/$case/states"
  done
done
/usr/bin/python3 scripts/slow_phase.py "$OUT"
