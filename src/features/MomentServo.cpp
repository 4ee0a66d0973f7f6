#include <siftvs/MomentServo.h>

#include <chrono>
#include <cmath>
#include <string>

#include <Eigen/LU>
#include <Eigen/SVD>

#include <siftvs/Exception.h>
#include <siftvs/TwistLimits.h>

#include "CorrespondenceChecks.h"
#include "KeypointKinematics.h"
#include "OutlierRejection.h"
#include "ScaleDepth.h"

#include "Numeric.h"

namespace siftvs
{
namespace
{

// the decoupling weights of a scheme
Weighting weightingOf(Scheme scheme)
{
  switch (scheme) {
  case Scheme::Decoupled4Dof:
    return Weighting::Decoupled4Dof;
  case Scheme::Decoupled6Dof:
    return Weighting::Decoupled6Dof;
  default:
    return Weighting::Uniform;
  }
}


// true for the 6DOF schemes
bool isSixDof(Scheme scheme) { return scheme == Scheme::Coupled6Dof || scheme == Scheme::Decoupled6Dof; }


// the rows of the stacked error, in order: 4DOF controls (v_x, v_y, v_z, omega_z), 6DOF all axes
constexpr std::array<FeatureRow, 4> kRows4Dof = {{{FeatureKind::Centroid, 0, "f_x", false, 0},
                                                  {FeatureKind::Centroid, 1, "f_y", false, 1},
                                                  {FeatureKind::Scale, 0, "f_z", false, 2},
                                                  {FeatureKind::Orientation, 0, "f_gamma", true, 5}}};
constexpr std::array<FeatureRow, 6> kRows6Dof = {{{FeatureKind::Centroid, 0, "f_x", false, 0},
                                                  {FeatureKind::Centroid, 1, "f_y", false, 1},
                                                  {FeatureKind::Scale, 0, "f_z", false, 2},
                                                  {FeatureKind::Distortion, 0, "f_alpha", false, 3},
                                                  {FeatureKind::Distortion, 1, "f_beta", false, 4},
                                                  {FeatureKind::Orientation, 0, "f_gamma", true, 5}}};


// Everything one call builds. Two sets: a call builds into the other one and commits by
// switching, so a call that throws leaves the last good set (and allocates nothing once warm).
struct FeatureSet
{
  AlignedCorrespondences aligned;
  FeatureWeightedCentroid centroid, centroidStar;
  FeatureMeanScale scale, scaleStar;
  FeatureLineDistortion distortion, distortionStar;
  FeatureMeanOrientation orientation, orientationStar;
};


// the name in MomentServo's error messages
constexpr const char *kWho = "MomentServo";


// the current (or desired) feature of a set that a row reads
const SiftFeature &featureOf(const FeatureSet &set, FeatureKind kind, bool desired)
{
  switch (kind) {
  case FeatureKind::Centroid:
    return desired ? set.centroidStar : set.centroid;
  case FeatureKind::Scale:
    return desired ? set.scaleStar : set.scale;
  case FeatureKind::Distortion:
    return desired ? set.distortionStar : set.distortion;
  case FeatureKind::Orientation:
    break;
  }
  return desired ? set.orientationStar : set.orientation;
}

} // namespace


// MomentServo's state and its work; the public class forwards to it. Copies and moves are member-wise.
class MomentServo::Impl
{
public:
  Impl(Scheme scheme, Controller controller);

  // MomentServo's functions of the same names
  void setLambda(double lambda);
  void setFeatureGains(const vpColVector &gains);
  void setDesiredDepth(double Zstar);
  void setVelocityLimits(double maxLinear, double maxAngular);
  void setScaleMode(ScaleMode mode);
  void setWeightNormalization(WeightNormalization normalization);
  void setCentroidHandOver(double start, double end);
  void setMinWeightSum(double minWeightSum);
  void setLineDistortionPairsPerKeypoint(std::size_t k);
  const vpColVector &computeControlLaw(const Correspondences &correspondences);
  vpMatrix interaction() const;
  const FeatureRow &row(unsigned int k) const;
  std::vector<std::string> featureNames() const;

