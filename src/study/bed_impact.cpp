#include "study/bed_impact.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>

#include "analysis/projectile_tracker.hpp"
#include "core/errors.hpp"
#include "run/world_setup.hpp"

namespace crater {

void copyBodies(const World& from, World& to) {
  const Particles& p = from.particles();
  const double thickness = from.config().thickness;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const BodySpec s = p.spec(k, thickness);
    to.add(s);
  }
}

BedImpactResult runBedImpact(const SceneDef& scene, const SceneWorld& bed) {
  if (scene.projectiles.empty() || bed.projectile_ids.empty()) {
    throw InputError("the bed part of the convergence study needs a scene with a bed and a projectile");
  }
  WorldConfig config = worldConfigFor(scene);
  config.allow_unstable_dt = true;  // the ladder's coarse end may pass the limit
  World world(config);
  copyBodies(*bed.world, world);
  world.start();
  const ProjectileDef& def = scene.projectiles.front();
  const std::uint32_t id = bed.projectile_ids.front();
  ProjectileTracker tracker(def.diameter, bed.surface_y, restCriteriaFor(def));
  const Particles& p = world.particles();
  auto observe = [&] {
    const std::uint32_t k = world.indexOf(id);
    tracker.observe(world.time(), p.x[k], p.y[k], p.vx[k], p.vy[k], p.sums[k].contact_force > 0.0);
  };
  BedImpactResult out;
  out.dt = world.dt();
  double scale = 0.0;
  auto residual = [&] {
    const EnergyReport e = world.energy();
    scale = std::max(scale, e.kinetic + e.rotational + e.elastic + e.dissipated_normal +
                                e.dissipated_friction + std::abs(e.external_work));
    return scale > 0 ? std::abs(e.residual) / scale : 0.0;
  };
  const auto start = std::chrono::steady_clock::now();
  try {
    residual();
    observe();
    while (world.time() < scene.time.end - 0.5 * world.dt()) {
      world.step();
      observe();
      if (world.steps() % 256 == 0) residual();
      if (def.end_at_stop && tracker.atRest()) break;
    }
  } catch (const NumericalFailure& failure) {
    out.status = "failed";
    out.message = failure.what();
  }
  out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  out.residual = residual();
  out.steps = world.steps();
  out.max_overlap = world.maxOverlapRatio();
  const std::uint32_t k = world.indexOf(id);
  const ProjectileOutcome o = tracker.finish(world.time(), p.x[k], p.y[k]);
  out.max_depth = o.max_depth;
  out.final_depth = o.final_depth;
  out.stop_time = o.stop_time;
  return out;
}

}  // namespace crater
