// The world: bodies, walls, contact laws, neighbour lists and the step loop. Everything
// else (bed preparation, outputs, renderer, viewer) drives it through this interface and
// reads it through snapshot() and energy(), never by reaching inside.
#pragma once

#include <cstdint>
#include <vector>

#include "core/contact_law.hpp"
#include "core/force_loop.hpp"
#include "core/neighbour_search.hpp"
#include "core/particles.hpp"
#include "core/snapshot.hpp"
#include "core/threaded_pair_forces.hpp"
#include "core/time_step.hpp"
#include "core/vec2.hpp"
#include "core/walls.hpp"
#include "core/world_state.hpp"

namespace crater {

enum class Integrator { kVelocityVerlet, kSymplecticEuler };

struct WorldConfig {
  double thickness = 1.5e-3;          ///< disk thickness [m]
  Vec2 gravity{0.0, -9.81};           ///< [m/s^2]
  ContactLaw body_law;                ///< every body-body pair
  ContactLaw wall_law;                ///< every body-wall pair
  Walls walls;
  Integrator integrator = Integrator::kVelocityVerlet;
  double dt = 0.0;                    ///< [s]; 0 = dt_fraction * smallest contact time
  double dt_fraction = 0.02;          ///< [-]
  double max_overlap = 0.5;           ///< stop when delta exceeds this fraction of min(r_i, r_j)
  /// The fastest approach speed expected [m/s]: the Hertz law's contact time, ~ v^(-1/5),
  /// is taken at it (the linear law's does not depend on the speed).
  double impact_speed = 0.0;
  /// Let start() take a step above the stability limit (the stability study maps what
  /// happens there); otherwise an explicit or automatic dt above it is refused.
  bool allow_unstable_dt = false;
  NeighbourSettings neighbours;
  /// Drag on every mobile body, a -= c v and alpha -= c omega [1/s]. For bed preparation
  /// only (undamped tangential springs would ring for ever); not in the energy balance.
  double background_damping = 0.0;
  /// Workers of the step's team (World::advance). Any number gives the same bits as 1
  /// (threaded_pair_forces.hpp); 1 is the serial case, on the calling thread alone.
  int threads = 1;
};

/// Energy terms [J]. residual = (kinetic + rotational + elastic + gravitational)
///   - (the same at the start) + dissipated_normal + dissipated_friction - external_work,
/// zero up to the integration error.
struct EnergyReport {
  double kinetic = 0.0;
  double rotational = 0.0;
  double elastic = 0.0;
  double gravitational = 0.0;          ///< -sum m g.r over mobile bodies
  double dissipated_normal = 0.0;      ///< dashpot work since the start
  double dissipated_friction = 0.0;    ///< slider work since the start
  double external_work = 0.0;          ///< done on the bodies by fixed or driven ones
  double residual = 0.0;
  double mechanical() const { return kinetic + rotational + elastic + gravitational; }
};

/// What the pass over the bodies finds: the largest v^2 [m^2/s^2] and the largest square of
/// a small body's displacement since the last list build [m^2].
struct PassMaxima {
  double v2 = 0.0, d2 = 0.0;
};

class World {
 public:
  explicit World(const WorldConfig& config);

  /// Adds a body before start(); returns its id.
  std::uint32_t add(const BodySpec& spec);
  /// The step the configuration asks for, its stability limit and the smallest contact time.
  StepChoice timeStep() const;
  /// Fixes dt (InputError if it exceeds the limit), builds the neighbour lists
  /// and evaluates the first forces. Call once, after adding bodies.
  void start();
  /// Advances one step of dt. Throws NumericalFailure on a blow-up.
  void step();
  /// step() without its closing half-kick (velocity Verlet): that kick is done by the
  /// next step's first pass over the bodies, in the same operations, so a run of advance()
  /// calls gives the same bits as one of step() calls with one pass over the bodies a step
  /// fewer. Every read of the whole state (particles(), energy(),
  /// snapshot(), exportState(), stateHash()) does the pending kick first; motion() reads
  /// one body without it. A reference to particles() held across advance() sees half-step
  /// velocities: the run loop, which calls advance(), reads the projectile through motion().
  void advance();

  /// Position, full-step velocity and contact force sum of the body at `index`, as
  /// particles() would give them, without doing a pending half-kick on every body.
  struct Motion {
    double x, y;         ///< [m]
    double vx, vy;       ///< [m/s]
    double omega;        ///< [rad/s]
    double contact_force;  ///< sum of |F_n| [N]
  };
  Motion motion(std::uint32_t index) const;

  /// Adds a body to a started world between steps (a script dropping a second projectile);
  /// returns its id. The step stays as it is: InputError if the body's contacts would need
  /// a shorter one (the stability limit with it is below dt), if it overlaps a body or a
  /// wall, or if a number of the spec is not finite or its radius or density is not > 0.
  /// Its id is the next add() would give. The neighbour lists are built again with it
  /// (contact history kept), and the energy balance's reference takes in its energy. Before
  /// start(), add() does (after the same checks of the spec's numbers).
  std::uint32_t addBody(const BodySpec& spec);
  /// Gives the body with this id the velocity (vx, vy) [m/s] between steps (a script driving
  /// a projectile); InputError for an unknown id or a velocity that is not finite. Does the
  /// pending half-kick first, so the new velocity replaces a full-step one; the next step
  /// kicks from it.
  void setVelocity(std::uint32_t id, double vx, double vy);

