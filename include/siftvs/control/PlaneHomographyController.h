/*!
  \file PlaneHomographyController.h
  \brief Position-based servoing on the homography a planar target induces between the desired and
  the current image, the target's plane known in the desired camera frame: the controller of the
  intermediate legs of a route (RouteFollower), where the desired view may be far from
  fronto-parallel.
*/
#ifndef SIFTVS_CONTROL_PLANEHOMOGRAPHYCONTROLLER_H
#define SIFTVS_CONTROL_PLANEHOMOGRAPHYCONTROLLER_H

#include <string>
#include <vector>

#include <visp3/core/vpColVector.h>

#include <siftvs/PlaneDepth.h>
#include <siftvs/control/TwistController.h>

namespace siftvs::control
{

/*!
  \brief The twist that takes the camera to the desired pose along a straight line, from the
  correspondences of a planar target alone.

  The correspondences (normalized coordinates, current and desired) define the homography
  \f$ {}^{c}\mathbf H_{c^*} = {}^{c}\mathbf R_{c^*} + {}^{c}\mathbf t_{c^*}\,\mathbf n^{*\top} / d^* \f$
  (ViSP's vpHomography::DLT, normalized); its decomposition with the known plane (unit normal
  \f$ \mathbf n^* \f$ and distance \f$ d^* \f$ in the desired camera frame, from the plane given) picks the
  solution whose normal is nearest \f$ \mathbf n^* \f$ and gives \f$ {}^{c}\mathbf R_{c^*} \f$ and
  \f$ {}^{c}\mathbf t_{c^*} \f$ in metres. The law is ViSP's PBVS on \f$ ({}^{c^*}\mathbf t_c, \theta\mathbf u) \f$:
  \f$ \mathbf v = \lambda\,{}^{c}\mathbf t_{c^*} \f$, \f$ \boldsymbol\omega = -\lambda\,\theta\mathbf u({}^{c^*}\mathbf R_c) \f$
  (current camera frame, m/s, rad/s), scaled down, direction kept, to the speed limits. Its error() is
  \f$ ({}^{c^*}\mathbf t_c, \theta\mathbf u) \f$ (m, rad), so \f$ \|\mathbf v\|/\lambda \f$ is the distance still to go.

  Unlike the paper's features it needs no desired view near fronto-parallel: the obliquity of the
  plane only enters through \f$ \mathbf n^* \f$. It is as precise as the homography, so a route uses it to
  reach the intermediate key views and the paper's features (or a baseline) for the goal.

  \throw siftvs::Exception (from computeControlLaw) TooFewCorrespondences below 8 correspondences,
  DegeneratePointSet when the homography or its decomposition fails, InvalidValue for non-finite input.
*/
class PlaneHomographyController : public TwistController
{
public:
  //! Fewest correspondences accepted (four determine a homography; eight give it some redundancy).
  static constexpr std::size_t kMinCorrespondences = 8;

  /*!
    \param desiredPlane the target's plane in the desired camera frame (1/Z = A x + B y + C, 1/m), in front of
      the camera. \param gain \f$ \lambda \f$ (1/s). \param maxLinear, maxAngular speed limits (m/s, rad/s).
    \throw siftvs::Exception (InvalidArgument) for a plane that is not finite or not in front
      (C <= 0), or a gain or limit that is not positive and finite.
  */
  PlaneHomographyController(const PlaneDepth &desiredPlane, double gain, double maxLinear, double maxAngular);

  const vpColVector &computeControlLaw(const Correspondences &correspondences) override;
  //! \f$ ({}^{c^*}\mathbf t_c, \theta\mathbf u({}^{c^*}\mathbf R_c)) \f$ of the last call (m, rad).
  const vpColVector &error() const override { return m_error; }
  std::vector<std::string> featureNames() const override;
  ControllerTimings lastTimings() const override { return m_timings; }
  double gain() const override { return m_gain; }

private:
  vpColVector m_normal = vpColVector(3, 0.0); //!< n*, unit, desired camera frame
  double m_distance = 0.0;                    //!< d*, m
  double m_gain, m_maxLinear, m_maxAngular;
  std::vector<double> m_xd, m_yd, m_xc, m_yc; //!< the points, reused
  vpColVector m_twist = vpColVector(6, 0.0);
  vpColVector m_error = vpColVector(6, 0.0);
  ControllerTimings m_timings;
};

} // namespace siftvs::control

#endif
