// Points seen from known poses for the pose-based controllers' tests (PlaneHomographyController,
// EssentialMatrixController): a plane tilted about x in the desired view, optionally with points above it.
#ifndef SIFTVS_TEST_CONTROL_POSESCENES_H
#define SIFTVS_TEST_CONTROL_POSESCENES_H

#include <cmath>
#include <random>
#include <vector>

#include <visp3/core/vpColVector.h>
#include <visp3/core/vpHomogeneousMatrix.h>

#include <siftvs/PlaneDepth.h>
#include <siftvs/SiftPoint.h>

namespace siftvs::control::test
{

//! The plane of a desired view: unit normal n (desired frame) at distance d, as 1/Z = A x + B y + C.
inline PlaneDepth planeOf(const vpColVector &n, double d) { return PlaneDepth{n[0] / d, n[1] / d, n[2] / d}; }

/*!
  The desired view sees the plane with its normal tilted by `tilt` rad about x at distance d (m); with
  relief > 0, a share `reliefShare` of the points stands up to `relief` m above it, towards the camera.
  Points: rays through normalized coordinates uniform in +-0.35, met with the plane (desired frame).
*/
struct PoseScene
{
  vpColVector normal = vpColVector(3, 0.0);
  double distance = 0.3;
  std::vector<vpColVector> points;

  PoseScene(double tilt, double d, unsigned int seed, std::size_t count = 60, double relief = 0.0,
            double reliefShare = 0.0)
    : distance(d)
  {
    normal[1] = -std::sin(tilt);
    normal[2] = std::cos(tilt);
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-0.35, 0.35), h(0.0, 1.0);
    while (points.size() < count) {
      const double x = u(rng), y = u(rng);
      const double s = d / (normal[0] * x + normal[1] * y + normal[2]);
      const double above = relief > 0.0 && h(rng) < reliefShare ? relief * h(rng) : 0.0;
      vpColVector p(4);
      p[0] = s * x - above * normal[0];
      p[1] = s * y - above * normal[1];
      p[2] = s - above * normal[2];
      p[3] = 1.0;
      points.push_back(p);
    }
  }

  //! The correspondences seen from the current camera at cdMc (normalized coordinates; x right, y down).
  Correspondences seenFrom(const vpHomogeneousMatrix &cdMc) const
  {
    const vpHomogeneousMatrix cMcd = cdMc.inverse();
    Correspondences out;
    for (const vpColVector &p : points) {
      const vpColVector q = cMcd * p;
      Correspondence c;
      c.desired = SiftPoint{p[0] / p[2], p[1] / p[2], 0.01, 0.0};
      c.current = SiftPoint{q[0] / q[2], q[1] / q[2], 0.01, 0.0};
      out.push_back(c);
    }
    return out;
  }
};

} // namespace siftvs::control::test

#endif
