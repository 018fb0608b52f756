// Scene definitions: plain structs with their defaults, filled by the YAML reader
// (scene_reader.hpp) and written back, every default filled in, as a run's scene.yaml.
// Every field is SI; the key path in a scene file is given beside each field.
// Each struct compares field by field (==), so a round trip through the writer is testable.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "scene/scene_choices.hpp"

namespace crater {

/// contact: the law of every pair (grain-grain, projectile-grain, body-body).
struct ContactDef {
  double kn = 2.5e6;              ///< contact.kn: normal stiffness k_n [N/m]
  double kt_ratio = 2.0 / 7.0;    ///< contact.kt_ratio: k_t / k_n [-]
  double restitution = 0.5;       ///< contact.restitution: e in (0, 1] [-]
  double friction = 0.5;          ///< contact.friction: Coulomb mu >= 0 [-]
  /// contact.friction_cap: elastic caps |F_t| by mu*k_n*delta (seed eq. 3),
  /// total by mu times the whole (damped, clipped) normal force, as LAMMPS does.
  FrictionCapKind friction_cap = FrictionCapKind::kElastic;
  /// contact.onset_correction: scale the dashpot on a contact's first step by the part of
  /// the step spent in contact, so restitution does not depend on where onset falls.
  bool onset_correction = true;
  /// contact.damping: restitution (the dashpot of e, clipped model, never attractive) or
  /// lammps (gran/hooke/history's F_n = k_n delta + m* gamma_n v_n, unclipped, with its step
  /// semantics: the dashpot sees the half-step velocity, no onset correction).
  DampingKind damping = DampingKind::kRestitution;
  /// contact.gamma_n [1/s], lammps damping only; absent: from restitution by the unclipped
  /// zeta(e) for a pair of the scene's lightest bodies.
  std::optional<double> gamma_n;
  double gamma_t = 0.0;           ///< contact.gamma_t [1/s], lammps damping only
  /// contact.youngs_modulus: E of every body (and wall), hertz only [Pa]; default glass
  double youngs_modulus = 6.3e10;
  double poisson = 0.24;          ///< contact.poisson: nu in (-1, 0.5], hertz only [-]
  /// contact.model: linear (kn, kt_ratio) or hertz (youngs_modulus, poisson: the sphere law
  /// F_n = (4/3) E* sqrt(R*) delta^(3/2) on the disks, Mindlin k_t = 8 G* sqrt(R* delta))
  ContactModelKind model = ContactModelKind::kLinear;

  bool operator==(const ContactDef&) const = default;
};

/// materials[i]: a named material; each key it gives overrides contact's (and the body's
/// density) for the bodies that name it (bed.material, projectile.material,
/// bodies[i].material). Pairs of materials take their restitution and friction from a
/// `contacts:` entry, else from the mixing rules of docs/interop.md ("Materials").
struct MaterialDef {
  std::string name;                      ///< materials[i].name: what bodies and pairs call it
  std::optional<double> density;         ///< materials[i].density [kg/m^3]
  std::optional<double> youngs_modulus;  ///< materials[i].youngs_modulus E [Pa], hertz only
  std::optional<double> poisson;         ///< materials[i].poisson nu, hertz only [-]
  std::optional<double> restitution;     ///< materials[i].restitution e of a like pair [-]
  std::optional<double> friction;        ///< materials[i].friction mu of a like pair [-]

  bool operator==(const MaterialDef&) const = default;
};

/// contacts[i]: one pair of materials' own restitution and friction, instead of the mixing rules.
struct ContactPairDef {
  std::array<std::string, 2> pair;       ///< contacts[i].pair: [material, material]
  std::optional<double> restitution;     ///< contacts[i].restitution [-]
  std::optional<double> friction;        ///< contacts[i].friction [-]

  bool operator==(const ContactPairDef&) const = default;
};

/// domain: the box [0, width] x [0, height]; absent means free space (no walls allowed).
struct DomainDef {
  bool present = false;
  double width = 0.24;   ///< domain.width [m]
  double height = 0.5;   ///< domain.height [m]

  bool operator==(const DomainDef&) const = default;
};

/// walls: flat walls of the box.
struct WallsDef {
  bool left = true;      ///< walls.left
  bool right = true;     ///< walls.right
  bool bottom = true;    ///< walls.bottom
  bool top = false;      ///< walls.top
  std::optional<double> friction;     ///< walls.friction [-], default contact.friction
  std::optional<double> restitution;  ///< walls.restitution [-], default contact.restitution
  std::optional<double> kn;           ///< walls.kn [N/m], default contact.kn

  bool operator==(const WallsDef&) const = default;
};

/// bed.size: the grain size distribution (diameters).
struct SizeDistributionDef {
  /// bed.size.kind: mono, uniform, discrete or normal (truncated normal)
  SizeKind kind = SizeKind::kMono;
  double diameter = 1.5e-3;          ///< bed.size.diameter [m] (mono)
  double min = 1.0e-3;               ///< bed.size.min [m] (uniform, normal truncation)
  double max = 2.0e-3;               ///< bed.size.max [m] (uniform, normal truncation)
  double mean = 1.5e-3;              ///< bed.size.mean [m] (normal)
  double sigma = 0.2e-3;             ///< bed.size.sigma [m] (normal)
  std::vector<double> diameters;     ///< bed.size.diameters [m] (discrete)
  std::vector<double> fractions;     ///< bed.size.fractions [-] number fractions (discrete)

