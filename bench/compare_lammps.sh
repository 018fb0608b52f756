#!/usr/bin/env bash
# Crater and LAMMPS on the performance reference problem, one core each, on two beds of the
# reference size (16,000 disks of 1.5 mm in a 0.24 m box): Crater's own prepared bed, and a
# bed prepared by LAMMPS itself (bench/lammps/in.prepare_bed: a jittered lattice settled
# with a softened contact, then stiffened) and given to Crater as bed.file. The same
# projectile (12 mm steel, 35 m/s, placed by Crater above each bed), the same contact law,
# dt = 7.4e-8 s, 20,000 steps. Prints both throughputs in particle (atom) steps per second
# and their ratio, per bed.
#
#   bash bench/compare_lammps.sh [ROUNDS]     (default 1; with more, every round runs the four
#                                            cases in turn and the best of each is kept)
#
# Each run also prints the share of the machine's CPU time the hypervisor took while it ran
# (steal, from /proc/stat, as `crater bench` prints it): on a shared VM a run with steal
# was slowed by the host, not by its code. With ROUNDS >= 2 the median of the rounds' own
# ratios comes last, per bed: each round's runs are minutes apart, the best runs may not be.
#
# Both beds are cached: Crater's in its bed cache, LAMMPS's as
# $CACHE/lammps-bed-KEY.data, KEY a hash of in.prepare_bed's text and the LAMMPS version
# ($CACHE = $CRATER_CACHE_DIR, else $XDG_CACHE_HOME/crater/beds, else ~/.cache/crater/beds,
# as Crater's), with its preparation time beside it in lammps-bed-KEY.seconds.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
rounds=${1:-1}
build="${CRATER_BUILD_DIR:-$here/build}"
# Only the program is needed: in a configured tree build just it, else set everything up.
if [ -f "$build/CMakeCache.txt" ]; then
  cmake --build "$build" -j "$(nproc)" --target crater >/dev/null
else
  "$here/scripts/setup.sh" >/dev/null
fi
if ! command -v lmp >/dev/null; then
  echo "compare_lammps: installing Debian's lammps"
  sudo_cmd=""
  [ "$(id -u)" -eq 0 ] || sudo_cmd="sudo"
  $sudo_cmd apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq --no-install-recommends lammps
fi
crater="$build/crater"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
scene="$here/scenes/bench/reference.yaml"
lammps_version=$(lmp -h | sed -n 's|^Large-scale Atomic/Molecular Massively Parallel Simulator - |LAMMPS |p')

# Crater's bed at t = 0 (prepared once and cached), as a LAMMPS data file. Preparing it is a
# settling run of its own (5 to 30 minutes on a 2-vCPU VM): its progress stays on stderr.
echo "compare_lammps: Crater's bed (settled on first use, then read from the cache)"
"$crater" run "$scene" --out start-crater --set time.end=1e-12 >/dev/null
python3 "$here/bench/lammps/make_data.py" start-crater/final_state.csv data.crater

# LAMMPS's bed: prepared once per version of the deck and of LAMMPS, then cached.
cache="${CRATER_CACHE_DIR:-${XDG_CACHE_HOME:-$HOME/.cache}/crater/beds}"
mkdir -p "$cache"
key=$( { cat "$here/bench/lammps/in.prepare_bed"; echo "$lammps_version"; } | sha256sum | cut -c1-16)
lammps_bed="$cache/lammps-bed-$key.data"
if [ ! -f "$lammps_bed" ]; then
  echo "compare_lammps: LAMMPS's bed (bench/lammps/in.prepare_bed, one core; settled once, then cached)"
  start_s=$(date +%s.%N)
  OMP_NUM_THREADS=1 lmp -in "$here/bench/lammps/in.prepare_bed" -var out "$work/prepared.data" \
    -log prepare.log -screen none
  python3 -c "import sys; print(f'{float(sys.argv[2]) - float(sys.argv[1]):.0f}')" "$start_s" "$(date +%s.%N)" \
    >"$work/prepared.seconds"
  grep "^settled:" prepare.log
  mv "$work/prepared.seconds" "$cache/lammps-bed-$key.seconds"
  mv "$work/prepared.data" "$lammps_bed"
