#include "KeypointKinematics.h"

#include <cmath>

#include "Numeric.h"

namespace siftvs
{

// 2x6 interaction matrix of a normalized point (ViSP's vpFeaturePoint rows)
Matrix26 pointInteraction(double x, double y, double rho)
{
  Matrix26 L;
  L << -rho, 0.0, rho * x, x * y, -(1.0 + x * x), y, 0.0, -rho, rho * y, 1.0 + y * y, -x * y, -x;
  return L;
}


// orientation rate from the motion-field gradient along the keypoint direction
Row6 orientationInteraction(double x, double y, double angle, const PlaneDepth &depth)
{
  const double A = depth.A;
  const double B = depth.B;
  const double rho = depth.inverseDepth(x, y);
  // rows of the motion-field gradient d(xdot, ydot)/d(x, y), each linear in the twist
  Row6 dudx, dudy, dvdx, dvdy;
  dudx << -A, 0.0, A * x + rho, y, -2.0 * x, 0.0;
  dudy << -B, 0.0, B * x, x, 0.0, 1.0;
  dvdx << 0.0, -A, A * y, 0.0, -y, -1.0;
  dvdy << 0.0, -B, B * y + rho, 2.0 * y, -x, 0.0;
  const double c = std::cos(angle);
  const double s = std::sin(angle);
  return c * s * (dvdy - dudx) + c * c * dvdx - s * s * dudy;
}


// scale rate of the isotropic blob model sigma = S * rho
Row6 scaleInteraction(double x, double y, double scale, double rho)
{
  Row6 L;
  L << 0.0, 0.0, scale * rho, scale * y, -scale * x, 0.0;
  return L;
}


// angle into (-pi, pi]
double wrapAngle(double angle)
{
  double a = std::remainder(angle, 2.0 * detail::kPi); // in [-pi, pi]
  if (a <= -detail::kPi) {
    a += 2.0 * detail::kPi;
  }
  return a;
}

} // namespace siftvs
