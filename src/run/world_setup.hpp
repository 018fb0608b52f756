// From a scene to a world: contact laws (the dashpot from the clipped model, so that the
// measured restitution is the one asked for), walls, integrator and step.
#pragma once

#include "analysis/projectile_tracker.hpp"
#include "core/world.hpp"
#include "scene/scene_def.hpp"

namespace crater {

/// The world configuration a scene describes (no bodies yet).
WorldConfig worldConfigFor(const SceneDef& scene);

/// The fastest approach speed a contact of the scene is expected to see [m/s], which sets
/// the Hertz law's contact time t_c ~ v^(-1/5): time.impact_speed where given; else
/// sqrt(v^2 + 2 |g| H), v the sum of the two largest start speeds among the projectiles and
/// bodies (two of them head on; one on a wall or a resting grain), H the domain's height (a
/// fall across the box; 0 without a domain). 0 when nothing moves and nothing can fall.
double expectedImpactSpeed(const SceneDef& scene);

/// A body of the scene's `bodies:` list as the world takes it.
BodySpec bodySpecFor(const BodyDef& body);

/// The core's rotation mode of a scene's projectile.rotation or bodies[i].rotation.
RotationMode rotationModeFor(RotationKind rotation);

/// The projectile's rest criteria (projectile.stop_*).
RestCriteria restCriteriaFor(const ProjectileDef& projectile);

}  // namespace crater
