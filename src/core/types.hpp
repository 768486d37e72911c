#pragma once
#include <Eigen/Core>

namespace qs {
using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
}  // namespace qs