  double time() const { return time_; }
  std::int64_t steps() const { return steps_; }
  double dt() const { return dt_; }
  const WorldConfig& config() const { return config_; }
  const Particles& particles() const {
    settle();
    return particles_;
  }
  /// Index of the body with this id (ids never change; indices may).
  std::uint32_t indexOf(std::uint32_t id) const { return index_of_id_[id]; }
  const NeighbourSearch& neighbours() const { return neighbours_; }
  /// Bytes of the pair loops' record windows (scratch, a few rows of bodies).
  std::size_t recordWindowBytes() const { return threaded_pairs_.windowBytes(); }
  /// Bytes of the workers' help buffers (scratch, about 10 bytes a pair at most: a quarter
  /// of each range).
  std::size_t helpBufferBytes() const { return threaded_pairs_.helpBytes(); }
  const ForceStats& lastForces() const { return last_stats_; }
  /// Threads that ran the body-pair loop at the latest force evaluation: the team the
  /// pair-forces stage got (1 for threads = 1 or without OpenMP, fewer than `threads` for a
  /// list of fewer blocks of pairs).
  int pairThreads() const { return pair_threads_; }
  double maxOverlapRatio() const { return max_overlap_seen_; }

  EnergyReport energy() const;
  Snapshot snapshot(bool with_contacts = true) const;
  /// FNV-1a over every body's position, velocity, omega and angle bits, in id order, and
  /// the step count: equal hashes mean bit-identical states.
  std::uint64_t stateHash() const;

  /// Multiplies k_n and k_t of every law by `factor` (dashpots follow as sqrt(factor), an
  /// automatic dt as 1/sqrt(factor)), keeping the tangential forces (xi / factor). For bed
  /// preparation's stiffening ramp.
  void scaleStiffness(double factor);
  void setBackgroundDamping(double per_second) {
    settle();  // the pending half-kick belongs to the old damping
    config_.background_damping = per_second;
  }
  /// The whole state the next step depends on (checkpoints). A World built from the same
  /// configuration and given it by restore() instead of bodies and start() steps on bit
  /// for bit as this one would.
  WorldState exportState() const;
  /// Replaces an unstarted world's bodies by `state` and marks it started. Throws
  /// InputError if the state does not fit this world (sizes that disagree).
  void restore(WorldState state);
  /// Zeroes the accumulated dissipation and external work and takes the present energy as
  /// the reference of the balance (after bed preparation).
  void resetEnergyAccounts();

 private:
  /// The force stages of a step: pair forces and wall forces (addSmallBodyForces), large
  /// bodies, then the statistics. `drifted`: right after kickAndDrift, which leaves every
  /// body's contact sums at zero.
  void computeForces(bool drifted);
  void addSmallBodyForces(bool drifted, ForceStats& stats);
  void addLargeBodyForces(ForceStats& stats);
  /// The forces' statistics, the constraints' external work and the overlap check.
  void finishForceStatistics(const ForceStats& stats);
  void sortSpatially();
  void checkOverlap() const;
  /// The half-kick advance() left pending, if any: logically const (the state it gives is
  /// the one step() would have left), so the const readers call it.
  void settle() const;
  /// v += h a for every body (the closing half-kick).
  void kick(double h);
  /// One pass over the bodies: the pending half-kick (h) if `pending`, then v += h a, with
  /// the dashpot's velocity v + predict a formed before it, then x += dt v, and the contact
  /// sums set to zero for the next forces. Stops if a body would tunnel. Returns the small
  /// bodies' largest displacement since the last list build [m], which the neighbour search
  /// needs next.
  double kickAndDrift(bool pending, double h, double predict);
  /// Stage predict of advance(): kickAndDrift with the integrator's kicks; returns its drift.
  double predict();
  /// kickAndDrift on bodies [begin, end).
  template <bool kPending, bool kSpin>
  PassMaxima kickAndDriftRange(std::size_t begin, std::size_t end, double h, double predict);
  template <bool kSpin>
  void kickRange(std::size_t begin, std::size_t end, double h);
  [[noreturn]] void checkTravel(double h) const;

  WorldConfig config_;
  Particles particles_;
  NeighbourSearch neighbours_;
  std::vector<std::uint32_t> index_of_id_;
  std::vector<std::uint32_t> constrained_;  ///< fixed or driven bodies (external work)
  double dt_ = 0.0;
  double min_radius_ = 0.0;  ///< [m]
  /// Whether any contact can exert a torque (friction on grains or walls). Without it the
  /// torques stay zero and the kick leaves the spins alone (bench/RESULTS.md, "Pay only
  /// for what a scene uses").
  bool torques_ = true;
  double time_ = 0.0;
  std::int64_t steps_ = 0;
  bool started_ = false;
  bool kick_pending_ = false;  ///< advance() left the closing half-kick to do
  /// Whether the latest forces were a step's, at the positions its drift reached (not after
  /// start() or scaleStiffness(), which evaluate them where the bodies stand): the snapshot
  /// rebuilds each contact's drift from it.
  bool forces_after_drift_ = false;
  ForceStats last_stats_;
  int pair_threads_ = 0;
  double max_overlap_seen_ = 0.0;
  double dissipated_normal_ = 0.0, dissipated_friction_ = 0.0, external_work_ = 0.0;
  double last_external_work_ = 0.0;  ///< of the latest step [J]
  double reference_energy_ = 0.0;
  ThreadedPairForces threaded_pairs_;  ///< the pair-forces stage and its team's scratch
  std::vector<PassMaxima> chunk_maxima_;  ///< scratch of the pass over the bodies, a chunk each
  std::vector<WallPairResult> wall_results_;  ///< scratch of the small bodies' wall forces
  /// The large bodies' own: one scratch for both lists would be resized between their
  /// lengths, and the small list's entries written anew, twice a step.
  std::vector<WallPairResult> large_wall_results_;
};

}  // namespace crater
