// crater check SCENE.yaml [--set KEY=VALUE]...: validates a scene and prints what it
// implies, before any time is spent on it.
#include <algorithm>
#include <cstdio>
#include <numbers>
#include <optional>
#include <string>

#include "app/command_line.hpp"
#include "app/commands.hpp"
#include "core/errors.hpp"
#include "core/hertz_model.hpp"
#include "run/scene_check.hpp"
#include "run/world_setup.hpp"
#include "scene/scene_reader.hpp"

namespace crater {
namespace {

// The bed's structure (checkBedStructure says when it is known).
void printBedStructure(const SceneDef& scene, bool prepare) {
  const std::optional<CheckedBedStructure> bed = checkBedStructure(scene, prepare);
  const bool given = !scene.bed.file.empty();
  if (!bed) {
    std::puts(given ? "  bed structure: the given bed is not relaxed yet (crater check --bed relaxes it)"
                    : "  bed structure: the bed is not prepared yet (crater check --bed prepares it)");
    return;
  }
  const BedStructure& s = bed->structure;
  std::printf("  bed structure (%s bed; bulk %lld grains, %.0f mean diameters from walls, floor and surface):\n",
              bed->given ? "given" : bed->from_cache ? "cached" : "prepared", static_cast<long long>(s.bulk_grains), kBulkMargin);
  std::printf("    packing fraction %.4f, coordination Z = %.3f (rattlers %.1f %% excluded)\n",
              s.packing_fraction, s.coordination, 100.0 * s.rattler_fraction);
  std::printf("    |psi6| = %.3f, crystalline fraction %.1f %% (%s), surface roughness %.3g mm\n", s.psi6,
              100.0 * s.crystalline_fraction, s.neighbour_rule.c_str(), 1e3 * s.surface_roughness);
  std::printf("    surface: median height %.5g m, lowest column top %.5g m (a bed.level at or below it "
              "levels the surface)\n",
              bed->surface_height, bed->lowest_column_top);
}

/// The Hertz law's constants, and its lightest pair's undamped collision at the impact speed
/// (a Hertz scene has no bed: the lightest of its free bodies and projectiles).
void printHertz(const SceneDef& scene) {
  const ContactDef& c = scene.contact;
  const WorldConfig config = worldConfigFor(scene);
  const double e_star = hertzEffectiveModulus(c.youngs_modulus, c.poisson, c.youngs_modulus, c.poisson);
  const double g_star = mindlinEffectiveShear(c.youngs_modulus, c.poisson, c.youngs_modulus, c.poisson);
  std::printf("  Hertz law (sphere law on disks; the force does not scale with thickness): E* = %.5g Pa, "
              "G* = %.5g Pa, Mindlin k_t/k_n = %.4f%s\n",
              e_star, g_star, mindlinStiffnessRatio(e_star, g_star),
              scene.materials.empty() ? "" : " (contact's own: walls, bodies naming no material)");
  if (!config.body_law.materials) {  // with materials: the pairs' table
    std::printf("  restitution e = %.4g -> Tsuji alpha %.5g (clipped collision; damping ratio %.4g)\n",
                c.restitution, config.body_law.alpha, hertzDampingRatio(config.body_law.alpha));
  }
  std::printf("  impact speed v = %.5g m/s (%s)\n", config.impact_speed,
              scene.time.impact_speed ? "time.impact_speed" : "the scene's fastest start speeds and fall");
  double m = 0.0, r = 0.0;
  auto consider = [&](double radius, double density) {
    const double mass = density * std::numbers::pi * radius * radius * scene.thickness;
    if (m == 0.0 || mass < m) {
      m = mass;
      r = radius;
    }
  };
  for (const BodyDef& b : scene.bodies) {
    if (!b.fixed) consider(b.radius, b.density);
  }
  for (const ProjectileDef& p : scene.projectiles) consider(0.5 * p.diameter, p.density);
  if (m > 0.0) {
    const double v = config.impact_speed;
    const double delta_max = hertzMaxOverlap(0.5 * m, 0.5 * r, e_star, v);
    std::printf("  lightest pair head on at v: undamped Hertz t_c = %.5g s, delta_max = %.4g m (%.3g of r)\n",
                hertzContactTime(0.5 * m, 0.5 * r, e_star, v), delta_max, delta_max / r);
  }
}

/// One line a group of alike bodies; beyond kGroupLines groups (a scene of many different
/// bodies), one line a kind and material with the range of radii and masses.
constexpr std::size_t kGroupLines = 12;

void printBodyGroups(const std::vector<CheckedBodyGroup>& groups) {
  auto named = [](const CheckedBodyGroup& g, std::string label) {
    return g.material.empty() ? label : label + " [" + g.material + "]";
  };
  if (groups.size() <= kGroupLines) {
    for (const CheckedBodyGroup& group : groups) {
      const std::string label = group.label == "lightest grain" || group.count == 1
                                    ? group.label
                                    : std::to_string(group.count) + " x " + group.label;
      std::printf("  %-14s r = %.4g m, m = %.4g kg, I = %.4g kg m^2\n", named(group, label).c_str(), group.radius,
                  group.mass, group.inertia);
    }
    return;
  }
  struct Summary {
    std::string label, material;
    std::int64_t count = 0;
    std::size_t groups = 0;
    double r_min = 0, r_max = 0, m_min = 0, m_max = 0;
  };
  std::vector<Summary> kinds;
  for (const CheckedBodyGroup& g : groups) {
    auto it = std::find_if(kinds.begin(), kinds.end(),
                           [&](const Summary& k) { return k.label == g.label && k.material == g.material; });
    if (it == kinds.end()) {
      kinds.push_back({g.label, g.material, 0, 0, g.radius, g.radius, g.mass, g.mass});
      it = kinds.end() - 1;
    }
    it->count += g.count;
    ++it->groups;
    it->r_min = std::min(it->r_min, g.radius);
    it->r_max = std::max(it->r_max, g.radius);
    it->m_min = std::min(it->m_min, g.mass);
    it->m_max = std::max(it->m_max, g.mass);
  }
  for (const Summary& k : kinds) {
    const std::string label = k.material.empty() ? k.label : k.label + " [" + k.material + "]";
    std::printf("  %lld x %s in %zu sizes: r = %.4g to %.4g m, m = %.4g to %.4g kg\n",
                static_cast<long long>(k.count), label.c_str(), k.groups, k.r_min, k.r_max, k.m_min, k.m_max);
  }
}

/// The constants of every pair of the materials the bodies use, and where each came from.
void printMaterialPairs(const SceneCheck& check, bool hertz) {
  std::printf("  material pairs (a contacts: entry, else mean e and smaller mu; walls keep walls.*):\n");
  std::printf("    %-24s %-16s %-16s %s\n", "pair", "restitution", "friction",
              check.lammps_damping ? "" : hertz ? "Tsuji alpha, E* [Pa]" : "damping ratio");
  for (const CheckedMaterialPair& p : check.material_pairs) {
    char e[32], mu[32];
    const char* rule = p.a == p.b ? "own" : "mixed";  // a like pair's mixing rule gives the material's own
    std::snprintf(e, sizeof e, "%.4g (%s)", p.restitution, p.restitution_from_entry ? "entry" : rule);
    std::snprintf(mu, sizeof mu, "%.4g (%s)", p.friction, p.friction_from_entry ? "entry" : rule);
    const std::string pair = p.a + " - " + p.b;
    if (check.lammps_damping) {
      std::printf("    %-24s %-16s %-16s\n", pair.c_str(), "gamma_n", mu);
    } else if (hertz) {
      std::printf("    %-24s %-16s %-16s %.5g, %.5g\n", pair.c_str(), e, mu, p.damping, p.effective_modulus);
    } else {
      std::printf("    %-24s %-16s %-16s %.5g\n", pair.c_str(), e, mu, p.damping);
    }
  }
}

}  // namespace

int checkCommand(int argc, char** argv) {
  const CommandLine line = parseCommandLine(argc, argv, 2, {}, {"--help", "--bed"});
  if (line.has("--help")) {
    std::puts("crater check SCENE.yaml [--set KEY=VALUE]... [--bed]\n\nValidates the scene (exit 2 with the "
              "reason if it is bad) and prints the derived quantities: masses, contact time,\n"
              "time step and its stability limit, restitution and damping, estimated steps and run time,\n"
              "and the bed's structure (packing fraction, coordination, rattlers, psi6, crystalline\n"
              "fraction, surface roughness) when the prepared bed is in the cache.\n"
              "  --bed   prepare the bed (or take it from the cache) to print its structure");
    return 0;
  }
  if (line.positional.size() != 1) throw InputError("crater check takes one scene file");
  const SceneDef scene = readScene(line.positional[0], line.sets);
  const SceneCheck check = checkSceneFigures(scene);
  std::printf("scene %s (%s): valid\n", check.name.c_str(), check.source_path.c_str());
  std::printf("  bodies: %lld\n", static_cast<long long>(check.bodies));
  if (check.given_bed) {
    std::printf("  bed: %lld grains from %s, r = %.4g to %.4g m\n",
                static_cast<long long>(check.given_bed->grains), check.given_bed->file.c_str(),
                check.given_bed->r_min, check.given_bed->r_max);
  }
  printBodyGroups(check.groups);
  const bool hertz = scene.contact.model == ContactModelKind::kHertz;
  if (!check.material_pairs.empty()) printMaterialPairs(check, hertz);
  if (hertz) {
    printHertz(scene);
  } else if (check.lammps_damping) {
    std::printf("  damping: lammps, gamma_n = %.6g 1/s (walls %.6g 1/s), gamma_t = %.6g 1/s, F_n "
                "unclipped, no onset correction\n",
                check.gamma_n, check.wall_gamma_n, check.gamma_t);
  } else if (check.material_pairs.empty()) {
    std::printf("  restitution e = %.4g -> damping ratio %.5g (clipped model; the textbook "
                "formula would give %.5g and a measured e of %.4g)\n",
                check.restitution, check.damping_ratio, check.textbook_damping_ratio,
                check.textbook_restitution);
  }
  const StepChoice& step = check.step;
  std::printf("  contact time t_c = %.5g s (shortest pair, clipped model%s)\n", step.contact_time,
              hertz ? ", at the impact speed" : "");
  std::printf("  time step dt = %.5g s (%s), stability limit %.5g s (%s)\n", step.dt,
              check.dt_given ? "given" : "dt_fraction * t_c", step.limit, step.limiting_pair.c_str());
  if (step.dt > step.limit) {
    throw InputError("time.dt = " + std::to_string(step.dt) + " s is above the stability limit " +
                     std::to_string(step.limit) + " s");
  }
  std::printf("  end time %.4g s: %.4g steps; at %.1e particle-steps/s, about %.3g s of run time\n",
              check.end_time, check.steps, check.nominal_rate, check.run_time_estimate);
  if (scene.bed.present) printBedStructure(scene, line.has("--bed"));
  return 0;
}

}  // namespace crater
