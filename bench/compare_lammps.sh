#!/usr/bin/env bash
# Crater and LAMMPS on the performance reference problem, back to back, one core each:
# the same prepared bed (16,000 disks of 1.5 mm, 0.24 m box) and projectile (12 mm steel,
# 35 m/s), the same contact law, dt = 7.4e-8 s, 20,000 steps. Prints both throughputs in
# particle (atom) steps per second and their ratio.
#
#   bash bench/compare_lammps.sh [ROUNDS]     (default 1; with more, each is run ROUNDS
#                                            times alternately and the best kept)
#
# Each run also prints the share of the machine's CPU time the hypervisor took while it ran
# (steal, from /proc/stat, as `crater bench` prints it): on a shared VM a run with steal
# was slowed by the host, not by its code. With ROUNDS >= 2 the median of the rounds' own
# ratios comes last: each round's two runs are minutes apart, the best runs may not be.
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
# settling run of its own (5 to 30 minutes on a 2-vCPU VM): its progress stays on stderr.
echo "compare_lammps: the bed (settled on first use, then read from the cache)"
"$crater" run "$scene" --out start --set time.end=1e-12 >/dev/null
python3 "$here/bench/lammps/make_data.py" start/final_state.csv data.reference

# The machine's stolen and total CPU ticks so far (the first eight numbers of /proc/stat's
# "cpu" line, guest time left out, as `crater bench` counts them; 0 0 where there is no
# such file), and the stolen share between two such readings, in per cent.
cpu_ticks() {
  if [ -r /proc/stat ]; then
    awk '$1 == "cpu" { t = 0; for (f = 2; f <= 9; f++) t += $f; print $9, t; exit }' /proc/stat
  else
    echo 0 0
  fi
}
steal_share() {  # BEFORE_STEAL BEFORE_TOTAL AFTER_STEAL AFTER_TOTAL
  python3 -c "import sys; s0, t0, s1, t1 = map(int, sys.argv[1:]); print(f'{100 * (s1 - s0) / max(1, t1 - t0):.1f}')" "$@"
}

best_crater=0
best_lammps=0
ratios=()
for round in $(seq "$rounds"); do
  before=$(cpu_ticks)
  OMP_NUM_THREADS=1 "$crater" run "$scene" --quiet --out crater-run >/dev/null
  between=$(cpu_ticks)
  c=$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["particle_steps_per_s"])' crater-run/summary.json)
  OMP_NUM_THREADS=1 lmp -in "$here/bench/lammps/in.reference" -var data data.reference \
    -log lammps.log -screen none
  after=$(cpu_ticks)
  grep -q "^grain mass: LAMMPS 6.626797" lammps.log ||
    { echo "compare_lammps: LAMMPS's grain mass differs from Crater's:"; grep "^grain mass" lammps.log; exit 1; }
  l=$(awk '/^Loop time of/ {print $9 * $12 / $4}' lammps.log)
  ratios+=("$(python3 -c "print($c / $l)")")
  # shellcheck disable=SC2086 # the readings are two numbers each
  printf 'round %d: Crater %.4g particle-steps/s (steal %s %%), LAMMPS %.4g atom-steps/s (steal %s %%), ratio %.2f\n' \
    "$round" "$c" "$(steal_share $before $between)" "$l" "$(steal_share $between $after)" "${ratios[-1]}"
  best_crater=$(python3 -c "print(max($best_crater, $c))")
  best_lammps=$(python3 -c "print(max($best_lammps, $l))")
done
echo "LAMMPS timing breakdown (last round):"
sed -n '/^Section |/,/^Other/p' lammps.log
printf 'Crater: %.4g particle-steps/s\nLAMMPS: %.4g atom-steps/s (%s)\nratio Crater/LAMMPS: %.2f\n' \
  "$best_crater" "$best_lammps" "$(lmp -h | sed -n 's|^Large-scale Atomic/Molecular Massively Parallel Simulator - |LAMMPS |p')" \
  "$(python3 -c "print($best_crater / $best_lammps)")"
if [ "$rounds" -ge 2 ]; then
  printf 'ratio round by round: median %.2f\n' \
    "$(python3 -c 'import statistics, sys; print(statistics.median(map(float, sys.argv[1:])))' "${ratios[@]}")"
fi
