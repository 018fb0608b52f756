#include "run/world_setup.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <vector>

#include "core/errors.hpp"
#include "core/hertz_model.hpp"
#include "core/restitution_model.hpp"
#include "run/material_laws.hpp"

namespace crater {

RotationMode rotationModeFor(RotationKind rotation) {
  switch (rotation) {
    case RotationKind::kLocked: return RotationMode::kLocked;
    case RotationKind::kDriven: return RotationMode::kDriven;
    case RotationKind::kFree: break;
  }
  return RotationMode::kFree;
}

namespace {

/// The lightest free body the scene defines [kg]: the bed's smallest grain (a deposited
/// bed's), the bodies, the projectiles; 0 where there is none. A given bed's grains are
/// not read here (scene_checks.cpp asks for contact.gamma_n with one).
double lightestMass(const SceneDef& scene) {
  double lightest = 0.0;
  auto consider = [&](double radius, double density) {
    const double m = density * std::numbers::pi * radius * radius * scene.thickness;
    if (lightest == 0.0 || m < lightest) lightest = m;
  };
  if (scene.bed.present && scene.bed.file.empty()) {
    const SizeDistributionDef& s = scene.bed.size;
    const double d = s.kind == SizeKind::kMono       ? s.diameter
                     : s.kind == SizeKind::kDiscrete ? *std::min_element(s.diameters.begin(), s.diameters.end())
                                                     : s.min;
    consider(0.5 * d, scene.bed.density);
  }
  for (const BodyDef& b : scene.bodies) {
    if (!b.fixed) consider(b.radius, b.density);
  }
  for (const ProjectileDef& p : scene.projectiles) consider(0.5 * p.diameter, p.density);
  return lightest;
}

/// gamma_n = 2 zeta(e) sqrt(k_n / m*) [1/s], zeta(e) the textbook (unclipped) relation, as
/// a LAMMPS user derives it: the dashpot that gives restitution e to a pair of effective
/// mass m* [kg] (0 where there is no such pair).
double lammpsGammaN(double restitution, double kn, double effective_mass) {
  if (!(effective_mass > 0.0)) return 0.0;
  return 2.0 * unclippedDampingRatio(restitution) * std::sqrt(kn / effective_mass);
}

/// contact.damping: lammps on both laws: gamma_n given or from restitution for the lightest
/// pair (two of the lightest bodies; a lightest body and a wall for walls.restitution),
/// gamma_t, the friction cap on the whole normal force, no onset correction. The time step
/// takes each pair's damping ratio from its m* gamma_n (time_step.cpp).
void setLammpsDamping(const SceneDef& scene, WorldConfig& c) {
  const ContactDef& contact = scene.contact;
  const double light = lightestMass(scene);
  c.body_law.gamma_n = contact.gamma_n.value_or(lammpsGammaN(contact.restitution, contact.kn, 0.5 * light));
  c.wall_law.gamma_n = scene.walls.restitution ? lammpsGammaN(*scene.walls.restitution, c.wall_law.kn, light)
                                               : c.body_law.gamma_n;
  for (ContactLaw* law : {&c.body_law, &c.wall_law}) {
    law->lammps = true;
    law->cap = FrictionCap::kTotal;  // LAMMPS's mu |F_n| (the reader refuses friction_cap: elastic)
    law->gamma_t = contact.gamma_t;
    law->onset_correction = false;
    law->zeta = 0.0;  // unused: the dashpot is m* gamma_n
  }
}

/// contact.model: hertz: one material (contact.youngs_modulus, contact.poisson) for every
/// body and wall, the dashpot's alpha for each law's restitution (hertz_model.hpp).
void setHertzLaws(const SceneDef& scene, WorldConfig& c) {
  const ContactDef& contact = scene.contact;
  const double e = contact.youngs_modulus, nu = contact.poisson;
  for (ContactLaw* law : {&c.body_law, &c.wall_law}) {
    law->hertz = true;
    law->hertz_modulus = 4.0 / 3.0 * hertzEffectiveModulus(e, nu, e, nu);
    law->mindlin = 8.0 * mindlinEffectiveShear(e, nu, e, nu);
  }
  c.body_law.alpha = hertzDampingForRestitution(contact.restitution);
  c.wall_law.alpha = hertzDampingForRestitution(scene.walls.restitution.value_or(contact.restitution));
  c.impact_speed = expectedImpactSpeed(scene);
  if (!(c.impact_speed > 0.0)) {
    throw InputError(scene.source_path + ": contact.model: hertz: nothing in the scene moves or can fall, so "
                     "no impact speed sets the contact time; give time.impact_speed [m/s]");
  }
}

}  // namespace

double expectedImpactSpeed(const SceneDef& scene) {
  if (scene.time.impact_speed) return *scene.time.impact_speed;
  std::vector<double> speeds{0.0, 0.0};
  for (const ProjectileDef& p : scene.projectiles) speeds.push_back(std::hypot(p.velocity[0], p.velocity[1]));
  for (const BodyDef& b : scene.bodies) speeds.push_back(std::hypot(b.vx, b.vy));
  std::partial_sort(speeds.begin(), speeds.begin() + 2, speeds.end(), std::greater<>());
  const double head_on = speeds[0] + speeds[1];
  const double fall = scene.domain.present ? scene.domain.height : 0.0;
  const double g = std::hypot(scene.gravity[0], scene.gravity[1]);
  return std::sqrt(head_on * head_on + 2.0 * g * fall);
}

WorldConfig worldConfigFor(const SceneDef& scene) {
  const bool hertz = scene.contact.model == ContactModelKind::kHertz;
  if (hertz && scene.bed.present) {
    // Bed preparation softens and stiffens k_n (bed_preparation.cpp); it has no Hertz form yet.
    throw InputError(scene.source_path + ": contact.model: hertz with a bed: the bed preparation has "
                     "only the linear law; allowed with a bed: contact.model: linear (hertz takes bodies and "
                     "projectiles)");
  }
  WorldConfig c;
  c.thickness = scene.thickness;
  c.gravity = Vec2(scene.gravity[0], scene.gravity[1]);
  const ContactDef& contact = scene.contact;
  c.body_law.kn = contact.kn;
  c.body_law.kt = contact.kt_ratio * contact.kn;
  c.body_law.mu = contact.friction;
  c.body_law.zeta = dampingRatioForRestitution(contact.restitution);
  c.body_law.cap = contact.friction_cap == FrictionCapKind::kTotal ? FrictionCap::kTotal : FrictionCap::kElastic;
  c.body_law.onset_correction = contact.onset_correction;
  c.wall_law = c.body_law;
  const WallsDef& walls = scene.walls;
  c.wall_law.kn = walls.kn.value_or(contact.kn);
  c.wall_law.kt = contact.kt_ratio * c.wall_law.kn;
  c.wall_law.mu = walls.friction.value_or(contact.friction);
  c.wall_law.zeta = dampingRatioForRestitution(walls.restitution.value_or(contact.restitution));
  if (contact.damping == DampingKind::kLammps) setLammpsDamping(scene, c);
  if (scene.domain.present) {
    c.walls.width = scene.domain.width;
    c.walls.height = scene.domain.height;
    c.walls.present = {walls.left, walls.right, walls.bottom, walls.top};
  }
  c.integrator = scene.time.integrator == IntegratorKind::kSymplecticEuler ? Integrator::kSymplecticEuler
                                                             : Integrator::kVelocityVerlet;
  c.dt = scene.time.dt.value_or(0.0);
  c.dt_fraction = scene.time.dt_fraction;
  c.max_overlap = scene.time.max_overlap;
  if (hertz) setHertzLaws(scene, c);
  applyMaterials(scene, c);
  return c;
}

BodySpec bodySpecFor(const BodyDef& b) {
  BodySpec s;
  s.x = b.x;
  s.y = b.y;
  s.vx = b.vx;
  s.vy = b.vy;
  s.omega = b.omega;
  s.radius = b.radius;
  s.density = b.density;
  s.kind = BodyKind::kBody;
  s.rotation = rotationModeFor(b.rotation);
  s.fixed = b.fixed;
  return s;
}

RestCriteria restCriteriaFor(const ProjectileDef& p) {
  return {p.stop_speed, p.stop_hold, p.stop_depth_change, p.stop_depth_window};
}

}  // namespace crater
