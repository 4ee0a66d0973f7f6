// A camera twist (v_x, v_y, v_z, omega_x, omega_y, omega_z) as the vpColVector robots take, m/s and rad/s,
// camera frame: the tests that drive a Robot share it.
#ifndef SIFTVS_TEST_COMMON_TWISTVECTOR_H
#define SIFTVS_TEST_COMMON_TWISTVECTOR_H

#include <visp3/core/vpColVector.h>

namespace siftvs::test
{

//! The twist of these six components.
inline vpColVector twist(double vx, double vy, double vz, double wx, double wy, double wz)
{
  return vpColVector({vx, vy, vz, wx, wy, wz});
}

} // namespace siftvs::test

#endif
