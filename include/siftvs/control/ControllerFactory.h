/*!
  \file ControllerFactory.h
  \brief One line to switch method: a controller from a configuration.

  \code
  siftvs::control::ControllerConfig config;
  config.method = siftvs::control::Method::parse("points"); // or "decoupled:full", "coupled:one-to-one", "moments"
  config.dof = 6;
  config.desiredDepth = 0.25;
  std::unique_ptr<siftvs::control::TwistController> controller = siftvs::control::makeController(config);
  \endcode

  A MomentServo set up by hand runs through makeController(MomentServo &) as well.
*/
#ifndef SIFTVS_CONTROL_CONTROLLERFACTORY_H
#define SIFTVS_CONTROL_CONTROLLERFACTORY_H

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <visp3/core/vpCameraParameters.h>
#include <visp3/core/vpImage.h>

#include <siftvs/MomentServo.h>
#include <siftvs/control/TwistController.h>

namespace siftvs::control
{

//! Which features drive the camera.
enum class FeatureScheme
{
  Decoupled,  //!< the paper's weighted SIFT moments (Decoupled4Dof / Decoupled6Dof)
  Coupled,    //!< uniform centroid, mean scale and orientation (and line distortion in 6DOF)
  Points,     //!< ViSP vpFeaturePoint IBVS over every matched point
  Moments,    //!< ViSP vpFeatureMomentCommon on the matched points as a discrete moment object
  Photometric //!< ViSP vpFeatureLuminance on the image itself (no correspondences): photometric visual servoing
};

} // namespace siftvs::control

//! The names of FeatureScheme: the part of a method name before ':' (Method::name()).
template <>
struct siftvs::EnumNames<siftvs::control::FeatureScheme>
{
  using E = siftvs::control::FeatureScheme;             //!< the enum named
  static constexpr const char *what = "feature scheme"; //!< for error messages
  //! one name each
  static constexpr std::array<EnumName<E>, 5> table = {{{E::Decoupled, "decoupled"},
                                                        {E::Coupled, "coupled"},
                                                        {E::Points, "points"},
                                                        {E::Moments, "moments"},
                                                        {E::Photometric, "photometric"}}};
};

namespace siftvs::control
{

/*!
  \brief What the SIFT-moment schemes hand over to near the goal (ControllerConfig::finalStage).

  The six moment features see one combination of motions weakly: a shift across the image undone by a turn
  (\f$ t_x \approx -Z^* r_y \f$, \f$ t_y \approx Z^* r_x \f$), which keeps the centroid still. Where the
  correspondences are noisy (relief, appearance change), the pose at which the six features vanish lies up to a
  millimetre or more along it; point IBVS over every correspondence, the least-squares fit of all of them, ends
  nearer (docs/tabletop.md, "Precision").
*/
enum class FinalStage
{
  None,  //!< the moment features all the way (the paper's method)
  Points //!< point IBVS over every correspondence once their median distance to the desired positions is small
};

} // namespace siftvs::control

//! The names of FinalStage.
template <>
struct siftvs::EnumNames<siftvs::control::FinalStage>
{
  using E = siftvs::control::FinalStage;             //!< the enum named
  static constexpr const char *what = "final stage"; //!< for error messages
  //! one name each
  static constexpr std::array<EnumName<E>, 2> table = {{{E::None, "none"}, {E::Points, "points"}}};
};

namespace siftvs::control
{

/*!
  \brief \f$ \epsilon \f$ of ControllerConfig::finalStageError: the median distance, in normalized image
  coordinates, below which FinalStage::Points takes over (0.01: about 5 px at a 500 px focal length).
*/
constexpr double kDefaultFinalStageError = 0.01;

/*!
  \brief A method as named on command lines: "decoupled:full", "decoupled:one-to-one",
  "coupled:full", "coupled:one-to-one", "points", "moments", "photometric" ("decoupled" and "coupled"
  alone mean ":full").
*/
struct Method
{
  FeatureScheme scheme = FeatureScheme::Decoupled; //!< the features
  bool oneToOne = false; //!< the paper's one gain per axis (SIFT-moment schemes only) instead of the whole L

  //! Parses a method name. \throw siftvs::Exception InvalidArgument for an unknown one.
  static Method parse(const std::string &name);
  //! Parses a comma-separated list of method names. \throw siftvs::Exception InvalidArgument.
  static std::vector<Method> parseList(const std::string &names);
  //! Every method, in the order of the list above.
  static std::vector<Method> all();
  //! The canonical name ("decoupled:full", ..., "points", "moments", "photometric").
  std::string name() const;
  //! Whether the method servoes on the image itself, not on correspondences (photometric).
  bool servoesOnImage() const { return scheme == FeatureScheme::Photometric; }

