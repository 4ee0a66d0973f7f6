/*!
  \file MomentServo.h
  \brief The facade most users want: correspondences in, a camera twist out, for the coupled and
  decoupled 4DOF and 6DOF schemes of the paper.
*/
#ifndef SIFTVS_MOMENTSERVO_H
#define SIFTVS_MOMENTSERVO_H

#include <array>
#include <cstddef>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <visp3/core/vpColVector.h>
#include <visp3/core/vpMatrix.h>

#include <siftvs/AlignedCorrespondences.h>
#include <siftvs/FeatureLineDistortion.h>
#include <siftvs/FeatureMeanOrientation.h>
#include <siftvs/FeatureMeanScale.h>
#include <siftvs/FeatureWeightedCentroid.h>
#include <siftvs/PlaneDepth.h>
#include <siftvs/SiftPoint.h>
#include <siftvs/TwistLimits.h>
#include <siftvs/Types.h>

namespace siftvs
{

//! Which features and which camera axes.
enum class Scheme
{
  Coupled4Dof,   //!< uniform centroid, mean scale, mean orientation; servoes (v_x, v_y, v_z, omega_z)
  Decoupled4Dof, //!< eq. 12 weights instead of uniform ones
  Coupled6Dof,   //!< uniform centroid, mean scale, line distortion, mean orientation; all six axes
  Decoupled6Dof  //!< eq. 15-16 weights instead of uniform ones
};

//! How the twist is computed from the error.
enum class Controller
{
  FullInteraction, //!< \f$ \mathbf v = -\lambda L^{+} \mathbf e \f$ with the whole square L of the controlled axes
  OneToOne         //!< the paper's per-axis gains: \f$ v_k = -\lambda\, e_k / L_{kk} \f$ (diagonal of L only);
                   //!< for (f_x, f_y) the 2x2 (v_x, v_y) block and in 6DOF for (f_alpha, f_beta) the 2x2
                   //!< (omega_x, omega_y) block, both turned by the roll after de-rotation, are inverted
                   //!< instead, i.e. the diagonal in the reference-aligned frame
};

//! The feature a row of the stacked error comes from.
enum class FeatureKind
{
  Centroid,   //!< FeatureWeightedCentroid (f_x, f_y)
  Scale,      //!< FeatureMeanScale (f_z)
  Distortion, //!< FeatureLineDistortion (f_alpha, f_beta)
  Orientation //!< FeatureMeanOrientation (f_gamma)
};

/*!
  \brief One row of MomentServo's error and interaction matrix: where it comes from, what it is
  called in logs, whether it is an angle, and the camera axis it controls.
*/
struct FeatureRow
{
  FeatureKind feature;    //!< the feature
  unsigned int component; //!< its component (0 or 1)
  const char *name;       //!< name in logs: "f_x", "f_y", "f_z", "f_alpha", "f_beta", "f_gamma"
  bool angular;           //!< true for an angle: the error is wrapped into (-pi, pi]
  unsigned int axis;      //!< camera axis it controls, 0..5 = (v_x, v_y, v_z, omega_x, omega_y, omega_z)
};

//! Depth used in the interaction matrices.
enum class DepthMode
{
  ConstantDesired, //!< \f$ Z = Z^* \f$ (the usual IBVS choice)
  ScaleRatio,      //!< a constant from the SIFT scale ratios, robustly (the median log ratio)
  ScalePlane,      //!< a plane fitted robustly to the keypoints' depths from their scale ratios (reweighted least
                   //!< squares, Tukey's biweight), or the ScaleRatio constant where the plane is ill-conditioned
  UserPlane        //!< the plane given to setDepthPlane() (e.g. a simulator's ground truth: an oracle)
};

//! The names of DepthMode, as `--depth` takes them and the logs write them ("user" has no flag: a plane is code).
template <>
struct EnumNames<DepthMode>
{
  static constexpr const char *what = "depth model"; //!< for error messages
  static constexpr std::array<EnumName<DepthMode>, 4> table = {{{DepthMode::ConstantDesired, "desired"},
                                                                {DepthMode::ScaleRatio, "scale"},
                                                                {DepthMode::ScalePlane, "plane"},
                                                                {DepthMode::UserPlane, "user"}}}; //!< one name each
};

/*!
  \brief Computes the camera twist that servoes the current view onto the reference view.

  Rows of error() and interaction(): (f_x, f_y, f_z, f_gamma) in 4DOF and
  (f_x, f_y, f_z, f_alpha, f_beta, f_gamma) in 6DOF; interaction() has 6 columns
  (v_x, v_y, v_z, omega_x, omega_y, omega_z). The returned twist is in the current camera frame
  (m/s, rad/s; x right, y down, z forward), zero on the axes a 4DOF scheme does not control.
  The set of correspondences may change size on every call.

  Safety: a call that cannot produce a sound twist (too few correspondences, degenerate points,
  NaN input, a singular interaction matrix) throws siftvs::Exception; the robot should then be
  stopped, and error(), interaction() and velocity() keep the last good values. The twist never
  contains a NaN and is scaled down, direction kept, to the velocity limits.

  \code
  siftvs::MomentServo servo(siftvs::Scheme::Decoupled4Dof);
  servo.setDesiredDepth(0.25);
  vpColVector v = servo.computeControlLaw(correspondences); // (vx, vy, vz, wx, wy, wz), camera frame
  \endcode
*/
class MomentServo
{
public:
  //! The library's gain \f$ \lambda \f$, 1/s: 0.3 per 40 ms control period (ControllerConfig's default too).
  static constexpr double kDefaultLambda = 7.5;
  //! The library's translational speed limit, m/s (ControllerConfig's default too).
  static constexpr double kDefaultMaxLinearSpeed = 0.2;
  //! The library's rotational speed limit, rad/s (ControllerConfig's default too).
  static constexpr double kDefaultMaxAngularSpeed = 1.0;
  //! Smallest accepted ratio of smallest to largest singular value of the controlled L.
  static constexpr double kMinConditionRatio = 1e-8;

