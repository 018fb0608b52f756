// The project's 2D vector: Eigen's fixed-size double vector.
#pragma once

#include <Eigen/Core>

namespace crater {

using Vec2 = Eigen::Vector2d;

}  // namespace crater