  bool operator==(const SizeDistributionDef&) const = default;
};

/// bed: grains deposited under gravity and settled; absent means no bed.
struct BedDef {
  bool present = false;
  SizeDistributionDef size;
  double density = 2500.0;           ///< bed.density [kg/m^3]
  std::int64_t count = 16000;        ///< bed.count: number of grains
  std::uint64_t seed = 1;            ///< bed.seed: makes the bed reproducible
  /// bed.preparation: ballistic = sequential deposition, each grain rolling down to a
  /// stable two-point rest (Visscher-Bolsterli), then DEM settling under gravity.
  PreparationKind preparation = PreparationKind::kBallistic;
  /// bed.settle_energy: settling ends when the mean kinetic energy per grain falls below
  /// settle_energy * m g d (m, d of a mean grain) [-]
  double settle_energy = 1.0e-6;
  double settle_max_time = 0.3;      ///< bed.settle_max_time: upper bound on each settling stage [s]
  bool cache = true;                 ///< bed.cache: reuse a prepared bed with the same parameters
  /// bed.level: height above the floor [m] at which a deposited bed is scraped flat (grains
  /// whose centre lies above it removed, the rest settled again); 0: not levelled.
  double level = 0.0;
  /// bed.file: a given packing instead of a deposited one; relative to the scene file's
  /// folder in the scene, absolute once read. Empty: deposit. A given bed is never cached.
  std::string file;
  std::string format = "csv";        ///< bed.format: csv | lammps-data | lammps-dump
  /// bed.overlap_tolerance: the deepest overlap a given packing may hold, as a fraction of
  /// its smallest radius [-] (a settled packing's overlaps are ~1e-6 of a radius)
  double overlap_tolerance = 1.0e-3;
  double relax = 0.0;                ///< bed.relax: settling of a given packing under gravity [s]
  std::string material;              ///< bed.material: a materials[i].name; empty: contact's

  bool operator==(const BedDef&) const = default;
};

/// projectile: one disk shot into the bed (or placed freely with bodies-only scenes).
struct ProjectileDef {
  double diameter = 12.0e-3;                ///< projectile.diameter [m]
  double density = 7800.0;                  ///< projectile.density [kg/m^3]
  std::array<double, 2> velocity{0.0, -35.0};  ///< projectile.velocity [m/s]
  double omega = 0.0;                       ///< projectile.omega [rad/s], counter-clockwise
  /// projectile.rotation: free, locked (never rotates) or driven (omega held)
  RotationKind rotation = RotationKind::kFree;
  std::optional<double> x;                  ///< projectile.x [m]: default the middle of the box
  std::optional<double> y;                  ///< projectile.y [m]: default just above the surface
  /// projectile.gap: height of its lowest point above the free surface when y is not set [m]
  double gap = 0.5e-3;
  double stop_speed = 0.05;   ///< projectile.stop_speed: at rest below this speed [m/s]
  double stop_hold = 2.0e-3;  ///< projectile.stop_hold: for this long [s]
  /// projectile.stop_depth_change: or at rest while the depth stays within this fraction of
  /// the diameter of its value at a window's start [-]; 0 = no depth criterion
  double stop_depth_change = 0.0;
  double stop_depth_window = 5.0e-3;  ///< projectile.stop_depth_window: for this long [s]
  bool end_at_stop = true;    ///< projectile.end_at_stop: end the run at the stop time
  std::string material;       ///< projectile.material: a materials[i].name; empty: contact's

  bool operator==(const ProjectileDef&) const = default;
};

/// bodies[i]: an explicit disk, so a test can set up any collision by hand.
struct BodyDef {
  double x = 0.0, y = 0.0;     ///< bodies[i].x, .y [m]
  double radius = 1.0e-3;      ///< bodies[i].radius [m]
  double density = 2500.0;     ///< bodies[i].density [kg/m^3]
  double vx = 0.0, vy = 0.0;   ///< bodies[i].vx, .vy [m/s]
  double omega = 0.0;          ///< bodies[i].omega [rad/s]
  bool fixed = false;          ///< bodies[i].fixed: moves at its given velocity, feels nothing
  RotationKind rotation = RotationKind::kFree;  ///< bodies[i].rotation: free | locked | driven
  std::string material;        ///< bodies[i].material: a materials[i].name; empty: contact's

  bool operator==(const BodyDef&) const = default;
};

/// time: the run's length, step and integrator.
struct TimeDef {
  double end = 0.02;                   ///< time.end [s]
  std::optional<double> dt;            ///< time.dt [s]; absent ("auto") = dt_fraction * t_c
  double dt_fraction = 0.02;           ///< time.dt_fraction [-]
  IntegratorKind integrator = IntegratorKind::kVelocityVerlet;  ///< time.integrator: or symplectic_euler
  /// time.max_overlap: a run stops (exit 3) when an overlap exceeds this fraction of the
  /// smaller radius of the pair [-]
  double max_overlap = 0.5;
  /// time.impact_speed: the fastest approach speed a contact is expected to see, which sets
  /// a Hertz contact's t_c ~ v^(-1/5) [m/s], hertz only; absent: the projectiles' fastest
  /// speed, twice the bodies' fastest, or the free fall across the domain, whichever is largest
  std::optional<double> impact_speed;

