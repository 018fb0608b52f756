#include "core/particles.hpp"

#include <numbers>

namespace crater {

std::uint32_t Particles::add(const BodySpec& spec, double thickness) {
  const auto index = static_cast<std::uint32_t>(size());
  const double m = spec.density * std::numbers::pi * spec.radius * spec.radius * thickness;
  const double inertia = 0.5 * m * spec.radius * spec.radius;
  id.push_back(index);
  kind.push_back(spec.kind);
  rotation.push_back(spec.rotation);
  x.push_back(spec.x);
  y.push_back(spec.y);
  vx.push_back(spec.vx);
  vy.push_back(spec.vy);
  vx_pred.push_back(spec.vx);
  vy_pred.push_back(spec.vy);
  omega.push_back(spec.rotation == RotationMode::kLocked ? 0.0 : spec.omega);
  angle.push_back(0.0);
  sums.emplace_back();
  radius.push_back(spec.radius);
  mass.push_back(m);
  inv_mass.push_back(spec.fixed ? 0.0 : 1.0 / m);
  const bool spins = !spec.fixed && spec.rotation == RotationMode::kFree;
  inv_inertia.push_back(spins ? 1.0 / inertia : 0.0);
  gravity_scale.push_back(spec.fixed ? 0.0 : 1.0);
  material.push_back(spec.material);
  return index;
}

namespace {
template <class Vector>
void permuteArray(Vector& v, const std::vector<std::uint32_t>& order) {
  Vector out(v.size());
  for (std::size_t k = 0; k < order.size(); ++k) out[k] = v[order[k]];
  v.swap(out);
}
}  // namespace

void Particles::permute(const std::vector<std::uint32_t>& order) {
  permuteArray(id, order);
  permuteArray(kind, order);
  permuteArray(rotation, order);
  permuteArray(x, order);
  permuteArray(y, order);
  permuteArray(vx, order);
  permuteArray(vy, order);
  permuteArray(vx_pred, order);
  permuteArray(vy_pred, order);
  permuteArray(omega, order);
  permuteArray(angle, order);
  permuteArray(sums, order);
  permuteArray(radius, order);
  permuteArray(mass, order);
  permuteArray(inv_mass, order);
  permuteArray(inv_inertia, order);
  permuteArray(gravity_scale, order);
  permuteArray(material, order);
}

std::vector<double> Particles::sumColumn(double ContactSums::*field) const {
  std::vector<double> out(sums.size());
  for (std::size_t k = 0; k < sums.size(); ++k) out[k] = sums[k].*field;
  return out;
}

void Particles::setSumColumn(double ContactSums::*field, const std::vector<double>& values) {
  sums.resize(values.size());
  for (std::size_t k = 0; k < values.size(); ++k) sums[k].*field = values[k];
}

BodySpec Particles::spec(std::size_t k, double thickness) const {
  BodySpec s;
  s.x = x[k];
  s.y = y[k];
  s.vx = vx[k];
  s.vy = vy[k];
  s.omega = omega[k];
  s.radius = radius[k];
  s.density = mass[k] / (std::numbers::pi * radius[k] * radius[k] * thickness);
  s.kind = kind[k];
  s.rotation = rotation[k];
  s.fixed = inv_mass[k] == 0.0;
  s.material = material[k];
  return s;
}

}  // namespace crater
