// crater study convergence: the scene integrated at a ladder of steps for every integrator,
// error against wall time.
//  (a) single collisions of the scene's grain and contact law against the closed forms
//      (collision_cases.hpp), with the onset correction on and off;
//  (b) the scene's bed impact: max and final depth against the smallest-dt run on the same
//      prepared bed, beside the seed-to-seed spread of several beds at one dt, and the mean
//      shift of the larger steps from that dt over the same beds.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "scene/scene_def.hpp"

namespace crater {

struct ConvergenceOptions {
  std::vector<double> ladder;          ///< dt / t_c, largest first; empty: defaultDtLadder()
  int phases = 8;                      ///< onset phases per closed-form point
  bool bed = true;                     ///< run part (b) when the scene has a bed and projectile
  int band_seeds = 5;                  ///< bed realisations for the spread
  double band_dt_fraction = 0.02;      ///< dt / t_c of the spread runs
  std::filesystem::path bed_cache_dir; ///< empty: defaultBedCacheDir()
  bool quiet = false;
};

/// Writes collisions.csv, collision_orders.csv, and where there is a bed bed_ladder.csv,
/// bed_seeds.csv, bed_shifts.csv, bed_orders.csv, then summary.txt, into `out_dir`. Returns summary.txt's text.
std::string runConvergenceStudy(const SceneDef& scene, const ConvergenceOptions& options,
                                const std::filesystem::path& out_dir);

/// Radius [m] and density [kg/m^3] of the scene's typical grain: the bed's mean grain, else
/// its first body, else its projectile.
void studyGrain(const SceneDef& scene, double& radius, double& density);

}  // namespace crater
