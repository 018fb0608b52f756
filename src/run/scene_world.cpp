#include "run/scene_world.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <nlohmann/json.hpp>

#include "analysis/free_surface.hpp"
#include "bed/bed_preparation.hpp"
#include "bed/given_bed.hpp"
#include "core/errors.hpp"
#include "run/bed_structure_report.hpp"
#include "run/material_laws.hpp"
#include "run/progress.hpp"
#include "run/world_setup.hpp"

namespace crater {
namespace {

using Json = nlohmann::json;

Json bedJson(const PreparedBed& bed, const BedDef& def) {
  const std::size_t count = bed.grains.size();
  Json out{{"grains", count},
              {"packing_fraction", bed.packing_fraction},
              {"surface_height", bed.surface_height},
              {"settle_time", bed.settle_time},
              {"settle_steps", bed.settle_steps},
              {"kinetic_ratio", bed.kinetic_ratio},
              {"softening", bed.softening},
              {"soft_steps", bed.soft_steps},
              {"ramp_steps", bed.ramp_steps},
              {"preparation_wall_s", bed.preparation_wall_s},
              {"from_cache", bed.from_cache},
              {"cache_file", bed.cache_file}};
  if (def.level > 0) {
    out["level"] = def.level;
    out["levelled_off"] = def.count - static_cast<std::int64_t>(count);
  }
  if (!bed.source_file.empty()) {
    out["source_file"] = bed.source_file;
    out["skipped_bodies"] = bed.skipped_bodies;
  }
  return out;
}

// Places a projectile whose x or y the scene left open: x the middle of the box, y just
// above the free surface near x (lowest point `gap` above it).
BodySpec projectileSpec(const ProjectileDef& def, const SceneDef& scene,
                        const std::vector<BedGrain>& grains, double& surface_y) {
  const double r = 0.5 * def.diameter;
  BodySpec s;
  s.radius = r;
  s.density = def.density;
  s.vx = def.velocity[0];
  s.vy = def.velocity[1];
  s.omega = def.omega;
  s.rotation = rotationModeFor(def.rotation);
  s.kind = BodyKind::kProjectile;
  s.material = materialIndexOf(scene, def.material);
  s.x = def.x.value_or(scene.domain.present ? 0.5 * scene.domain.width : 0.0);
  surface_y = std::numeric_limits<double>::quiet_NaN();
  if (!grains.empty()) {
    std::vector<double> gx, gy, gr;
    for (const BedGrain& g : grains) {
      gx.push_back(g.x);
      gy.push_back(g.y);
      gr.push_back(g.radius);
    }
    // Over the projectile's width and a few grains more, so a dip does not fool it.
    const double mean_d = 2.0 * gr[gr.size() / 2];
    surface_y = freeSurfaceHeight(gx, gy, gr, s.x, std::max(r, 5.0 * mean_d));
  }
  const double floor_y = std::isfinite(surface_y) ? surface_y : 0.0;
  if (def.y) {
    s.y = *def.y;
  } else {
    // `gap` above the surface, and above every grain that stands proud of it under the
    // projectile: the lowest height at which it would touch each grain, plus gap.
    s.y = floor_y + def.gap + r;
    for (const BedGrain& g : grains) {
      const double reach = r + g.radius, dx = g.x - s.x;
      if (std::abs(dx) < reach) s.y = std::max(s.y, g.y + std::sqrt(reach * reach - dx * dx) + def.gap);
    }
  }
  for (const BedGrain& g : grains) {
    const double reach = r + g.radius;
    if ((g.x - s.x) * (g.x - s.x) + (g.y - s.y) * (g.y - s.y) < reach * reach) {
      throw InputError("projectile.y = " + std::to_string(s.y) +
                       " m puts the projectile inside the bed (the surface near x is at " +
                       std::to_string(floor_y) + " m): leave projectile.y out to place it just "
                       "above the surface");
    }
  }
  return s;
}

}  // namespace

SceneWorld buildSceneWorld(const SceneDef& scene, const std::filesystem::path& bed_cache_dir,
                           bool quiet, const std::function<bool()>& interrupted, int threads) {
  SceneWorld out;
  WorldConfig config = worldConfigFor(scene);
  config.threads = threads;
  PreparedBed bed;
  if (scene.bed.present) {
    Progress progress(scene.bed.file.empty() ? "preparing bed" : "reading bed", quiet);
    const SettleProgress note = [&](double t, double ratio) {
      if (interrupted && interrupted()) {
        throw Interrupted(scene.bed.cache && scene.bed.file.empty()
                              ? "interrupted while preparing the bed; its settling so far is kept in "
                                "the bed cache, and the next run continues it"
                              : "interrupted while preparing the bed; nothing was written");
      }
      char text[96];
      std::snprintf(text, sizeof text, "settling, t = %.3g s, KE/(m g d) = %.2e", t, ratio);
      progress.note(text);
    };
    // A given bed (bed.file) enters the world by the same path as a deposited one.
    bed = scene.bed.file.empty()
              ? prepareBed(scene.bed, bedConfigFor(scene, config), scene.domain.width,
                           bed_cache_dir.empty() ? defaultBedCacheDir() : bed_cache_dir, note)
              : loadGivenBed(scene.bed, bedConfigFor(scene, config), scene.domain.width, scene.domain.height, note);
    progress.done();
  }
  out.world = std::make_unique<World>(config);
  World& world = *out.world;
  const std::uint8_t bed_material = materialIndexOf(scene, scene.bed.material);
  for (const BedGrain& g : bed.grains) {
    world.add({.x = g.x, .y = g.y, .vx = g.vx, .vy = g.vy, .omega = g.omega, .radius = g.radius,
               .density = bed.density, .kind = BodyKind::kGrain, .material = bed_material});
  }
  for (std::size_t k = 0; k < scene.bodies.size(); ++k) {
    BodySpec spec = bodySpecFor(scene.bodies[k]);
    spec.material = materialIndexOf(scene, scene.bodies[k].material);
    // A body inside the prepared bed would start with an overlap of a grain's size: say
    // so now (exit 2) rather than stop at step 0 with advice about stiffness.
    for (const BedGrain& g : bed.grains) {
      const double reach = spec.radius + g.radius;
      if ((g.x - spec.x) * (g.x - spec.x) + (g.y - spec.y) * (g.y - spec.y) < reach * reach) {
        throw InputError("bodies[" + std::to_string(k) + "] at (" + std::to_string(spec.x) + ", " +
                         std::to_string(spec.y) + ") m overlaps a grain of the prepared bed (at (" +
                         std::to_string(g.x) + ", " + std::to_string(g.y) +
                         ") m; the bed's surface is near y = " + std::to_string(bed.surface_height) +
                         " m): place it above the bed");
      }
    }
    world.add(spec);
  }
  out.surface_y = std::numeric_limits<double>::quiet_NaN();
  double impact_x = 0.5 * scene.domain.width;  // the first projectile's x, where there is one
  for (std::size_t k = 0; k < scene.projectiles.size(); ++k) {
    double surface = 0.0;
    const BodySpec spec = projectileSpec(scene.projectiles[k], scene, bed.grains, surface);
    if (k == 0) {
      out.surface_y = surface;
      impact_x = spec.x;
    }
    out.projectile_ids.push_back(world.add(spec));
  }
  if (scene.bed.present) {
    Json json = bedJson(bed, scene.bed);
    json["structure"] = bedStructureJson(structureOfBed(bed, scene, impact_x));
    out.bed_json = json.dump();
  } else {
    out.bed_json = "null";
  }
  return out;
}

}  // namespace crater
