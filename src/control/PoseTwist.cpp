#include "PoseTwist.h"

#include <algorithm>
#include <cmath>

#include <visp3/core/vpThetaUVector.h>

namespace siftvs::control
{

// the rows of (c*_t_c, theta u)
std::vector<std::string> poseErrorNames() { return {"t_x", "t_y", "t_z", "theta_u_x", "theta_u_y", "theta_u_z"}; }


// PBVS on (c*_t_c, theta u), then one scale for both speeds
bool poseTwist(const vpRotationMatrix &cRd, const vpTranslationVector &ctd, double metres, double gain,
               double maxLinear, double maxAngular, vpColVector &twist, vpColVector &error)
{
  const vpRotationMatrix dRc = cRd.t();
  const vpThetaUVector thetaU(dRc);
  double linear = 0.0, angular = 0.0;
  for (unsigned int i = 0; i < 3; ++i) {
    const double t = ctd[i] * metres; // c_t_c*, m
    twist[i] = gain * t;
    twist[i + 3] = -gain * thetaU[i];
    linear += twist[i] * twist[i];
    angular += twist[i + 3] * twist[i + 3];
  }
  // c*_t_c = -c*_R_c c_t_c*
  for (unsigned int i = 0; i < 3; ++i) {
    error[i] = -(dRc[i][0] * ctd[0] + dRc[i][1] * ctd[1] + dRc[i][2] * ctd[2]) * metres;
    error[i + 3] = thetaU[i];
  }
  linear = std::sqrt(linear);
  angular = std::sqrt(angular);
  if (!(std::isfinite(linear) && std::isfinite(angular))) {
    return false;
  }
  const double scale =
      std::min({1.0, linear > maxLinear ? maxLinear / linear : 1.0, angular > maxAngular ? maxAngular / angular : 1.0});
  for (unsigned int i = 0; i < 6; ++i) {
    twist[i] *= scale;
  }
  return true;
}

} // namespace siftvs::control
