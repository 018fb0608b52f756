#include "study/convergence_study.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "bed/size_distribution.hpp"
#include "core/errors.hpp"
#include "run/world_setup.hpp"
#include "study/bed_impact.hpp"
#include "study/collision_cases.hpp"
#include "study/dt_ladder.hpp"
#include "io/atomic_file.hpp"
#include "study/study_table.hpp"

namespace crater {

void studyGrain(const SceneDef& scene, double& radius, double& density) {
  if (scene.bed.present) {
    radius = 0.5 * meanDiameter(scene.bed.size);
    density = scene.bed.density;
  } else if (!scene.bodies.empty()) {
    radius = scene.bodies.front().radius;
    density = scene.bodies.front().density;
  } else if (!scene.projectiles.empty()) {
    radius = 0.5 * scene.projectiles.front().diameter;
    density = scene.projectiles.front().density;
  } else {
    throw InputError("crater study: the scene has no bed, bodies or projectile to take a grain from");
  }
}

namespace {

void say(bool quiet, const std::string& text) {
  if (!quiet) std::fprintf(stderr, "study: %s\n", text.c_str());
}

// Part (a): the closed-form collisions over the ladder.
void collisionPart(const SceneDef& scene, const ConvergenceOptions& o,
                   const std::vector<double>& ladder, const std::filesystem::path& dir,
                   std::ostringstream& summary) {
  const WorldConfig config = worldConfigFor(scene);
  CollisionSetup setup;
  setup.law = config.body_law;
  studyGrain(scene, setup.radius, setup.density);
  setup.thickness = scene.thickness;
  setup.phases = o.phases;
  StudyTable table({"integrator", "onset_correction", "dt_fraction", "dt", "steps", "wall_s",
                    "restitution_rms", "restitution_max", "restitution_mean", "overlap_time_rms",
                    "overlap_time_max", "overlap_time_mean", "rebound_angle_rms", "rebound_angle_max",
                    "spin_rms", "spin_max"});
  StudyTable orders({"integrator", "onset_correction", "measure", "observed_order",
                     "order_finest_pair"});
  summary << "(a) closed-form collisions (grain r = " << setup.radius << " m, k_n = " << setup.law.kn
          << " N/m, e from zeta = " << setup.law.zeta << ", oblique tan(theta) = "
          << obliqueTangent(setup.law) << "), " << o.phases << " onset phases per point\n";
  for (const IntegratorChoice& integ : allIntegrators()) {
    for (bool onset : {true, false}) {
      setup.integrator = integ.integrator;
      setup.law.onset_correction = onset;
      std::vector<double> dts, e_rest, e_overlap, e_angle, e_spin;
      for (double f : ladder) {
        setup.dt_fraction = f;
        CollisionErrors c = measureCollisions(setup);
        // Microseconds of work, on a shared machine: the fastest of three repeats.
        for (int repeat = 1; repeat < 3; ++repeat) {
          c.wall_s = std::min(c.wall_s, measureCollisions(setup).wall_s);
        }
        table.cell(integ.name).cell(onset ? "on" : "off").cell(f).cell(c.dt)
            .cell(static_cast<long long>(c.steps)).cell(c.wall_s)
            .cell(c.restitution.rms).cell(c.restitution.max_abs).cell(c.restitution.mean)
            .cell(c.overlap_time.rms).cell(c.overlap_time.max_abs).cell(c.overlap_time.mean)
            .cell(c.rebound_angle.rms).cell(c.rebound_angle.max_abs)
            .cell(c.spin.rms).cell(c.spin.max_abs);
        table.endRow();
        dts.push_back(f);
        e_rest.push_back(c.restitution.rms);
        e_overlap.push_back(c.overlap_time.rms);
        e_angle.push_back(c.rebound_angle.rms);
        e_spin.push_back(c.spin.rms);
      }
      const std::size_t n = dts.size();
      auto row = [&](const char* measure, const std::vector<double>& err) {
        const double p = observedOrder(dts, err);
        const double last = n >= 2 ? pairOrder(dts[n - 2], err[n - 2], dts[n - 1], err[n - 1])
                                   : std::nan("");
        orders.cell(integ.name).cell(onset ? "on" : "off").cell(measure).cell(p).cell(last);
        orders.endRow();
        char line[200];
        std::snprintf(line, sizeof line, "  %-17s onset %-3s %-14s order %5.2f (finest pair %5.2f)\n",
                      integ.name.c_str(), onset ? "on" : "off", measure, p, last);
        summary << line;
      };
      row("restitution", e_rest);
      row("overlap_time", e_overlap);
      row("rebound_angle", e_angle);
      row("spin", e_spin);
    }
  }
  table.write(dir / "collisions.csv");
  orders.write(dir / "collision_orders.csv");
}

SceneDef variantOf(const SceneDef& scene, const IntegratorChoice& integ, double f) {
  SceneDef v = scene;
  v.time.dt.reset();
  v.time.dt_fraction = f;
  v.time.integrator = integ.kind;
  return v;
}

// Part (b): the bed impact over the ladder, on one prepared bed, and the spread over seeds.
void bedPart(const SceneDef& scene, const ConvergenceOptions& o, const std::vector<double>& ladder,
             const std::filesystem::path& dir, std::ostringstream& summary) {
  say(o.quiet, "preparing the bed (seed " + std::to_string(scene.bed.seed) + ")");
  const SceneWorld bed = buildSceneWorld(scene, o.bed_cache_dir, true);
  StudyTable table({"integrator", "dt_fraction", "dt", "status", "steps", "wall_s", "max_depth",
                    "final_depth", "stop_time", "residual", "max_overlap", "max_depth_error",
                    "final_depth_error"});
  StudyTable orders({"integrator", "measure", "observed_order"});
  StudyTable seeds({"seed", "dt_fraction", "status", "wall_s", "max_depth", "final_depth", "residual"});
  summary << "(b) bed impact: " << bed.world->particles().size() << " bodies, bed seed "
          << scene.bed.seed << "; every run of the ladder hits the same prepared bed\n";
  for (const IntegratorChoice& integ : allIntegrators()) {
    std::vector<BedImpactResult> runs;
    for (double f : ladder) {
      say(o.quiet, integ.name + " dt = t_c * " + std::to_string(f));
      runs.push_back(runBedImpact(variantOf(scene, integ, f), bed));
    }
    const BedImpactResult& ref = runs.back();  // the smallest dt
    std::vector<double> dts, e_max, e_final;
    for (std::size_t k = 0; k < runs.size(); ++k) {
      const BedImpactResult& r = runs[k];
      const double em = r.max_depth - ref.max_depth, ef = r.final_depth - ref.final_depth;
      table.cell(integ.name).cell(ladder[k]).cell(r.dt).cell(r.status)
          .cell(static_cast<long long>(r.steps)).cell(r.wall_s).cell(r.max_depth)
          .cell(r.final_depth).cell(r.stop_time).cell(r.residual).cell(r.max_overlap)
          .cell(em).cell(ef);
      table.endRow();
      if (k + 1 < runs.size() && r.status == "done") {
        dts.push_back(ladder[k]);
        e_max.push_back(em);
        e_final.push_back(ef);
      }
    }
    const double pm = observedOrder(dts, e_max), pf = observedOrder(dts, e_final);
    orders.cell(integ.name).cell("max_depth").cell(pm);
    orders.endRow();
    orders.cell(integ.name).cell("final_depth").cell(pf);
    orders.endRow();
    char line[220];
    std::snprintf(line, sizeof line,
                  "  %-17s reference (t_c*%g): max depth %.4g mm, final %.4g mm; order max %.2f, final %.2f\n",
                  integ.name.c_str(), ladder.back(), 1e3 * ref.max_depth, 1e3 * ref.final_depth, pm, pf);
    summary << line;
  }
  // Several beds, each hit at the ladder's steps from t_c/10 down to the spread's step:
  // the seed-to-seed spread at that step, and the mean shift of each larger step from it
  // over the same beds (paired, so the beds' own scatter cancels).
  std::vector<double> ensemble;
  for (double f : ladder) {
    if (f >= o.band_dt_fraction * (1 - 1e-9)) ensemble.push_back(f);
  }
  if (ensemble.empty() || std::abs(ensemble.back() - o.band_dt_fraction) > 1e-9 * o.band_dt_fraction) {
    ensemble.push_back(o.band_dt_fraction);
  }
  std::vector<std::vector<BedImpactResult>> by_seed;
  for (int s = 0; s < o.band_seeds; ++s) {
    SceneDef prep = scene;
    prep.bed.seed = scene.bed.seed + static_cast<std::uint64_t>(s);
    say(o.quiet, "bed seed " + std::to_string(prep.bed.seed) + " (spread)");
    // Each seed's bed is prepared as `crater run` would with this scene's step.
    const SceneWorld b = buildSceneWorld(prep, o.bed_cache_dir, true);
    std::vector<BedImpactResult> runs;
    for (double f : ensemble) {
      const BedImpactResult r = runBedImpact(variantOf(prep, allIntegrators().front(), f), b);
      seeds.cell(static_cast<long long>(prep.bed.seed)).cell(f).cell(r.status).cell(r.wall_s)
          .cell(r.max_depth).cell(r.final_depth).cell(r.residual);
      seeds.endRow();
      runs.push_back(r);
    }
    by_seed.push_back(runs);
  }
  StudyTable shifts({"dt_fraction", "beds", "max_depth_shift", "max_depth_shift_stderr",
                     "final_depth_shift", "final_depth_shift_stderr"});
  auto meanStd = [](const std::vector<double>& v, double& mean, double& std) {
    mean = 0;
    for (double x : v) mean += x;
    mean /= static_cast<double>(v.size());
    double sq = 0;
    for (double x : v) sq += (x - mean) * (x - mean);
    std = v.size() > 1 ? std::sqrt(sq / static_cast<double>(v.size() - 1)) : std::nan("");
  };
  const std::size_t ref = ensemble.size() - 1;
  std::vector<double> ref_max, ref_final;
  for (const auto& runs : by_seed) {
    if (runs[ref].status != "done") continue;
    ref_max.push_back(runs[ref].max_depth);
    ref_final.push_back(runs[ref].final_depth);
  }
  if (ref_max.size() >= 2) {
    double mm, sm, mf, sf;
    meanStd(ref_max, mm, sm);
    meanStd(ref_final, mf, sf);
    char line[240];
    std::snprintf(line, sizeof line,
                  "  seed-to-seed (%zu beds, VV, dt = t_c*%g): max depth %.4g +- %.3g mm, final %.4g +- %.3g mm\n",
                  ref_max.size(), o.band_dt_fraction, 1e3 * mm, 1e3 * sm, 1e3 * mf, 1e3 * sf);
    summary << line;
    for (std::size_t k = 0; k < ref; ++k) {
      std::vector<double> dm, df;
      for (const auto& runs : by_seed) {
        if (runs[k].status != "done" || runs[ref].status != "done") continue;
        dm.push_back(runs[k].max_depth - runs[ref].max_depth);
        df.push_back(runs[k].final_depth - runs[ref].final_depth);
      }
      if (dm.size() < 2) continue;
      double a, sa, b, sb;
      meanStd(dm, a, sa);
      meanStd(df, b, sb);
      const double n = std::sqrt(static_cast<double>(dm.size()));
      shifts.cell(ensemble[k]).cell(static_cast<long long>(dm.size())).cell(a).cell(sa / n).cell(b)
          .cell(sb / n);
      shifts.endRow();
      std::snprintf(line, sizeof line,
                    "  mean shift at dt = t_c*%g over the same beds: max depth %+.3g +- %.2g mm, final %+.3g +- %.2g mm\n",
                    ensemble[k], 1e3 * a, 1e3 * sa / n, 1e3 * b, 1e3 * sb / n);
      summary << line;
    }
  }
  shifts.write(dir / "bed_shifts.csv");
  table.write(dir / "bed_ladder.csv");
  orders.write(dir / "bed_orders.csv");
  seeds.write(dir / "bed_seeds.csv");
}

}  // namespace

std::string runConvergenceStudy(const SceneDef& scene, const ConvergenceOptions& o,
                                const std::filesystem::path& dir) {
  const std::vector<double> ladder = o.ladder.empty() ? defaultDtLadder() : o.ladder;
  std::filesystem::create_directories(dir);
  std::ostringstream summary;
  summary << "crater study convergence " << scene.name << ": dt / t_c =";
  for (double f : ladder) summary << ' ' << f;
  summary << "\n";
  say(o.quiet, "closed-form collisions");
  collisionPart(scene, o, ladder, dir, summary);
  if (o.bed && scene.bed.present && !scene.projectiles.empty()) bedPart(scene, o, ladder, dir, summary);
  summary << drawStudyPlots("convergence", dir) << "\n";
  writeFileAtomically(dir / "summary.txt", summary.str());
  return summary.str();
}

}  // namespace crater
