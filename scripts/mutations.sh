#!/usr/bin/env bash
# Shows that the validation tests catch the faults they are written against. Each
# mutation (CMake option CRATER_MUTATION, the CRATER_MUTATION_* blocks in src/core) is
# built in its own folder build-mutation-<name> (Release, ccache when present; only
# validation_tests and what it needs), then each test named for it below is run alone:
# PASS when that test fails, as it must; FAIL when it passes, i.e. the mutation survived.
# Exits 1 if any mutation survives any of its tests. Not part of the test suite: each
# mutation recompiles the files it touches (minutes on 2 cores).
# Usage: scripts/mutations.sh [NAME...]   default: all. Environment: CRATER_MUTATION_JOBS
# (build jobs, default nproc).
set -uo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
jobs=${CRATER_MUTATION_JOBS:-$(nproc)}

# The tests each mutation must fail (GoogleTest filters; each line is run on its own).
declare -A named=(
  [restitution_2pct]="RestitutionModel.DampingForRestitutionMatchesTheReferenceInversion
Restitutions/HeadOn.DiskOnWallRestitutionAndContactTime/*
Restitutions/HeadOn.DiskOnDiskRestitutionAndContactTime/*
ObliqueImpact.ElasticCapMatchesTheClosedFormWithElasticImpulse
EndOfContact.NoAttractionAndFreePartingWhileStillOverlapping"
  [model_no_clip]="RestitutionModel.ClippedCollisionMatchesTheReferenceAtTheTextbookDamping
RestitutionModel.ClippedReboundAtTextbookDampingMatchesTheNotesTable
ReferenceOscillator.ClippedTendsToTheTextbookAtSmallDamping
Restitutions/HeadOn.DiskOnWallRestitutionAndContactTime/*"
  [no_clip]="Restitutions/HeadOn.DiskOnWallRestitutionAndContactTime/*
EndOfContact.NoAttractionAndFreePartingWhileStillOverlapping"
  [wrong_mu]="SlidingDisk.RollsAtTwoThirdsOfItsSpeedFromTheSlipToRollTime
ObliqueSweep.ElasticCapSlidesAboveTheThresholdAndSticksWellBelow
ObliqueSweep.TotalCapSlidesAboveTheThresholdAndSticksWellBelow
ObliqueImpact.TotalCapMatchesTheClosedForm"
  [cap_swapped]="ObliqueSweep.ElasticCapSlidesAboveTheThresholdAndSticksWellBelow
ObliqueSweep.TotalCapSlidesAboveTheThresholdAndSticksWellBelow
ObliqueImpact.ElasticCapMatchesTheClosedFormWithElasticImpulse"
)
order=(restitution_2pct model_no_clip no_clip wrong_mu cap_swapped)
(($#)) && order=("$@")

launcher=()
command -v ccache >/dev/null &&
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
survived=0
for name in "${order[@]}"; do
  if [[ -z ${named[$name]+set} ]]; then
    echo "unknown mutation '$name' (known: ${!named[*]})" >&2
    exit 2
  fi
  dir=$here/build-mutation-$name
  if ! { cmake -S "$here" -B "$dir" "${launcher[@]}" -DCMAKE_BUILD_TYPE=Release \
           -DCRATER_MUTATION="$name" >/dev/null 2>&1 &&
         cmake --build "$dir" -j "$jobs" --target validation_tests >"$dir/build.log" 2>&1; }; then
    echo "ERROR $name: the build failed (see $dir/build.log)"
    survived=1
    continue
  fi
  while IFS= read -r filter; do
    if "$dir/tests/validation_tests" --gtest_filter="$filter" --gtest_brief=1 >/dev/null 2>&1; then
      echo "FAIL $name: $filter passed (the mutation survived)"
      survived=1
    else
      echo "PASS $name: $filter failed, as it must"
    fi
  done <<<"${named[$name]}"
done
exit $survived