  //! A servo for \p scheme with \p controller; gain kDefaultLambda, Z* = 0.3 m, constant depth, the default
  //! speed limits.
  explicit MomentServo(Scheme scheme, Controller controller = Controller::FullInteraction);
  //! A copy: settings, features, depth and outlier state, and the last results.
  MomentServo(const MomentServo &other);
  //! Moves \p other's state in; \p other stays a valid servo.
  MomentServo(MomentServo &&other);
  //! Copies \p other's settings, features, depth and outlier state, and the last results.
  MomentServo &operator=(const MomentServo &other);
  //! Moves \p other's state in; \p other stays a valid servo.
  MomentServo &operator=(MomentServo &&other);
  //! Frees the feature sets and buffers.
  ~MomentServo();

  //! Gain \f$ \lambda \f$ (1/s, > 0).
  void setLambda(double lambda);
  /*!
    \brief Relative gain of each feature row, the diagonal of the paper's gain matrix K (default all 1):
    \f$ \mathbf v = -\lambda L^{+} K \mathbf e \f$, or \f$ v_k = -\lambda K_k e_k / L_{kk} \f$ one-to-one.
    \param gains dimension() entries in row order, each finite and > 0.
  */
  void setFeatureGains(const vpColVector &gains);
  //! Depth of the target at the desired pose along the optical axis (m, > 0).
  void setDesiredDepth(double Zstar);
  //! Depth model for L.
  void setDepthMode(DepthMode mode);
  //! Plane for DepthMode::UserPlane, in the current camera frame (required before that mode is used).
  void setDepthPlane(const PlaneDepth &plane);
  //! Speed limits (m/s, rad/s, > 0): the whole twist is scaled down so that both hold.
  void setVelocityLimits(double maxLinear, double maxAngular);
  /*!
    What f_z measures: the mean SIFT scale (ScaleMode::Mean, the paper's, the default), the mean log
    scale, or the log rms spread of the keypoints' positions (ScaleMode::Spread: unbiased near the goal,
    where SIFT's scale estimates stick to the reference's; docs/features.md, "Depth from positions").
  */
  void setScaleMode(ScaleMode mode);
  //! Normalization of the decoupled weights.
  void setWeightNormalization(WeightNormalization normalization);
  /*!
    \brief Robust features: drop the correspondences that disagree with the set's consensus (robust
    residuals of each keypoint's orientation change, scale ratio and position; docs/features.md)
    before every mean, so that each becomes a trimmed mean; the interaction matrices are exact for
    the kept set. Off by default (the paper's plain means).
  */
  void setOutlierRejection(bool enabled);
  //! Correspondences dropped as outliers in the last call (0 when rejection is off).
  std::size_t lastRejected() const;
  //! The decoupled centroid's hand-over to the plain one (FeatureWeightedCentroid::setHandOver).
  void setCentroidHandOver(double start, double end);
  /*!
    \brief The end of that hand-over (FeatureWeightedCentroid::setMinWeightSum), in (0, start).
    \throw siftvs::Exception InvalidArgument outside: an end at or above the start would make the
    hand-over a jump of the error, which L cannot describe.
  */
  void setMinWeightSum(double minWeightSum);
  /*!
    \brief Partners per keypoint of the line-distortion sums (6DOF): each desired keypoint is paired with
    \p k others by a rule of the reference keypoints only (FeatureLineDistortion::setPairsPerKeypoint),
    O(n k); FeatureLineDistortion::kAllPairs (0) gives the paper's n(n-1)/2 pairs. Default
    FeatureLineDistortion::kDefaultPairsPerKeypoint.
  */
  void setLineDistortionPairsPerKeypoint(std::size_t k);

