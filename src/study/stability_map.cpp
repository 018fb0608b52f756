#include "study/stability_map.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <sstream>

#include "core/errors.hpp"
#include "io/atomic_file.hpp"
#include "run/world_setup.hpp"
#include "study/convergence_study.hpp"
#include "study/study_table.hpp"

namespace crater {
namespace {

constexpr int kColumns = 12;  // grains in the bottom row of the pile
constexpr int kRows = 4;

}  // namespace

StabilityOptions defaultStabilityOptions() {
  StabilityOptions o;
  o.kn = {1e4, 1e5, 1e6, 1e7, 1e8};
  o.speeds = {1.0, 10.0, 30.0, 100.0, 300.0};
  o.dt_fractions = {0.01, 0.02, 0.05, 0.1, 0.15, 0.2, 0.225, 0.25, 0.3, 0.35, 0.4, 0.5, 0.7};
  return o;
}

StabilityPoint runStabilityPoint(const SceneDef& scene, double kn, double speed, double f,
                                 std::int64_t max_steps) {
  double r = 0, density = 0;
  studyGrain(scene, r, density);
  const double d = 2.0 * r;
  double pr = r, pdensity = density;
  if (!scene.projectiles.empty()) {
    pr = 0.5 * scene.projectiles.front().diameter;
    pdensity = scene.projectiles.front().density;
  }
  SceneDef s = scene;
  s.contact.kn = kn;
  s.walls.kn.reset();
  s.walls.left = s.walls.right = s.walls.bottom = true;
  s.walls.top = false;
  s.domain.present = true;
  s.domain.width = kColumns * d;
  const double row = 0.5 * std::sqrt(3.0) * d;
  const double top = r + (kRows - 1) * row + r;
  const double gap = 0.1 * d;
  s.domain.height = top + 2.0 * pr + gap + 100.0 * d;
  s.time.dt.reset();
  s.time.dt_fraction = f;
  WorldConfig config = worldConfigFor(s);
  config.allow_unstable_dt = true;  // the map goes past the limit on purpose
  World world(config);
  for (int j = 0; j < kRows; ++j) {
    const int n = j % 2 == 0 ? kColumns : kColumns - 1;
    for (int i = 0; i < n; ++i) {
      world.add({.x = (j % 2 == 0 ? r : d) + i * d, .y = r + j * row, .radius = r, .density = density});
    }
  }
  // Slightly off the axis so the pile is hit asymmetrically, as a real impact is.
  world.add({.x = 0.5 * s.domain.width + 0.1 * r, .y = top + gap + pr, .vy = -speed, .radius = pr,
             .density = pdensity, .kind = BodyKind::kProjectile});
  world.start();
  StabilityPoint out;
  out.kn = kn;
  out.speed = speed;
  out.dt_fraction = f;
  const StepChoice choice = world.timeStep();
  out.dt = world.dt();
  out.contact_time = choice.contact_time;
  out.core_limit = choice.limit;
  const double heavy = pdensity * std::numbers::pi * pr * pr * s.thickness;
  const double horizon = 5.0 * ((gap + 2.0 * top) / speed + 20.0 * std::numbers::pi * std::sqrt(heavy / kn));
  const std::int64_t steps = std::min<std::int64_t>(max_steps, static_cast<std::int64_t>(horizon / out.dt) + 1);
  double scale = 0.0;
  auto residual = [&] {
    const EnergyReport e = world.energy();
    scale = std::max(scale, e.kinetic + e.rotational + e.elastic + e.dissipated_normal +
                                e.dissipated_friction + std::abs(e.external_work));
    const double res = scale > 0 ? std::abs(e.residual) / scale : 0.0;
    out.residual = std::max(out.residual, std::isfinite(res) ? res : 1e300);
  };
  const auto start = std::chrono::steady_clock::now();
  try {
    residual();
    for (std::int64_t k = 0; k < steps; ++k) {
      world.step();
      if (k % 64 == 0) residual();
    }
    residual();
  } catch (const NumericalFailure& failure) {
    out.failure = failure.what();
  }
  out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  out.steps = world.steps();
  out.max_overlap = world.maxOverlapRatio();
  if (!out.failure.empty()) {
    out.outcome = "blow-up";
  } else if (out.residual > 0.1) {
    out.outcome = "unstable";
  } else if (out.max_overlap > kOverlapFraction) {
    out.outcome = "overlap";
  } else if (out.residual > 0.01) {
    out.outcome = "inaccurate";
  } else {
    out.outcome = "stable";
  }
  return out;
}

std::string runStabilityStudy(const SceneDef& scene, const StabilityOptions& o,
                              const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  StudyTable table({"kn", "speed", "dt_fraction", "outcome", "dt", "contact_time", "core_limit_fraction",
                    "max_overlap", "residual", "steps", "wall_s", "failure"});
  StudyTable limits({"kn", "speed", "largest_stable_fraction", "smallest_blowup_fraction",
                     "core_limit_fraction"});
  std::ostringstream summary;
  double r = 0, density = 0;
  studyGrain(scene, r, density);
  summary << "crater study stability " << scene.name << ": pile of " << kColumns << " x " << kRows
          << " grains (r = " << r << " m), the scene's projectile dropped on it; overlap outcome above "
          << kOverlapFraction << " of the smaller radius\n";
  double worst_blowup = 1e300, best_stable = 0.0, core_fraction = 0.0;
  for (double kn : o.kn) {
    for (double v : o.speeds) {
      double stable = 0.0, blowup = std::nan("");
      for (double f : o.dt_fractions) {
        const StabilityPoint p = runStabilityPoint(scene, kn, v, f, o.max_steps);
        std::string why = p.failure.substr(0, 160);
        std::replace(why.begin(), why.end(), ',', ';');
        std::replace(why.begin(), why.end(), '\n', ' ');
        table.cell(kn).cell(v).cell(f).cell(p.outcome).cell(p.dt).cell(p.contact_time)
            .cell(p.core_limit / p.contact_time).cell(p.max_overlap).cell(p.residual)
            .cell(static_cast<long long>(p.steps)).cell(p.wall_s).cell(why);
        table.endRow();
        core_fraction = p.core_limit / p.contact_time;
        if (p.outcome == "blow-up" || p.outcome == "unstable") {
          if (std::isnan(blowup)) blowup = f;
        } else if (std::isnan(blowup)) {
          stable = f;
        }
        if (!o.quiet) {
          std::fprintf(stderr, "study: kn %.0e v %5.1f dt/tc %.3f: %s (overlap %.3f, residual %.1e)\n",
                       kn, v, f, p.outcome.c_str(), p.max_overlap, p.residual);
        }
      }
      limits.cell(kn).cell(v).cell(stable).cell(blowup).cell(core_fraction);
      limits.endRow();
      // A run that fails at the smallest dt fails for its overlap, not for its step.
      if (!std::isnan(blowup) && stable > 0.0) worst_blowup = std::min(worst_blowup, blowup);
      best_stable = std::max(best_stable, stable);
    }
  }
  char line[300];
  std::snprintf(line, sizeof line,
                "core refusal limit: dt/t_c = %.3f; smallest dt/t_c at which a run stable at smaller dt went unstable or blew up: %.3g; "
                "automatic dt: dt/t_c = %.3g\n",
                core_fraction, worst_blowup, scene.time.dt_fraction);
  summary << line;
  table.write(dir / "stability.csv");
  limits.write(dir / "stability_limits.csv");
  summary << drawStudyPlots("stability", dir) << "\n";
  writeFileAtomically(dir / "summary.txt", summary.str());
  return summary.str();
}

}  // namespace crater
