// SceneDef -> YAML text: the scene as run (a run's scene.yaml), every default filled in, in
// the key order of docs/scene-keys.md. Numbers are written in their shortest exact form, so
// parseScene reads back the same doubles.
#include <yaml-cpp/yaml.h>

#include <string>
#include <string_view>

#include "scene/number_text.hpp"
#include "scene/scene_reader.hpp"

namespace crater {

namespace {

void putNumber(YAML::Emitter& out, std::string_view key, double value) {
  out << YAML::Key << std::string(key) << YAML::Value << formatNumber(value);
}

void putOptional(YAML::Emitter& out, std::string_view key, const std::optional<double>& value) {
  if (value) putNumber(out, key, *value);
}

void putText(YAML::Emitter& out, std::string_view key, const std::string& value) {
  out << YAML::Key << std::string(key) << YAML::Value << value;
}

/// A choice, by its scene-file name.
template <class E>
void putChoice(YAML::Emitter& out, std::string_view key, E value) {
  putText(out, key, std::string(nameOf(value)));
}

void putFlag(YAML::Emitter& out, std::string_view key, bool value) {
  out << YAML::Key << std::string(key) << YAML::Value << value;
}

void putVector(YAML::Emitter& out, std::string_view key, const std::array<double, 2>& v) {
  out << YAML::Key << std::string(key) << YAML::Value << YAML::Flow << YAML::BeginSeq
      << formatNumber(v[0]) << formatNumber(v[1]) << YAML::EndSeq;
}

void putList(YAML::Emitter& out, std::string_view key, const std::vector<double>& values) {
  out << YAML::Key << std::string(key) << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (const double v : values) out << formatNumber(v);
  out << YAML::EndSeq;
}

void beginSection(YAML::Emitter& out, std::string_view key) {
  out << YAML::Key << std::string(key) << YAML::Value << YAML::BeginMap;
}

void writeContact(YAML::Emitter& out, const ContactDef& c) {
  beginSection(out, "contact");
  putChoice(out, "model", c.model);
  // Each model's own keys only: the reader refuses the other model's.
  const bool hertz = c.model == ContactModelKind::kHertz;
  if (!hertz) {
    putNumber(out, "kn", c.kn);
    putNumber(out, "kt_ratio", c.kt_ratio);
  }
  putNumber(out, "restitution", c.restitution);
  putNumber(out, "friction", c.friction);
  putChoice(out, "friction_cap", c.friction_cap);
  putFlag(out, "onset_correction", c.onset_correction);
  if (c.damping == DampingKind::kLammps) {  // written where chosen: restitution scenes read as before
    putChoice(out, "damping", c.damping);
    putOptional(out, "gamma_n", c.gamma_n);
    putNumber(out, "gamma_t", c.gamma_t);
  }
  if (hertz) {
    putNumber(out, "youngs_modulus", c.youngs_modulus);
    putNumber(out, "poisson", c.poisson);
  }
  out << YAML::EndMap;
}

/// materials and contacts, each entry on one line with the keys it gives.
void writeMaterials(YAML::Emitter& out, const std::vector<MaterialDef>& materials,
                    const std::vector<ContactPairDef>& contacts) {
  if (!materials.empty()) {
    out << YAML::Key << "materials" << YAML::Value << YAML::BeginSeq;
    for (const MaterialDef& m : materials) {
      out << YAML::Flow << YAML::BeginMap;
      putText(out, "name", m.name);
      putOptional(out, "density", m.density);
      putOptional(out, "youngs_modulus", m.youngs_modulus);
      putOptional(out, "poisson", m.poisson);
      putOptional(out, "restitution", m.restitution);
      putOptional(out, "friction", m.friction);
      out << YAML::EndMap;
    }
    out << YAML::EndSeq;
  }
  if (contacts.empty()) return;
  out << YAML::Key << "contacts" << YAML::Value << YAML::BeginSeq;
  for (const ContactPairDef& c : contacts) {
    out << YAML::Flow << YAML::BeginMap;
    out << YAML::Key << "pair" << YAML::Value << YAML::Flow << YAML::BeginSeq << c.pair[0] << c.pair[1]
        << YAML::EndSeq;
    putOptional(out, "restitution", c.restitution);
    putOptional(out, "friction", c.friction);
    out << YAML::EndMap;
  }
  out << YAML::EndSeq;
}

void writeDomainAndWalls(YAML::Emitter& out, const DomainDef& d, const WallsDef& w) {
  // Walls are the sides of the box: without a domain there are none to write (and the
  // reader would reject them).
  if (!d.present) return;
  out << YAML::Key << "domain" << YAML::Value << YAML::Flow << YAML::BeginMap;
  putNumber(out, "width", d.width);
  putNumber(out, "height", d.height);
  out << YAML::EndMap;
  beginSection(out, "walls");
  putFlag(out, "left", w.left);
  putFlag(out, "right", w.right);
  putFlag(out, "bottom", w.bottom);
  putFlag(out, "top", w.top);
  putOptional(out, "friction", w.friction);
  putOptional(out, "restitution", w.restitution);
  putOptional(out, "kn", w.kn);
  out << YAML::EndMap;
}

void writeBed(YAML::Emitter& out, const BedDef& b) {
  if (!b.present) return;
  beginSection(out, "bed");
  beginSection(out, "size");
  putChoice(out, "kind", b.size.kind);
  putNumber(out, "diameter", b.size.diameter);
  putNumber(out, "min", b.size.min);
  putNumber(out, "max", b.size.max);
  putNumber(out, "mean", b.size.mean);
  putNumber(out, "sigma", b.size.sigma);
  putList(out, "diameters", b.size.diameters);
  putList(out, "fractions", b.size.fractions);
  out << YAML::EndMap;
  putNumber(out, "density", b.density);
  out << YAML::Key << "count" << YAML::Value << std::to_string(b.count);
  out << YAML::Key << "seed" << YAML::Value << std::to_string(b.seed);
  putChoice(out, "preparation", b.preparation);
  putNumber(out, "settle_energy", b.settle_energy);
  putNumber(out, "settle_max_time", b.settle_max_time);
  putFlag(out, "cache", b.cache);
  if (b.level > 0) putNumber(out, "level", b.level);
  if (!b.file.empty()) {
    putText(out, "file", b.file);
    putText(out, "format", b.format);
    putNumber(out, "overlap_tolerance", b.overlap_tolerance);
    putNumber(out, "relax", b.relax);
  }
  if (!b.material.empty()) putText(out, "material", b.material);
  out << YAML::EndMap;
}

void writeProjectile(YAML::Emitter& out, const ProjectileDef& p) {
  out << YAML::BeginMap;
  putNumber(out, "diameter", p.diameter);
  putNumber(out, "density", p.density);
  putVector(out, "velocity", p.velocity);
  putNumber(out, "omega", p.omega);
  putChoice(out, "rotation", p.rotation);
  putOptional(out, "x", p.x);
  putOptional(out, "y", p.y);
  putNumber(out, "gap", p.gap);
  putNumber(out, "stop_speed", p.stop_speed);
  putNumber(out, "stop_hold", p.stop_hold);
  putNumber(out, "stop_depth_change", p.stop_depth_change);
  putNumber(out, "stop_depth_window", p.stop_depth_window);
  putFlag(out, "end_at_stop", p.end_at_stop);
  if (!p.material.empty()) putText(out, "material", p.material);
  out << YAML::EndMap;
}

void writeProjectiles(YAML::Emitter& out, const std::vector<ProjectileDef>& projectiles) {
  if (projectiles.empty()) return;
  out << YAML::Key << "projectile" << YAML::Value;
  if (projectiles.size() == 1) {
    writeProjectile(out, projectiles.front());
    return;
  }
  out << YAML::BeginSeq;
  for (const ProjectileDef& p : projectiles) writeProjectile(out, p);
  out << YAML::EndSeq;
}

void writeBodies(YAML::Emitter& out, const std::vector<BodyDef>& bodies) {
  if (bodies.empty()) return;
  out << YAML::Key << "bodies" << YAML::Value << YAML::BeginSeq;
  for (const BodyDef& b : bodies) {
    // One line per body, as people write them by hand.
    out << YAML::Flow << YAML::BeginMap;
    putNumber(out, "x", b.x);
    putNumber(out, "y", b.y);
    putNumber(out, "radius", b.radius);
    putNumber(out, "density", b.density);
    putNumber(out, "vx", b.vx);
    putNumber(out, "vy", b.vy);
    putNumber(out, "omega", b.omega);
    putFlag(out, "fixed", b.fixed);
    putChoice(out, "rotation", b.rotation);
    if (!b.material.empty()) putText(out, "material", b.material);
    out << YAML::EndMap;
  }
  out << YAML::EndSeq;
}

void writeTime(YAML::Emitter& out, const TimeDef& t) {
  beginSection(out, "time");
  putNumber(out, "end", t.end);
  if (t.dt) {
    putNumber(out, "dt", *t.dt);
  } else {
    putText(out, "dt", "auto");
  }
  putNumber(out, "dt_fraction", t.dt_fraction);
  putChoice(out, "integrator", t.integrator);
  putNumber(out, "max_overlap", t.max_overlap);
  putOptional(out, "impact_speed", t.impact_speed);
  out << YAML::EndMap;
}

/// colormap, force_chains and camera: the look frames and movie each have.
template <class Def>
void writeLook(YAML::Emitter& out, const Def& def) {
  putText(out, "colormap", def.colormap);
  putText(out, "colour_scale", def.colour_scale);
  putFlag(out, "force_chains", def.force_chains);
  putOptional(out, "fringe_value", def.fringe_value);
  beginSection(out, "camera");
  putText(out, "mode", def.camera.mode);
  if (def.camera.window) {
    const auto& w = *def.camera.window;
    out << YAML::Key << "window" << YAML::Value << YAML::Flow << YAML::BeginSeq
        << formatNumber(w[0]) << formatNumber(w[1]) << formatNumber(w[2]) << formatNumber(w[3])
        << YAML::EndSeq;
  }
  putNumber(out, "width", def.camera.width);
  putNumber(out, "splash", def.camera.splash);
  out << YAML::EndMap;
}

void writeOutput(YAML::Emitter& out, const OutputDef& o) {
  beginSection(out, "output");
  putNumber(out, "interval", o.interval);
  putFlag(out, "states", o.states);
  beginSection(out, "checkpoint");
  putNumber(out, "interval", o.checkpoint.interval);
  putNumber(out, "wall_interval", o.checkpoint.wall_interval);
  out << YAML::EndMap;
  if (o.frames.present) {
    beginSection(out, "frames");
    putNumber(out, "interval", o.frames.interval);
    out << YAML::Key << "width" << YAML::Value << o.frames.width;
    out << YAML::Key << "height" << YAML::Value << o.frames.height;
    putText(out, "colour", o.frames.colour);
    writeLook(out, o.frames);
    out << YAML::EndMap;
  }
  if (o.movie.present) {
    beginSection(out, "movie");
    putNumber(out, "fps", o.movie.fps);
    out << YAML::Key << "width" << YAML::Value << o.movie.width;
    out << YAML::Key << "height" << YAML::Value << o.movie.height;
    putOptional(out, "interval", o.movie.interval);
    putText(out, "colour", o.movie.colour);
    writeLook(out, o.movie);
    out << YAML::EndMap;
  }
  if (!o.sheet.title.empty()) {
    beginSection(out, "sheet");
    putText(out, "title", o.sheet.title);
    out << YAML::EndMap;
  }
  out << YAML::EndMap;
}

}  // namespace

std::string writeScene(const SceneDef& scene) {
  YAML::Emitter out;
  out << YAML::Comment("The scene as run: every default filled in, every --set applied. SI units.");
  out << YAML::BeginMap;
  putText(out, "name", scene.name);
  putNumber(out, "thickness", scene.thickness);
  putVector(out, "gravity", scene.gravity);
  writeContact(out, scene.contact);
  writeMaterials(out, scene.materials, scene.contacts);
  writeDomainAndWalls(out, scene.domain, scene.walls);
  writeBed(out, scene.bed);
  writeProjectiles(out, scene.projectiles);
  writeBodies(out, scene.bodies);
  writeTime(out, scene.time);
  writeOutput(out, scene.output);
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

}  // namespace crater
