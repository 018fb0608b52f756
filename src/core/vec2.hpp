// The project's 2D vector: Eigen's fixed-size double vector, and the 2D cross product.
#pragma once

#include <Eigen/Core>

namespace crater {

using Vec2 = Eigen::Vector2d;

/// z-component of a x b [units of a times units of b].
inline double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

}  // namespace crater