  bool operator==(const TimeDef&) const = default;
};

/// output.frames.camera, output.movie.camera: which part of the world a picture shows.
struct CameraDef {
  /// camera.mode: "auto" (the bed, the splash room above it and the projectile's start, from
  /// the run's first state, fixed for the run), "domain" (the whole box, or every body in free
  /// space), "window" (the rectangle camera.window) or "follow" (a view camera.width wide
  /// centred on the projectile)
  std::string mode = "auto";
  /// camera.window: [x0, y0, x1, y1] [m], x0 < x1 and y0 < y1; required by mode window
  std::optional<std::array<double, 4>> window;
  double width = 0.05;                 ///< camera.width: width of the followed view [m]
  /// camera.splash: room above the bed's top for the splash, fraction of the bed's depth [-]
  double splash = 1.0;

  bool operator==(const CameraDef&) const = default;
};

/// output.frames: PNG snapshots (drawn by the renderer).
struct FramesDef {
  bool present = false;
  double interval = 2.0e-3;            ///< output.frames.interval [s]
  int width = 1920;                    ///< output.frames.width [px]
  int height = 1080;                   ///< output.frames.height [px]
  std::string colour = "force";        ///< output.frames.colour: force | speed | size | photoelastic | order
  /// output.frames.colormap: viridis | inferno | magma | cividis | grey | auto (grey for
  /// colour photoelastic, viridis for the others)
  std::string colormap = "auto";
  /// output.frames.colour_scale: linear | log (a log range spans three decades below its top)
  std::string colour_scale = "linear";
  bool force_chains = false;           ///< output.frames.force_chains: draw contact segments
  /// output.frames.fringe_value: photoelastic fringe value f_sigma [N/m]; absent: from each
  /// state (one fringe at the centre of a disk loaded by its 95th percentile contact force)
  std::optional<double> fringe_value;
  CameraDef camera;                    ///< output.frames.camera

  bool operator==(const FramesDef&) const = default;
};

/// output.movie: an H.264 MP4 encoded while the run goes.
struct MovieDef {
  bool present = false;
  double fps = 30.0;                   ///< output.movie.fps [1/s]
  int width = 1920;                    ///< output.movie.width [px]
  int height = 1080;                   ///< output.movie.height [px]
  /// output.movie.interval: simulated time between movie frames [s]; default frames.interval
  std::optional<double> interval;
  std::string colour = "force";        ///< output.movie.colour
  std::string colormap = "auto";       ///< output.movie.colormap
  std::string colour_scale = "linear";  ///< output.movie.colour_scale
  bool force_chains = false;           ///< output.movie.force_chains
  std::optional<double> fringe_value;  ///< output.movie.fringe_value [N/m]
  CameraDef camera;                    ///< output.movie.camera

  bool operator==(const MovieDef&) const = default;
};

/// output.checkpoint: when the run writes RUN_DIR/checkpoint.bin (also at the start and on
/// SIGINT/SIGTERM), for `crater run --resume`.
struct CheckpointDef {
  double interval = 0.0;               ///< output.checkpoint.interval: simulated time [s]; 0 = none
  double wall_interval = 300.0;        ///< output.checkpoint.wall_interval: wall time [s]; 0 = none

  bool operator==(const CheckpointDef&) const = default;
};

/// output.sheet: the figure sheet `crater render --sheet` makes.
struct SheetDef {
  std::string title;                   ///< output.sheet.title: text above the panels; empty: none

  bool operator==(const SheetDef&) const = default;
};

struct OutputDef {
  double interval = 1.0e-4;            ///< output.interval: trajectory, energy, states [s]
  bool states = true;                  ///< output.states: write states/ for render and view
  CheckpointDef checkpoint;
  FramesDef frames;
  MovieDef movie;
  SheetDef sheet;

  bool operator==(const OutputDef&) const = default;
};

struct SceneDef {
  std::string name = "scene";          ///< name: also the default run folder runs/<name>
  double thickness = 1.5e-3;           ///< thickness: 2D disk thickness [m]
  std::array<double, 2> gravity{0.0, -9.81};  ///< gravity [m/s^2]
  ContactDef contact;
  std::vector<MaterialDef> materials;      ///< materials: empty = every body is contact's
  std::vector<ContactPairDef> contacts;    ///< contacts: pair entries
  DomainDef domain;
  WallsDef walls;
  BedDef bed;
  std::vector<ProjectileDef> projectiles;  ///< projectile: a map, or a list of maps
  std::vector<BodyDef> bodies;
  TimeDef time;
  OutputDef output;
  std::string source_path;             ///< the file it was read from (not a key)

  bool operator==(const SceneDef&) const = default;
};

}  // namespace crater