  /*!
    \brief Features, interaction matrix and twist for this iteration's correspondences.
    \return the camera twist (6), current camera frame; the reference stays valid until the next call.
    \throw siftvs::Exception TooFewCorrespondences (fewer than minimumCorrespondences()),
    InvalidValue, DegeneratePointSet; see the class comment.
  */
  const vpColVector &computeControlLaw(const Correspondences &correspondences);

  //! Error e = s - s* of the last successful call (4 or 6 rows, angles wrapped; zeros before the first).
  const vpColVector &error() const;
  //! Interaction matrix of that error (4x6 or 6x6).
  vpMatrix interaction() const;
  //! Twist returned by the last successful call (6).
  const vpColVector &velocity() const;
  //! Row \p k (< dimension()) of error() and interaction().
  const FeatureRow &row(unsigned int k) const;
  //! Names of the rows of error(), in order.
  std::vector<std::string> featureNames() const;
  //! Gain \f$ \lambda \f$ (1/s).
  double lambda() const;
  //! The smallest relative feature gain of the rows in use (setFeatureGains; 1 by default).
  double minFeatureGain() const;
  //! True when the last twist was scaled down to the limits.
  bool velocitySaturated() const;
  //! Wall-clock time (ms) of the last call spent on the features and L, then on the control law.
  std::pair<double, double> lastTimings() const;
  //! Depth (m) at the principal point used in the last call.
  double lastDepth() const;
  //! The depth plane used in the last call (current camera frame).
  const PlaneDepth &lastDepthPlane() const;
  //! 4 or 6.
  unsigned int dimension() const;
  //! Fewest correspondences a scheme accepts (4 in 4DOF, 5 in 6DOF).
  static std::size_t minimumCorrespondences(Scheme scheme);

  //! The centroid feature of the last successful call (weights for logging).
  const FeatureWeightedCentroid &centroid() const;
  //! Scheme in use.
  Scheme scheme() const;
  //! Controller in use.
  Controller controller() const;

private:
  class Impl; // settings, depth estimator, outlier rejection, the two feature sets, last results (MomentServo.cpp)

  std::unique_ptr<Impl> m_impl; // allocated by every constructor, never null
};

} // namespace siftvs

#endif
