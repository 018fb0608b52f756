#include "run/run_outputs.hpp"

#include <string>

#include "io/number_columns.hpp"
#include "io/state_store.hpp"

namespace crater {

const char* kindName(BodyKind kind) {
  switch (kind) {
    case BodyKind::kGrain: return "grain";
    case BodyKind::kProjectile: return "projectile";
    default: return "body";
  }
}

RunOutputs::RunOutputs(const std::filesystem::path& run_dir,
                       std::optional<std::uint32_t> projectile_id, bool store_states,
                       const std::optional<RunOutputsState>& resume_from)
    : dir_(run_dir), projectile_(projectile_id), store_states_(store_states) {
  if (resume_from) {
    if (projectile_) {
      trajectory_ = std::make_unique<StreamedFile>(dir_ / "trajectory.csv", resume_from->trajectory_bytes);
    }
    energy_ = std::make_unique<StreamedFile>(dir_ / "energy.csv", resume_from->energy_bytes);
    states_ = resume_from->states;
    return;
  }
  if (projectile_) {
    trajectory_ = std::make_unique<StreamedFile>(dir_ / "trajectory.csv");
    trajectory_->write("t,x,y,vx,vy,omega,fx,fy,torque\n");
  }
  energy_ = std::make_unique<StreamedFile>(dir_ / "energy.csv");
  energy_->write(
      "t,kinetic,rotational,elastic,gravitational,dissipated_normal,dissipated_friction,"
      "external_work,residual,relative_residual\n");
}

void RunOutputs::record(const World& world, const EnergyReport& e, double relative_residual) {
  const double t = world.time();
  std::string line;
  if (trajectory_) {
    const Particles& p = world.particles();
    const std::uint32_t k = world.indexOf(*projectile_);
    appendRow(line, ',',
              {t, p.x[k], p.y[k], p.vx[k], p.vy[k], p.omega[k], p.sums[k].fx, p.sums[k].fy, p.sums[k].torque},
              kTableDigits);
    trajectory_->write(line);
    line.clear();
  }
  appendRow(line, ',',
            {t, e.kinetic, e.rotational, e.elastic, e.gravitational, e.dissipated_normal,
             e.dissipated_friction, e.external_work, e.residual, relative_residual},
            kTableDigits);
  energy_->write(line);
  // Keep the .part files current on disk so that a killed run loses little.
  if (++rows_since_flush_ >= 50) {
    if (trajectory_) trajectory_->flush();
    energy_->flush();
    rows_since_flush_ = 0;
  }
  if (store_states_) writeState(statePath(dir_, states_++), world.snapshot());
}

RunOutputsState RunOutputs::checkpoint() {
  RunOutputsState state;
  if (trajectory_) {
    trajectory_->sync();
    state.trajectory_bytes = trajectory_->size();
  }
  energy_->sync();
  state.energy_bytes = energy_->size();
  state.states = states_;
  return state;
}

void RunOutputs::finish(const World& world) {
  const Particles& p = world.particles();
  std::string text = "id,kind,x,y,vx,vy,omega,radius\n";
  for (std::uint32_t id = 0; id < p.size(); ++id) {
    const std::uint32_t k = world.indexOf(id);
    text += std::to_string(id) + ',' + kindName(p.kind[k]) + ',';
    appendRow(text, ',', {p.x[k], p.y[k], p.vx[k], p.vy[k], p.omega[k], p.radius[k]}, kTableDigits);
  }
  writeFileAtomically(dir_ / "final_state.csv", text);
  if (trajectory_) trajectory_->commit();
  energy_->commit();
}

}  // namespace crater