  // the square interaction block of the controlled axes and a vector over them (at most 6, on the stack)
  using ControlledBlock = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 6, 6>;
  using ControlledVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 6, 1>;

  // depth plane for this call
  PlaneDepth depthFor(const Correspondences &correspondences);
  // computeControlLaw()'s steps
  void buildFeatures(FeatureSet &f, const Correspondences &used, const PlaneDepth &depth) const;
  void stackRows(const FeatureSet &f, Eigen::Matrix<double, 6, 1> &e, Eigen::Matrix<double, 6, 6> &L,
                 ControlledBlock &Lc) const;
  ControlledVector controlledTwist(const ControlledBlock &Lc, const ControlledVector &e) const;
  void commit(const Eigen::Matrix<double, 6, 1> &e, const Eigen::Matrix<double, 6, 6> &L, const Twist &v,
              bool saturated, const PlaneDepth &depth);
  // the one-to-one controller's twist on the controlled axes from the square L and the error
  ControlledVector oneToOneTwist(const ControlledBlock &Lc, const ControlledVector &e) const;

  Scheme m_scheme;
  Controller m_controller;
  unsigned int m_dimension;
  double m_lambda = kDefaultLambda;
  Eigen::Matrix<double, 6, 1> m_featureGains = Eigen::Matrix<double, 6, 1>::Ones();
  double m_Zstar = 0.3;
  DepthMode m_depthMode = DepthMode::ConstantDesired;
  ScaleDepthEstimator m_scaleDepth;
  OutlierRejection m_rejection;
  bool m_rejectOutliers = false;
  std::size_t m_lastRejected = 0;
  PlaneDepth m_userPlane = PlaneDepth::constant(0.3);
  bool m_userPlaneSet = false;
  double m_maxLinear = kDefaultMaxLinearSpeed;
  double m_maxAngular = kDefaultMaxAngularSpeed;
  double m_handOverStart = FeatureWeightedCentroid::kDefaultHandOverStart;
  double m_handOverEnd = FeatureWeightedCentroid::kDefaultMinWeightSum;

  std::array<FeatureSet, 2> m_sets;
  std::size_t m_committed = 0;

