// Writers of the three packing formats (packing_file.hpp). Every number has 17 significant
// digits (%.17g), enough for any double to read back to the same bits.
#include <algorithm>
#include <string>

#include "io/number_columns.hpp"
#include "io/packing_file.hpp"

namespace crater {
namespace {

void put(std::string& out, double v) { appendNumber(out, v, kExactDigits); }

/// Numbers separated by `separator`, then a newline.
void putRow(std::string& out, char separator, std::initializer_list<double> values) {
  appendRow(out, separator, values, kExactDigits);
}

const char* kindText(BodyKind kind) {
  switch (kind) {
    case BodyKind::kGrain: return "grain";
    case BodyKind::kProjectile: return "projectile";
    default: return "body";
  }
}

/// LAMMPS atom ids start at 1 (0 is refused by read_data): Crater's id k is written k + 1.
std::string lammpsId(const PackedBody& p) { return std::to_string(p.id + 1); }

/// LAMMPS atom type: 1 grain, 2 projectile, 3 body.
int lammpsType(BodyKind kind) { return static_cast<int>(kind) + 1; }

/// The box LAMMPS gets: the scene's box, grown where a disk reaches out of it (LAMMPS drops
/// atoms outside a fixed boundary), and z in [-r_max, r_max] so that every sphere fits.
struct Bounds {
  double x0, x1, y0, y1, z;
};

Bounds boundsOf(const std::vector<PackedBody>& bodies, const PackingFrame& frame) {
  Bounds b{0.0, frame.width, 0.0, frame.height, 0.0};
  const bool given = frame.width > 0 && frame.height > 0;
  bool first = !given;
  for (const PackedBody& p : bodies) {
    if (first) {
      b = {p.x - p.radius, p.x + p.radius, p.y - p.radius, p.y + p.radius, p.radius};
      first = false;
    }
    b.x0 = std::min(b.x0, p.x - p.radius);
    b.x1 = std::max(b.x1, p.x + p.radius);
    b.y0 = std::min(b.y0, p.y - p.radius);
    b.y1 = std::max(b.y1, p.y + p.radius);
    b.z = std::max(b.z, p.radius);
  }
  if (b.z == 0) b.z = 0.5;
  return b;
}

std::string csvText(const std::vector<PackedBody>& bodies) {
  std::string out = "id,kind,x,y,vx,vy,omega,radius\n";
  for (const PackedBody& p : bodies) {
    out += std::to_string(p.id) + ',' + kindText(p.kind) + ',';
    putRow(out, ',', {p.x, p.y, p.vx, p.vy, p.omega, p.radius});
  }
  return out;
}

// LAMMPS's atom_style sphere takes a density and gives a sphere the mass
// rho_s (4/3) pi r^3; Crater's disk has m = rho pi r^2 t. The density written,
// rho_s = 3 rho t / (4 r), gives each atom Crater's mass.
std::string dataText(const std::vector<PackedBody>& bodies, const PackingFrame& frame) {
  const Bounds b = boundsOf(bodies, frame);
  std::string out = "LAMMPS data file written by crater export (t = ";
  put(out, frame.time);
  out += " s; atom_style sphere, SI units; types 1 grain, 2 projectile, 3 body)\n\n";
  out += std::to_string(bodies.size()) + " atoms\n3 atom types\n\n";
  putRow(out, ' ', {b.x0, b.x1});
  out.insert(out.size() - 1, " xlo xhi");
  putRow(out, ' ', {b.y0, b.y1});
  out.insert(out.size() - 1, " ylo yhi");
  putRow(out, ' ', {-b.z, b.z});
  out.insert(out.size() - 1, " zlo zhi");
  out += "\nAtoms # sphere\n\n";
  for (const PackedBody& p : bodies) {
    out += lammpsId(p) + ' ' + std::to_string(lammpsType(p.kind)) + ' ';
    const double density = p.density > 0 ? p.density : frame.density;
    putRow(out, ' ', {2.0 * p.radius, 0.75 * density * frame.thickness / p.radius, p.x, p.y, 0.0});
  }
  out += "\nVelocities\n\n";
  for (const PackedBody& p : bodies) {
    out += lammpsId(p) + ' ';
    putRow(out, ' ', {p.vx, p.vy, 0.0, 0.0, 0.0, p.omega});
  }
  return out;
}

std::string dumpText(const std::vector<PackedBody>& bodies, const PackingFrame& frame) {
  const Bounds b = boundsOf(bodies, frame);
  std::string out = "ITEM: TIMESTEP\n" + std::to_string(frame.step) + "\nITEM: NUMBER OF ATOMS\n" +
                    std::to_string(bodies.size()) + "\nITEM: BOX BOUNDS ff ff ff\n";
  putRow(out, ' ', {b.x0, b.x1});
  putRow(out, ' ', {b.y0, b.y1});
  putRow(out, ' ', {-b.z, b.z});
  out += "ITEM: ATOMS id type x y z radius vx vy omegaz\n";
  for (const PackedBody& p : bodies) {
    out += lammpsId(p) + ' ' + std::to_string(lammpsType(p.kind)) + ' ';
    putRow(out, ' ', {p.x, p.y, 0.0, p.radius, p.vx, p.vy, p.omega});
  }
  return out;
}

}  // namespace

std::string formatPacking(const std::vector<PackedBody>& bodies, PackingFormat format,
                          const PackingFrame& frame) {
  switch (format) {
    case PackingFormat::kCsv: return csvText(bodies);
    case PackingFormat::kLammpsData: return dataText(bodies, frame);
    default: return dumpText(bodies, frame);
  }
}

}  // namespace crater
