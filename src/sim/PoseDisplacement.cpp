#include <siftvs/sim/PoseDisplacement.h>

#include <siftvs/Exception.h>

#include <visp3/core/vpMath.h>
#include <visp3/core/vpRotationMatrix.h>
#include <visp3/core/vpRxyzVector.h>
#include <visp3/core/vpThetaUVector.h>
#include <visp3/core/vpTranslationVector.h>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

namespace siftvs::sim
{

// vpRotationMatrix(vpRxyzVector) is R = Rx * Ry * Rz.
vpHomogeneousMatrix displacementToPose(const Displacement &p)
{
  const vpTranslationVector t(p.dx_mm * 1e-3, p.dy_mm * 1e-3, p.dz_mm * 1e-3);
  const vpRxyzVector angles(vpMath::rad(p.rx_deg), vpMath::rad(p.ry_deg), vpMath::rad(p.rz_deg));
  return vpHomogeneousMatrix(t, vpRotationMatrix(angles));
}

// vpRxyzVector(R) extracts the same x-y-z Euler angles.
Displacement poseToDisplacement(const vpHomogeneousMatrix &cref_M_c)
{
  const vpRxyzVector angles(cref_M_c.getRotationMatrix());
  const vpTranslationVector t = cref_M_c.getTranslationVector();
  return {t[0] * 1e3, t[1] * 1e3, t[2] * 1e3, vpMath::deg(angles[0]), vpMath::deg(angles[1]), vpMath::deg(angles[2])};
}

// Commas count as blanks so that "1,2,3,0,0,0" also works.
Displacement parseDisplacement(const std::string &text)
{
  std::string cleaned = text;
  for (char &ch : cleaned) {
    if (ch == ',') {
      ch = ' ';
    }
  }
  std::istringstream in(cleaned);
  std::vector<double> values;
  std::string token;
  while (in >> token) {
    std::size_t used = 0;
    double v = 0.0;
    try {
      v = std::stod(token, &used);
    }
    catch (const std::exception &) {
      used = 0;
    }
    if (used != token.size() || !std::isfinite(v)) {
      throw Exception(Exception::Code::InvalidArgument,
                      "siftvs::sim::parseDisplacement: '" + token + "' is not a finite number in '" + text + "'");
    }
    values.push_back(v);
  }
  if (values.size() != 6) {
    throw Exception(Exception::Code::InvalidArgument,
                    "siftvs::sim::parseDisplacement: expected 6 numbers \"dx dy dz rx ry rz\" (mm, deg), got " +
                        std::to_string(values.size()) + " in '" + text + "'");
  }
  return {values[0], values[1], values[2], values[3], values[4], values[5]};
}

// Parse then convert.
vpHomogeneousMatrix displacementFromString(const std::string &text)
{
  return displacementToPose(parseDisplacement(text));
}


// the axis through the target, x from the reference camera's, then the roll
vpHomogeneousMatrix lookAtPose(const vpColVector &centre, const vpColVector &target, double roll, const char *who)
{
  vpColVector z(3), x(3, 0.0);
  z[0] = target[0] - centre[0];
  z[1] = target[1] - centre[1];
  z[2] = target[2] - centre[2];
  const double distance = z.frobeniusNorm();
  if (!(distance > 1e-9)) {
    throw Exception(Exception::Code::InvalidArgument, std::string(who) + ": the look-at point is the camera centre");
  }
  z /= distance;
  x[0] = 1.0;
  x -= vpColVector::dotProd(x, z) * z; // the reference camera's x, orthogonal to the new axis
  x /= x.frobeniusNorm();
  const vpColVector y = vpColVector::crossProd(z, x);
  vpRotationMatrix R;
  for (unsigned int i = 0; i < 3; ++i) {
    R[i][0] = x[i];
    R[i][1] = y[i];
    R[i][2] = z[i];
  }
  const vpRotationMatrix Rroll(vpThetaUVector(0.0, 0.0, roll));
  return vpHomogeneousMatrix(vpTranslationVector(centre[0], centre[1], centre[2]), R * Rroll);
}

} // namespace siftvs::sim
