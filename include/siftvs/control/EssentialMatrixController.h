/*!
  \file EssentialMatrixController.h
  \brief Position-based servoing on the essential matrix between the desired and the current image, for
  a target that is not a plane: the controller of the intermediate legs of a route (RouteFollower)
  through a scene with relief, where the desired view may be far from fronto-parallel.
*/
#ifndef SIFTVS_CONTROL_ESSENTIALMATRIXCONTROLLER_H
#define SIFTVS_CONTROL_ESSENTIALMATRIXCONTROLLER_H

#include <chrono>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <visp3/core/vpColVector.h>

#include <siftvs/PlaneDepth.h>
#include <siftvs/control/PlaneHomographyController.h>
#include <siftvs/control/TwistController.h>

namespace siftvs::control
{

/*!
  \brief The twist that takes the camera to the desired pose along a straight line, from the
  correspondences of a scene with relief.

  The correspondences (normalized coordinates, current \f$ \mathbf x \f$ and desired \f$ \mathbf x^* \f$,
  already verified, e.g. by the fundamental matrix) satisfy
  \f$ \mathbf x^\top \mathbf E\, \mathbf x^* = 0 \f$ with
  \f$ \mathbf E = [{}^{c}\mathbf t_{c^*}]_\times {}^{c}\mathbf R_{c^*} \f$. E is their linear least-squares
  solution (eight points or more), fitted again without the correspondences whose Sampson distance exceeds
  three times the median, projected on the essential matrices; of its four decompositions the one
  that puts most points in front of both cameras gives \f$ {}^{c}\mathbf R_{c^*} \f$ and the direction of
  \f$ {}^{c}\mathbf t_{c^*} \f$. Its length comes from the scene's reference plane known in the desired view
  (\p desiredPlane, e.g. the table or card the objects stand on, from the teach): the median, over the points,
  of the plane's depth at \f$ \mathbf x^* \f$ over the point's depth triangulated with a unit baseline. Points
  above the plane make that length a little long; the direction is exact. The law is the one of
  PlaneHomographyController: \f$ \mathbf v = \lambda\,{}^{c}\mathbf t_{c^*} \f$,
  \f$ \boldsymbol\omega = -\lambda\,\theta\mathbf u({}^{c^*}\mathbf R_c) \f$ (m/s, rad/s, current camera frame)
  within the speed limits, error() \f$ ({}^{c^*}\mathbf t_c, \theta\mathbf u) \f$ (m, rad).

  E is not determined when the two views share their centre: when the best pure rotation leaves a median
  parallax below 0.003 rad (1.5 px at a 500 px focal length; about 1 mm of translation at 0.3 m) the pose is
  that rotation and no translation, so the controller settles at the view. Nor is E determined by coplanar
  points (the view sees only the reference plane, or matches only there): their pose is then the plane's
  homography's, as PlaneHomographyController computes it; so is the pose of points whose E puts fewer than
  half of them in front of both views (an E fitted to the noise of nearly coplanar points).

  \throw siftvs::Exception (from computeControlLaw) TooFewCorrespondences below 8 correspondences,
  DegeneratePointSet when neither E nor the plane's homography gives a pose (no point in front of both views
  meets the plane, a failed decomposition),
  InvalidValue for non-finite input.
*/
class EssentialMatrixController : public TwistController
{
public:
  //! Fewest correspondences accepted (the linear estimate of E needs eight).
  static constexpr std::size_t kMinCorrespondences = 8;

  /*!
    \param desiredPlane the scene's reference plane in the desired camera frame (1/Z = A x + B y + C, 1/m), in
      front of the camera: the translation's scale. \param gain \f$ \lambda \f$ (1/s).
    \param maxLinear, maxAngular speed limits (m/s, rad/s).
    \throw siftvs::Exception (InvalidArgument) for a plane that is not finite or not in front
      (C <= 0), or a gain or limit that is not positive and finite.
  */
  EssentialMatrixController(const PlaneDepth &desiredPlane, double gain, double maxLinear, double maxAngular);

  const vpColVector &computeControlLaw(const Correspondences &correspondences) override;
  //! \f$ ({}^{c^*}\mathbf t_c, \theta\mathbf u({}^{c^*}\mathbf R_c)) \f$ of the last call (m, rad).
  const vpColVector &error() const override { return m_error; }
  std::vector<std::string> featureNames() const override;
  ControllerTimings lastTimings() const override { return m_timings; }
  double gain() const override { return m_gain; }

private:
  //! The twist of the plane's homography (PlaneHomographyController), for points that leave E undetermined.
  const vpColVector &planarLaw(const Correspondences &correspondences);
  //! The twist of the pose (R, t) with t in units of \p metres, its times counted from \p t0.
  const vpColVector &lawOn(const Eigen::Matrix3d &R, const Eigen::Vector3d &t, double metres,
                           std::chrono::steady_clock::time_point t0);

  PlaneDepth m_plane;
  double m_gain, m_maxLinear, m_maxAngular;
  std::vector<double> m_ratios;       //!< per-point scratch (parallax, residuals, depth ratios), reused
  std::vector<char> m_use;            //!< the correspondences the refit of E keeps, reused
  PlaneHomographyController m_planar; //!< the pose of coplanar points
  vpColVector m_twist = vpColVector(6, 0.0);
  vpColVector m_error = vpColVector(6, 0.0);
  ControllerTimings m_timings;
};

} // namespace siftvs::control

#endif
