#include <siftvs/TwistLimits.h>

#include <algorithm>
#include <cmath>

#include <siftvs/Exception.h>

namespace siftvs
{

// one factor for the whole twist, so its direction is kept
double saturateTwist(vpColVector &v, double maxLinear, double maxAngular)
{
  if (v.size() != 6 || !(maxLinear > 0.0) || !(maxAngular > 0.0)) {
    throw Exception(Exception::Code::InvalidArgument, "saturateTwist: needs a 6-vector and positive limits");
  }
  for (unsigned int i = 0; i < 6; ++i) {
    if (!std::isfinite(v[i])) {
      throw Exception(Exception::Code::InvalidValue, "saturateTwist: the twist has a NaN or infinite component");
    }
  }
  const double linear = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  const double angular = std::sqrt(v[3] * v[3] + v[4] * v[4] + v[5] * v[5]);
  double factor = 1.0;
  if (linear > maxLinear) {
    factor = maxLinear / linear;
  }
  if (angular > maxAngular) {
    factor = std::min(factor, maxAngular / angular);
  }
  if (factor < 1.0) {
    v *= factor;
  }
  return factor;
}

} // namespace siftvs
