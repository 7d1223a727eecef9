#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace beltsim::dem {

// All DEM vectors are 3D doubles; Eigen's fixed-size Vector3d is not vectorised, so it needs no
// special alignment inside std::vector.
using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

} // namespace beltsim::dem