  Eigen::Matrix<double, 6, 6> m_L = Eigen::Matrix<double, 6, 6>::Zero();
  vpColVector m_errorOut;                    // error(), dimension() rows
  vpColVector m_twist = vpColVector(6, 0.0); // velocity(), returned by computeControlLaw()
  bool m_saturated = false;
  double m_lastDepth = 0.0;
  PlaneDepth m_lastPlane;
  double m_featuresMs = 0.0;
  double m_controlMs = 0.0;
};


// a servo with default gain, depth and limits
MomentServo::Impl::Impl(Scheme scheme, Controller controller)
  : m_scheme(scheme), m_controller(controller), m_dimension(isSixDof(scheme) ? 6u : 4u), m_errorOut(m_dimension, 0.0)
{
  setWeightNormalization(WeightNormalization::UnitSum);
}


// gain in 1/s
void MomentServo::Impl::setLambda(double lambda)
{
  if (!detail::isPositiveFinite(lambda)) {
    throw Exception(Exception::Code::InvalidArgument, "MomentServo::setLambda: the gain must be finite and > 0");
  }
  m_lambda = lambda;
}


// per-row gains (the diagonal of K)
void MomentServo::Impl::setFeatureGains(const vpColVector &gains)
{
  if (gains.size() != m_dimension) {
    throw Exception(Exception::Code::InvalidArgument, "MomentServo::setFeatureGains: needs one gain per feature row");
  }
  for (unsigned int k = 0; k < m_dimension; ++k) {
    if (!detail::isPositiveFinite(gains[k])) {
      throw Exception(Exception::Code::InvalidArgument, "MomentServo::setFeatureGains: gains must be finite and > 0");
    }
    m_featureGains[k] = gains[k];
  }
}


// desired depth in m
void MomentServo::Impl::setDesiredDepth(double Zstar)
{
  if (!detail::isPositiveFinite(Zstar)) {
    throw Exception(Exception::Code::InvalidArgument, "MomentServo::setDesiredDepth: Z* must be finite and > 0 m");
  }
  m_Zstar = Zstar;
}


// speed limits in m/s and rad/s
void MomentServo::Impl::setVelocityLimits(double maxLinear, double maxAngular)
{
  if (!(maxLinear > 0.0) || !(maxAngular > 0.0)) {
    throw Exception(Exception::Code::InvalidArgument, "MomentServo::setVelocityLimits: limits must be > 0");
  }
  m_maxLinear = maxLinear;
  m_maxAngular = maxAngular;
}


// f_z averaging mode for both sides
void MomentServo::Impl::setScaleMode(ScaleMode mode)
{
  for (FeatureSet &set : m_sets) {
    set.scale = FeatureMeanScale(mode);
    set.scaleStar = FeatureMeanScale(mode);
  }
}


// weight normalization of the centroid
void MomentServo::Impl::setWeightNormalization(WeightNormalization normalization)
{
  for (FeatureSet &set : m_sets) {
    set.centroid = FeatureWeightedCentroid(weightingOf(m_scheme), normalization);
    set.centroidStar = FeatureWeightedCentroid(weightingOf(m_scheme), normalization);
    set.centroid.setHandOver(m_handOverStart, m_handOverEnd);
    set.centroidStar.setHandOver(m_handOverStart, m_handOverEnd);
  }
}


// the centroid's hand-over to the plain centroid, both sides
void MomentServo::Impl::setCentroidHandOver(double start, double end)
{
  if (!(end > 0.0 && end <= 1.0) || !(start >= end && start <= 1.0)) {
    throw Exception(Exception::Code::InvalidArgument,
                    "MomentServo::setCentroidHandOver: needs 0 < end <= start <= 1 (raw weight sums)");
  }
  m_handOverStart = start;
  m_handOverEnd = end;
  for (FeatureSet &set : m_sets) {
    set.centroid.setHandOver(start, end);
    set.centroidStar.setHandOver(start, end);
  }
}


// the end of the hand-over (the start kept >= it)
void MomentServo::Impl::setMinWeightSum(double minWeightSum)
{
  if (!(minWeightSum > 0.0 && minWeightSum < m_handOverStart)) {
    throw Exception(Exception::Code::InvalidArgument,
                    "MomentServo::setMinWeightSum: must lie in (0, " + std::to_string(m_handOverStart) +
                        "), below the hand-over's start (a band, not a step: setCentroidHandOver moves both)");
  }
  setCentroidHandOver(m_handOverStart, minWeightSum);
}


// line-distortion partners per keypoint, both sides
void MomentServo::Impl::setLineDistortionPairsPerKeypoint(std::size_t k)
{
  for (FeatureSet &set : m_sets) {
    set.distortion.setPairsPerKeypoint(k);
    set.distortionStar.setPairsPerKeypoint(k);
  }
}


// 4 in 4DOF (two more than the 2 the 4DOF weights need), 5 in 6DOF (line distortion needs 3)
std::size_t MomentServo::minimumCorrespondences(Scheme scheme) { return isSixDof(scheme) ? 5 : 4; }


// the depth plane for this call
PlaneDepth MomentServo::Impl::depthFor(const Correspondences &correspondences)
{
  switch (m_depthMode) {
  case DepthMode::ConstantDesired:
    return PlaneDepth::constant(m_Zstar);
  case DepthMode::ScaleRatio:
    return m_scaleDepth.constant(correspondences, m_Zstar);
  case DepthMode::ScalePlane:
    return m_scaleDepth.plane(correspondences, m_Zstar);
  case DepthMode::UserPlane:
    if (!m_userPlaneSet) {
      throw Exception(Exception::Code::NotInitialized, "MomentServo: DepthMode::UserPlane needs setDepthPlane()");
    }
    return m_userPlane;
  }
  return PlaneDepth::constant(m_Zstar);
}


// The paper's one gain per axis. The features live in the de-rotated (reference-aligned) frame:
// the (v_x, v_y) block of (f_x, f_y) is -rho R(-Delta), and in 6DOF the (omega_x, omega_y) block of
// (f_alpha, f_beta) is D R(-Delta) with D nearly diagonal: the same rotation, because de-rotating the
// image turns the tilt rates with it. Each 2x2 block is inverted, which is one gain per axis in the
// reference frame with the twist expressed in the current camera frame (docs/features.md); the
// other rows (f_z, f_gamma) use their diagonal element.
Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 6, 1>
MomentServo::Impl::oneToOneTwist(const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 6, 6> &Lc,
                                 const Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 6, 1> &e) const
{
  const char *who = "MomentServo: one-to-one controller";
  const unsigned int d = m_dimension;
  Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 6, 1> vc(d);
  const auto invertBlock = [&](unsigned int k, const char *name) {
    const Eigen::Matrix2d B = Lc.block<2, 2>(k, k);
    if (!(std::abs(B.determinant()) > 1e-12 * B.squaredNorm())) {
      throw Exception(Exception::Code::DegeneratePointSet, std::string(who) + ": singular " + name + " block");
    }
    vc.segment<2>(k) = -m_lambda * B.inverse() * m_featureGains.segment<2>(k).cwiseProduct(e.segment<2>(k));
  };
  invertBlock(0, "(v_x, v_y)");
  const bool six = d == 6;
  if (six) {
    invertBlock(3, "(omega_x, omega_y)");
  }
  for (unsigned int k : {2u, d - 1}) {
    if (!(std::abs(Lc(k, k)) > 1e-12)) {
      throw Exception(Exception::Code::DegeneratePointSet,
                      std::string(who) + ": the " + (k == 2 ? "mean scale's v_z" : "mean orientation's omega_z") +
                          " element of L is zero: the one-to-one gain is undefined");
    }
    vc[k] = -m_lambda * m_featureGains[k] * e[k] / Lc(k, k);
  }
  return vc;
}


// the row table of the scheme
const FeatureRow &MomentServo::Impl::row(unsigned int k) const
{
  if (k >= m_dimension) {
    throw Exception(Exception::Code::InvalidArgument,
                    "MomentServo::row: index " + std::to_string(k) + " >= " + std::to_string(m_dimension));
  }
  return isSixDof(m_scheme) ? kRows6Dof[k] : kRows4Dof[k];
}


// names of the rows, for logs
std::vector<std::string> MomentServo::Impl::featureNames() const
{
  std::vector<std::string> names;
  for (unsigned int k = 0; k < m_dimension; ++k) {
    names.emplace_back(row(k).name);
  }
  return names;
}


// features, stacked error and interaction, then the twist; the state changes only once nothing can throw
const vpColVector &MomentServo::Impl::computeControlLaw(const Correspondences &correspondences)
{
  const auto start = std::chrono::steady_clock::now();
  const Correspondences &used = m_rejectOutliers ? m_rejection.filter(correspondences) : correspondences;
  checkCount(used, minimumCorrespondences(m_scheme), kWho); // the values are checked once, in build()
  const PlaneDepth depth = depthFor(used);
  FeatureSet &f = m_sets[1 - m_committed]; // committed below only if nothing throws
  buildFeatures(f, used, depth);

  Eigen::Matrix<double, 6, 1> e;
  Eigen::Matrix<double, 6, 6> L;
  ControlledBlock Lc(m_dimension, m_dimension);
  stackRows(f, e, L, Lc);
  const auto featuresDone = std::chrono::steady_clock::now();
  if (!Lc.allFinite() || !e.allFinite()) {
    throw Exception(Exception::Code::InvalidValue, std::string(kWho) + ": non-finite error or interaction matrix");
  }
  const ControlledVector vc = controlledTwist(Lc, e.head(m_dimension));
  Twist v = Twist::Zero();
  for (unsigned int k = 0; k < m_dimension; ++k) {
    v[row(k).axis] = vc[k];
  }
  const double factor = saturateTwist(v, m_maxLinear, m_maxAngular); // direction kept; throws on NaN

  commit(e, L, v, factor < 1.0, depth); // nothing below throws
  const auto done = std::chrono::steady_clock::now();
  m_featuresMs = std::chrono::duration<double, std::milli>(featuresDone - start).count();
  m_controlMs = std::chrono::duration<double, std::milli>(done - featuresDone).count();
  return m_twist;
}


// the aligned correspondences and every feature of the scheme, current and desired
void MomentServo::Impl::buildFeatures(FeatureSet &f, const Correspondences &used, const PlaneDepth &depth) const
{
  f.aligned.build(used, depth);
  checkSpread(f.aligned, FeatureLineDistortion::kDefaultMinEigenRatio, kWho);
  f.centroid.buildFrom(f.aligned, f.centroidStar);
  f.scale.buildFrom(f.aligned, f.scaleStar);
  f.orientation.buildFrom(f.aligned, f.orientationStar);
  if (isSixDof(m_scheme)) {
    f.distortion.buildFrom(f.aligned, f.distortionStar);
  }
}


// error and interaction rows from the row table; Lc: the square block of the controlled axes
void MomentServo::Impl::stackRows(const FeatureSet &f, Eigen::Matrix<double, 6, 1> &e, Eigen::Matrix<double, 6, 6> &L,
                                  ControlledBlock &Lc) const
{
  const unsigned int d = m_dimension;
  e.setZero();
  L.setZero();
  for (unsigned int k = 0; k < d; ++k) {
    const FeatureRow &r = row(k);
    const SiftFeature &current = featureOf(f, r.feature, false);
    const double difference = current[r.component] - featureOf(f, r.feature, true)[r.component];
    e[k] = r.angular ? wrapAngle(difference) : difference;
    L.row(k) = current.errorInteractionRow(r.component);
  }
  for (unsigned int j = 0; j < d; ++j) {
    Lc.col(j) = L.col(row(j).axis).head(d);
  }
}


// the full controller's -lambda Lc^+ G e (refusing a singular Lc), or the one-to-one controller's twist
MomentServo::Impl::ControlledVector MomentServo::Impl::controlledTwist(const ControlledBlock &Lc,
                                                                       const ControlledVector &e) const
{
  if (m_controller != Controller::FullInteraction) {
    return oneToOneTwist(Lc, e);
  }
  const unsigned int d = m_dimension;
  Eigen::JacobiSVD<ControlledBlock> svd(Lc, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const auto &sv = svd.singularValues();
  if (!(sv[d - 1] > kMinConditionRatio * sv[0])) {
    throw Exception(Exception::Code::DegeneratePointSet,
                    std::string(kWho) + ": the interaction matrix is singular (ratio of singular values " +
                        std::to_string(sv[d - 1] / sv[0]) + ")");
  }
  return -m_lambda * svd.solve(m_featureGains.head(d).cwiseProduct(e));
}


// the iteration's results become the state
void MomentServo::Impl::commit(const Eigen::Matrix<double, 6, 1> &e, const Eigen::Matrix<double, 6, 6> &L,
                               const Twist &v, bool saturated, const PlaneDepth &depth)
{
  m_committed = 1 - m_committed;
  m_L = L;
  detail::copyComponents(m_errorOut, e, m_dimension);
  detail::copyComponents(m_twist, v);
  m_saturated = saturated;
  m_lastDepth = 1.0 / depth.C;
  m_lastPlane = depth;
  m_lastRejected = m_rejectOutliers ? m_rejection.rejected() : 0;
}


// the last interaction matrix, 4x6 or 6x6
vpMatrix MomentServo::Impl::interaction() const
{
  vpMatrix L(m_dimension, 6);
  for (unsigned int k = 0; k < m_dimension; ++k) {
    for (unsigned int j = 0; j < 6; ++j) {
      L[k][j] = m_L(k, j);
    }
  }
  return L;
}


// MomentServo itself forwards to its Impl; a servo for scheme and controller
MomentServo::MomentServo(Scheme scheme, Controller controller) : m_impl(std::make_unique<Impl>(scheme, controller)) {}


// a member-wise copy, the Impl deep-copied
MomentServo::MomentServo(const MomentServo &other) : m_impl(std::make_unique<Impl>(*other.m_impl)) {}


// a new Impl moved into, so that other keeps a (moved-from) Impl and stays usable
MomentServo::MomentServo(MomentServo &&other) : m_impl(std::make_unique<Impl>(std::move(*other.m_impl))) {}


// member-wise, into the existing Impl
MomentServo &MomentServo::operator=(const MomentServo &other)
{
  *m_impl = *other.m_impl;
  return *this;
}


// member-wise, into the existing Impl
MomentServo &MomentServo::operator=(MomentServo &&other)
{
  *m_impl = std::move(*other.m_impl);
  return *this;
}


// frees the Impl
MomentServo::~MomentServo() = default;


void MomentServo::setLambda(double lambda) { m_impl->setLambda(lambda); }


void MomentServo::setFeatureGains(const vpColVector &gains) { m_impl->setFeatureGains(gains); }


void MomentServo::setDesiredDepth(double Zstar) { m_impl->setDesiredDepth(Zstar); }


void MomentServo::setDepthMode(DepthMode mode) { m_impl->m_depthMode = mode; }


void MomentServo::setDepthPlane(const PlaneDepth &plane)
{
  m_impl->m_userPlane = plane;
  m_impl->m_userPlaneSet = true;
}


void MomentServo::setVelocityLimits(double maxLinear, double maxAngular)
{
  m_impl->setVelocityLimits(maxLinear, maxAngular);
}


void MomentServo::setScaleMode(ScaleMode mode) { m_impl->setScaleMode(mode); }


void MomentServo::setWeightNormalization(WeightNormalization normalization)
{
  m_impl->setWeightNormalization(normalization);
}


void MomentServo::setOutlierRejection(bool enabled) { m_impl->m_rejectOutliers = enabled; }


std::size_t MomentServo::lastRejected() const { return m_impl->m_lastRejected; }


void MomentServo::setCentroidHandOver(double start, double end) { m_impl->setCentroidHandOver(start, end); }


void MomentServo::setMinWeightSum(double minWeightSum) { m_impl->setMinWeightSum(minWeightSum); }


void MomentServo::setLineDistortionPairsPerKeypoint(std::size_t k) { m_impl->setLineDistortionPairsPerKeypoint(k); }


const vpColVector &MomentServo::computeControlLaw(const Correspondences &correspondences)
{
  return m_impl->computeControlLaw(correspondences);
}


const vpColVector &MomentServo::error() const { return m_impl->m_errorOut; }


vpMatrix MomentServo::interaction() const { return m_impl->interaction(); }


const vpColVector &MomentServo::velocity() const { return m_impl->m_twist; }


const FeatureRow &MomentServo::row(unsigned int k) const { return m_impl->row(k); }


std::vector<std::string> MomentServo::featureNames() const { return m_impl->featureNames(); }


double MomentServo::lambda() const { return m_impl->m_lambda; }


double MomentServo::minFeatureGain() const { return m_impl->m_featureGains.head(m_impl->m_dimension).minCoeff(); }


bool MomentServo::velocitySaturated() const { return m_impl->m_saturated; }


std::pair<double, double> MomentServo::lastTimings() const { return {m_impl->m_featuresMs, m_impl->m_controlMs}; }


double MomentServo::lastDepth() const { return m_impl->m_lastDepth; }


const PlaneDepth &MomentServo::lastDepthPlane() const { return m_impl->m_lastPlane; }


unsigned int MomentServo::dimension() const { return m_impl->m_dimension; }


const FeatureWeightedCentroid &MomentServo::centroid() const { return m_impl->m_sets[m_impl->m_committed].centroid; }


Scheme MomentServo::scheme() const { return m_impl->m_scheme; }


Controller MomentServo::controller() const { return m_impl->m_controller; }

} // namespace siftvs