fi
echo "compare_lammps: LAMMPS's bed $lammps_bed (prepared in $(cat "$cache/lammps-bed-$key.seconds") s wall)"
# The reference scene with that bed as its bed.file; Crater places the projectile above it.
python3 - "$scene" "$lammps_bed" scene-lammps-bed.yaml <<'EOF'
import sys, yaml
scene = yaml.safe_load(open(sys.argv[1]))
scene["name"] = "reference-lammps-bed"
scene["bed"] = {"file": sys.argv[2], "format": "lammps-data", "density": scene["bed"]["density"]}
yaml.safe_dump(scene, open(sys.argv[3], "w"), sort_keys=False)
EOF
"$crater" run scene-lammps-bed.yaml --out start-lammps --set time.end=1e-12 >/dev/null
python3 "$here/bench/lammps/make_data.py" start-lammps/final_state.csv data.lammps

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

# One bed's pair of runs: Crater on SCENE, LAMMPS on DATA; prints the round's line and sets
# the throughputs c and l.
run_pair() {  # BED_NAME SCENE DATA ROUND
  local before between after
  before=$(cpu_ticks)
  OMP_NUM_THREADS=1 "$crater" run "$2" --quiet --out "crater-$1" >/dev/null
  between=$(cpu_ticks)
  c=$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["particle_steps_per_s"])' "crater-$1/summary.json")
  OMP_NUM_THREADS=1 lmp -in "$here/bench/lammps/in.reference" -var data "$3" -log "lammps-$1.log" -screen none
  after=$(cpu_ticks)
  grep -q "^grain mass: LAMMPS 6.626797" "lammps-$1.log" ||
    { echo "compare_lammps: LAMMPS's grain mass differs from Crater's:"; grep "^grain mass" "lammps-$1.log"; exit 1; }
  l=$(awk '/^Loop time of/ {print $9 * $12 / $4}' "lammps-$1.log")
  # shellcheck disable=SC2086 # the readings are two numbers each
  printf 'round %d, %s bed: Crater %.4g particle-steps/s (steal %s %%), LAMMPS %.4g atom-steps/s (steal %s %%), ratio %.2f\n' \
    "$4" "$1" "$c" "$(steal_share $before $between)" "$l" "$(steal_share $between $after)" \
    "$(python3 -c "print($c / $l)")"
}

declare -A best_crater best_lammps ratios
beds=(crater lammps)
declare -A scenes=([crater]="$scene" [lammps]=scene-lammps-bed.yaml)
for bed in "${beds[@]}"; do best_crater[$bed]=0; best_lammps[$bed]=0; ratios[$bed]=""; done
for round in $(seq "$rounds"); do
  for bed in "${beds[@]}"; do
    run_pair "$bed" "${scenes[$bed]}" "data.$bed" "$round"
    ratios[$bed]+=" $(python3 -c "print($c / $l)")"
    best_crater[$bed]=$(python3 -c "print(max(${best_crater[$bed]}, $c))")
    best_lammps[$bed]=$(python3 -c "print(max(${best_lammps[$bed]}, $l))")
  done
done
echo "LAMMPS timing breakdown (last round, LAMMPS's bed):"
sed -n '/^Section |/,/^Other/p' lammps-lammps.log
for bed in "${beds[@]}"; do
  printf '%s bed: Crater %.4g particle-steps/s, LAMMPS %.4g atom-steps/s (%s), ratio Crater/LAMMPS %.2f\n' \
    "$bed" "${best_crater[$bed]}" "${best_lammps[$bed]}" "$lammps_version" \
    "$(python3 -c "print(${best_crater[$bed]} / ${best_lammps[$bed]})")"
  if [ "$rounds" -ge 2 ]; then
    # shellcheck disable=SC2086 # the list is one number a round
    printf '%s bed: ratio round by round: median %.2f\n' "$bed" \
      "$(python3 -c 'import statistics, sys; print(statistics.median(map(float, sys.argv[1:])))' ${ratios[$bed]})"
  fi
done
