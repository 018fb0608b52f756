// Packings in and out: a set of disks (id, kind, centre, velocity, spin, radius) as the text
// formats other codes read and write. Three formats:
//   csv          the header of final_state.csv, id,kind,x,y,vx,vy,omega,radius (columns in
//                any order; only x, y and radius required)
//   lammps-data  a read_data file with atom_style sphere: Atoms (id type diameter density
//                x y z) and optional Velocities (id vx vy vz wx wy wz)
//   lammps-dump  one frame of a dump custom file: ITEM: TIMESTEP / NUMBER OF ATOMS /
//                BOX BOUNDS / ATOMS with named columns (id, x, y, radius or diameter, vx,
//                vy, omegaz ...); the last frame where there are several
// Crater is 2D: z must be the same for every disk (it is ignored), vz, wx and wy must be 0.
// Numbers are written with 17 significant digits, so a double reads back bit for bit.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "core/snapshot.hpp"

namespace crater {

enum class PackingFormat { kCsv, kLammpsData, kLammpsDump };

/// One disk of a packing, SI units.
struct PackedBody {
  std::int64_t id = 0;
  BodyKind kind = BodyKind::kGrain;
  double x = 0, y = 0;           ///< centre [m]
  double vx = 0, vy = 0;         ///< velocity [m/s]
  double omega = 0;              ///< angular velocity [rad/s], counter-clockwise
  double radius = 0;             ///< [m]
  double density = 0;            ///< [kg/m^3] as written (lammps-data); 0: PackingFrame::density
  int line = 0;                  ///< the line of the file it was read from (1-based; 0: none)

  bool sameBody(const PackedBody& o) const {
    return id == o.id && kind == o.kind && x == o.x && y == o.y && vx == o.vx && vy == o.vy &&
           omega == o.omega && radius == o.radius;
  }
};

/// What a written file says besides the disks: the box and the mass convention.
struct PackingFrame {
  double width = 0, height = 0;  ///< box [0, width] x [0, height] [m]; 0: the disks' extent
  double thickness = 1.5e-3;     ///< disk thickness [m]: mass = density pi r^2 thickness
  double density = 2500;         ///< density of bodies that give none [kg/m^3]
  double time = 0;               ///< simulated time of the state [s]
  std::int64_t step = 0;         ///< step count written as the dump's TIMESTEP
};

/// "csv", "lammps-data", "lammps-dump"; throws InputError naming the allowed ones.
PackingFormat packingFormatNamed(const std::string& name);

/// Reads a packing from `text`; `name` prefixes every message ("beds/a.csv:12: ..."). Throws
/// InputError for a missing column, a row that does not parse, NaN or infinite numbers, a
/// radius <= 0, duplicate ids, a z that differs between disks, or nonzero vz, wx, wy.
std::vector<PackedBody> parsePacking(const std::string& text, PackingFormat format,
                                     const std::string& name);
/// Reads the file at `path` (InputError when it cannot be read).
std::vector<PackedBody> readPacking(const std::filesystem::path& path, PackingFormat format);

/// The text of `bodies` in `format`.
std::string formatPacking(const std::vector<PackedBody>& bodies, PackingFormat format,
                          const PackingFrame& frame);

}  // namespace crater
