// Basic math types: SI units everywhere, double precision.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace rodbed {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Quat = Eigen::Quaterniond;

}  // namespace rodbed
