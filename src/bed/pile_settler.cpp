#include "bed/pile_settler.hpp"

#include <algorithm>
#include <cmath>

namespace crater {

PileSettler::PileSettler(World& world, std::size_t grains, double m, double d, double g,
                         double top, const SettleProgress& progress)
    : world_(world),
      grains_(static_cast<double>(grains)),
      scale_(m * g * d),
      m_(m),
      d_(d),
      top_(top),
      progress_(progress) {}

double PileSettler::kineticRatio() const {
  const EnergyReport e = world_.energy();
  return (e.kinetic + e.rotational) / grains_ / scale_;
}

double PileSettler::soundCrossing() const {
  return top_ / (d_ * std::sqrt(world_.config().body_law.kn / m_));
}

void PileSettler::stepBlock() {
  for (int k = 0; k < kCheckEvery; ++k) world_.step();
  if (progress_) progress_(world_.time(), kineticRatio());
}

double PileSettler::runUntilCalm(double since, double min_time, double threshold, double max_time) {
  const auto calm = [&](double r) {
    const double elapsed = world_.time() - since;
    return (elapsed >= min_time && r < threshold) || elapsed >= max_time;
  };
  if (world_.time() > since) {
    if (const double r = kineticRatio(); calm(r)) return r;
  }
  for (;;) {
    for (int k = 0; k < kCheckEvery; ++k) world_.step();
    const double r = kineticRatio();
    if (progress_) progress_(world_.time(), r);
    if (calm(r)) return r;
  }
}

double PileSettler::finalRest(double since, double threshold, double max_time) {
  return runUntilCalm(since, 5 * soundCrossing(), threshold,
                      std::min(max_time, kRestCrossings * soundCrossing()));
}

}  // namespace crater
