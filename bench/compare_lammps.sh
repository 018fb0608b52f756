#!/usr/bin/env bash
# Crater and LAMMPS on the performance reference problem, back to back, one core each:
# the same prepared bed (16,000 disks of 1.5 mm, 0.24 m box) and projectile (12 mm steel,
# 35 m/s), the same contact law, dt = 7.4e-8 s, 20,000 steps. Prints both throughputs in
# particle (atom) steps per second and their ratio.
#
#   bash bench/compare_lammps.sh [ROUNDS]     (default 1; with more, each is run ROUNDS
#                                            times alternately and the best kept)
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
rounds=${1:-1}
"$here/scripts/setup.sh" >/dev/null
if ! command -v lmp >/dev/null; then
  echo "compare_lammps: installing Debian's lammps"
  sudo_cmd=""
  [ "$(id -u)" -eq 0 ] || sudo_cmd="sudo"
  $sudo_cmd apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq --no-install-recommends lammps
fi
crater="${CRATER_BUILD_DIR:-$here/build}/crater"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
scene="$here/scenes/bench/reference.yaml"

# The bed at t = 0 (prepared once and cached), as a LAMMPS data file. Preparing it is a
# settling run of its own (31 min on session 12's 2 GHz Xeon): its progress stays on stderr.
echo "compare_lammps: the bed (settled on first use, then read from the cache)"
"$crater" run "$scene" --out start --set time.end=1e-12 >/dev/null
python3 "$here/bench/lammps/make_data.py" start/final_state.csv data.reference

best_crater=0
best_lammps=0
for round in $(seq "$rounds"); do
  OMP_NUM_THREADS=1 "$crater" run "$scene" --quiet --out crater-run >/dev/null
  c=$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["particle_steps_per_s"])' crater-run/summary.json)
  OMP_NUM_THREADS=1 lmp -in "$here/bench/lammps/in.reference" -var data data.reference \
    -log lammps.log -screen none
  grep -q "^grain mass: LAMMPS 6.626797" lammps.log ||
    { echo "compare_lammps: LAMMPS's grain mass differs from Crater's:"; grep "^grain mass" lammps.log; exit 1; }
  l=$(awk '/^Loop time of/ {print $9 * $12 / $4}' lammps.log)
  printf 'round %d: Crater %.4g particle-steps/s, LAMMPS %.4g atom-steps/s\n' "$round" "$c" "$l"
  best_crater=$(python3 -c "print(max($best_crater, $c))")
  best_lammps=$(python3 -c "print(max($best_lammps, $l))")
done
echo "LAMMPS timing breakdown (last round):"
sed -n '/^Section |/,/^Other/p' lammps.log
printf 'Crater: %.4g particle-steps/s\nLAMMPS: %.4g atom-steps/s (%s)\nratio Crater/LAMMPS: %.2f\n' \
  "$best_crater" "$best_lammps" "$(lmp -h | sed -n 's|^Large-scale Atomic/Molecular Massively Parallel Simulator - |LAMMPS |p')" \
  "$(python3 -c "print($best_crater / $best_lammps)")"