  //! Same scheme and controller.
  bool operator==(const Method &other) const { return scheme == other.scheme && oneToOne == other.oneToOne; }
};

/*!
  \brief \f$ \lambda \f$ of the photometric method, 1/s: the value of ViSP 3.5's example
  photometricVisualServoingWithoutVpServo.cpp (both of its stages), which configFor() gives it.
*/
constexpr double kPhotometricGain = 30.0;

//! Everything makeController() needs.
struct ControllerConfig
{
  Method method;                             //!< features and controller
  int dof = 4;                               //!< 4: (v_x, v_y, v_z, omega_z); 6: all axes
  double gain = MomentServo::kDefaultLambda; //!< \f$ \lambda \f$, 1/s (7.5: 0.3 per 40 ms period)
  //! Z*: depth of the target at the desired pose along the optical axis, m. No default: makeController() refuses
  //! a configuration without it (a guessed Z* would servo, at the wrong speed, without a word).
  double desiredDepth = 0.0;
  double maxLinear = MomentServo::kDefaultMaxLinearSpeed;   //!< twist limit, m/s (0.2)
  double maxAngular = MomentServo::kDefaultMaxAngularSpeed; //!< twist limit, rad/s (1.0)
  std::vector<double> featureGains;             //!< relative gain per feature row (SIFT-moment schemes); empty: all 1
  DepthMode depth = DepthMode::ConstantDesired; //!< depth model of the SIFT-moment schemes (the baselines use Z*)
  bool robust = false; //!< SIFT-moment schemes: trimmed means (MomentServo::setOutlierRejection)
  /*!
    SIFT-moment schemes: what f_z measures. The default is the keypoints' spread about their centroid, which
    does not move with SIFT's per-keypoint scale errors (docs/features.md, "Depth from positions"); the paper's
    own feature is ScaleMode::Mean.
  */
  ScaleMode depthFeature = ScaleMode::Spread;
  /*!
    SIFT-moment schemes: what takes over near the goal. FinalStage::Points: once the median distance of the
    correspondences to their desired positions, \f$ \operatorname{med}_i \|\mathbf x_i - \mathbf x_i^*\| \f$
    in normalized image coordinates, falls below finalStageError, point IBVS over all of them (depth Z*, the
    current points' interaction matrices) drives the camera until the run ends. The default, FinalStage::None,
    is the paper's method.
  */
  FinalStage finalStage = FinalStage::None;
  //! the hand-over threshold of FinalStage::Points, normalized image coordinates (> 0)
  double finalStageError = kDefaultFinalStageError;
  /*!
    Photometric only: the reference image, grey, taken at the desired pose (the controller keeps a copy), and the
    camera's intrinsics at its resolution (pixels; no distortion).
  */
  std::shared_ptr<const vpImage<unsigned char>> referenceImage;
  //! photometric only: the intrinsics of referenceImage and of the current images (no default: refused when unset)
  std::optional<vpCameraParameters> camera;
};

/*!
  \brief \p config for \p method, as makeController() accepts it: the ViSP baselines (points, moments,
  photometric) run as a ViSP user writes them, so the settings of the SIFT-moment schemes (the one-to-one
  controller, feature gains, a depth model other than Z*, robust means, the depth feature, a final stage) go back
  to their defaults for them; the SIFT-moment schemes keep every setting. The photometric method gets ViSP's gain,
  kPhotometricGain (set ControllerConfig::gain afterwards to tune it). The one place that says what each method takes.
*/
ControllerConfig configFor(const Method &method, ControllerConfig config);

/*!
  \brief The controller for a configuration.
  \throw siftvs::Exception InvalidArgument for a dof other than 4 or 6, a non-positive gain, depth
  or limit, DepthMode::UserPlane (no plane in a configuration), or one-to-one, feature gains, a
  depth mode other than Z*, robust means, a depth feature or a final stage other than the default on a ViSP
  baseline (a configuration that configFor() would change), and a finalStageError that is not finite and > 0;
  NotInitialized for a desiredDepth not set, and for photometric without ControllerConfig::referenceImage or
  ControllerConfig::camera; InvalidArgument for a reference image too small (see docs/photometric.md).
*/
std::unique_ptr<TwistController> makeController(const ControllerConfig &config);

/*!
  \brief A controller that runs \p servo as it is configured, every MomentServo setting included (e.g.
  a depth plane, DepthMode::UserPlane, which a ControllerConfig cannot hold); its gain() is
  \f$ \lambda \f$ times the smallest feature gain (1/s). \p servo stays the caller's and must outlive
  the controller; settings changed on it later apply from the next computeControlLaw().
*/
std::unique_ptr<TwistController> makeController(MomentServo &servo);

} // namespace siftvs::control

#endif
