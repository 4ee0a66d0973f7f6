/*!
  \file Types.h
  \brief The fixed-size vector and matrix types of the siftvs API: a camera twist and the rows of an
  interaction matrix.
*/
#ifndef SIFTVS_TYPES_H
#define SIFTVS_TYPES_H

#include <Eigen/Core>

namespace siftvs
{

//! A camera twist (vx, vy, vz, wx, wy, wz): m/s and rad/s.
using Twist = Eigen::Matrix<double, 6, 1>;

//! One interaction-matrix row (1x6): a feature's rate per unit of the camera twist (vx, vy, vz, wx, wy, wz).
using Row6 = Eigen::Matrix<double, 1, 6>;

//! Interaction matrix (2x6) of a normalized image point (x; y) for the camera twist (vx, vy, vz, wx, wy, wz).
using Matrix26 = Eigen::Matrix<double, 2, 6>;

} // namespace siftvs

#endif
