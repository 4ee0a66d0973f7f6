/*!
  \file FeatureWeightedCentroid.h
  \brief f_x, f_y: the centroid of the de-rotated keypoints with dynamic weights (paper eq. 3-4,
  12, 14-16), for translations along x and y.
*/
#ifndef SIFTVS_FEATUREWEIGHTEDCENTROID_H
#define SIFTVS_FEATUREWEIGHTEDCENTROID_H

#include <algorithm>
#include <memory>
#include <utility>
#include <vector>

#include <siftvs/SiftFeature.h>

namespace siftvs
{

//! How the centroid weights are chosen.
enum class Weighting
{
  Uniform,       //!< \f$ w_i = 1/n \f$: the conventional centroid of the earlier moment controller (coupled)
  Decoupled4Dof, //!< eq. 12: f_x with \f$ \sum w_i x'_i = 0 \f$ (cancels v_z); f_y likewise with y'
  Decoupled6Dof  //!< eq. 15-16: adds \f$ \sum w_i x'_i y'_i = 0 \f$ (cancels omega_x in f_x, omega_y in f_y)
};

/*!
  \brief How the decoupled weights are scaled after the constrained minimisation.

  The raw weights \f$ w^0 \f$ sum to \f$ S = \mathrm{var}(x')/\overline{x'^2} \f$ (4DOF), not to 1.
*/
enum class WeightNormalization
{
  UnitSum,     //!< \f$ w = w^0/S \f$: an affine combination, so \f$ \partial f/\partial v_x = -1/Z \f$ like a
               //!< plain centroid whatever n is (the default; docs/features.md, "Weighted centroid")
  PrintedEq14, //!< eq. 14 as printed, \f$ w = w^0 \sum_k |w^0_k| / n \f$: the gain then scales with about 1/n
  None         //!< \f$ w = w^0 \f$
};

/*!
  \brief The weighting of a centroid and its hand-over to the plain centroid.

  The decoupled weights amplify the points' noise by about 1/S, S the raw weight sum, which falls
  towards 0 as the matched points gather far from the principal point with little spread. With
  UnitSum weights the centroid then hands over continuously to the plain (uniform) one: with
  \f$ t = (S_{start} - S)/(S_{start} - S_{end}) \f$ clamped to [0, 1] and
  \f$ \beta = t^2 (3 - 2t) \f$, \f$ e = (1-\beta)\,e_{dec} + \beta\,e_{uni} \f$: decoupled above
  handOverStart, plain below handOverEnd, and back as the set recentres. Its interaction row is exact:
  \f$ L = (1-\beta) L_{dec} + \beta L_{uni} + \beta'(S)\,(e_{uni} - e_{dec})\,L_S \f$. The other
  normalizations have no hand-over: below handOverEnd they throw DegeneratePointSet.
*/
struct CentroidSettings
{
  Weighting weighting = Weighting::Decoupled4Dof;                   //!< the constraints on the weights
  WeightNormalization normalization = WeightNormalization::UnitSum; //!< how the raw weights are scaled
  double handOverStart = 0.2; //!< raw weight sum S below which the hand-over begins (dimensionless, <= 1)
  double handOverEnd = 0.05;  //!< S below which the centroid is the plain one (> 0, <= handOverStart)
};

/*!
  \brief Weighted centroid \f$ (f_x, f_y) \f$ (dim 2, normalized units).

  The current points are first de-rotated by the orientation error (eq. 3,
  AlignedCorrespondences). Then, for each axis with its own weights,
  \f$ f_x = \sum_i w^x_i x'_i \f$ and \f$ \hat f_x = \sum_i w^x_i \hat x_i \f$, likewise for y.
  - Weighting::Uniform: the plain centroid; couples with v_z (and omega_x, omega_y) unless the
    points' centroid is at the principal point.
  - Weighting::Decoupled4Dof: \f$ \sum w^x_i x'_i = 0 \f$, \f$ \sum w^y_i y'_i = 0 \f$; the current
    value is 0 by construction and the desired value moves with the weights. On a fronto-parallel
    plane, \f$ e_x \f$ then depends on v_x only (and, through the de-rotation, its (v_x, v_y) block
    is \f$ -\rho\, R(-\Delta) \f$, not \f$ -\rho I \f$: docs/features.md, "De-rotation").
  - Weighting::Decoupled6Dof: also \f$ \sum w^x_i x'_iy'_i = 0 \f$ (cancels omega_x in f_x) and
    \f$ \sum w^y_i x'_iy'_i = 0 \f$ (cancels omega_y in f_y).
  interaction() gives the exact rows of \f$ e = s - s^* \f$, weight derivatives included.
  Normalization: WeightNormalization::UnitSum by default, so that \f$ \partial e_x/\partial v_x
  \approx -1/Z \f$ independent of n; PrintedEq14 reproduces the paper's eq. 14 literally.
*/
class FeatureWeightedCentroid : public SiftFeature
{
public:
  //! Raw weight sum below which the centroid is the plain one (or throws without UnitSum): weights ~20x 1/n.
  static constexpr double kDefaultMinWeightSum = 0.05;
  //! Raw weight sum below which the hand-over to the plain centroid begins (weights ~5x 1/n).
  static constexpr double kDefaultHandOverStart = 0.2;

  //! A zero feature of dimension 2 with the given weighting and normalization.
  explicit FeatureWeightedCentroid(Weighting weighting = Weighting::Decoupled4Dof,
                                   WeightNormalization normalization = WeightNormalization::UnitSum);
  //! A copy: settings, values, weights and pairing state.
  FeatureWeightedCentroid(const FeatureWeightedCentroid &other);
  //! Moves \p other's state in; \p other stays a valid feature.
  FeatureWeightedCentroid(FeatureWeightedCentroid &&other);
  //! Copies \p other's settings, values, weights and pairing state.
  FeatureWeightedCentroid &operator=(const FeatureWeightedCentroid &other);
  //! Moves \p other's state in; \p other stays a valid feature.
  FeatureWeightedCentroid &operator=(FeatureWeightedCentroid &&other);
  //! Frees the per-axis buffers.
  ~FeatureWeightedCentroid() override;

  /*!
    \brief Builds s and its desired pair from prepared correspondences.
    \throw siftvs::Exception TooFewCorrespondences (n < 2 for 4DOF, < 3 for 6DOF), DegeneratePointSet
    (only without UnitSum normalization: weights ill-conditioned, see setHandOver). On a throw
    neither feature changes.
  */
  void buildFrom(const AlignedCorrespondences &aligned, FeatureWeightedCentroid &desired);
  //! Prepares \p correspondences with \p depth (current camera frame), then builds s and \p desired.
  void buildFrom(const Correspondences &correspondences, const PlaneDepth &depth, FeatureWeightedCentroid &desired);

  /*!
    \brief The hand-over to the plain centroid (CentroidSettings): it begins when the raw weight sum
    S falls below \p start and is complete below \p end (dimensionless, 0 < end <= start <= 1).
    Without UnitSum normalization there is no hand-over and S < end throws DegeneratePointSet.
  */
  void setHandOver(double start, double end);
  //! The end of the hand-over (S below which the centroid is the plain one); the start stays >= it.
  void setMinWeightSum(double minWeightSum)
  {
    setHandOver(std::max(m_settings.handOverStart, minWeightSum), minWeightSum);
  }
  //! Weighting, normalization and hand-over.
  const CentroidSettings &settings() const { return m_settings; }
  //! Hand-over fractions (beta_x, beta_y) of the last build (current side): 0 decoupled, 1 plain.
  std::pair<double, double> handOverFractions() const;

  //! f_x (normalized).
  double get_x() const { return s[0]; }
  //! f_y (normalized).
  double get_y() const { return s[1]; }
  //! Weights of f_x from the last build (current side only; dimensionless, one per correspondence).
  const std::vector<double> &weightsX() const;
  //! Weights of f_y from the last build (current side only; dimensionless, one per correspondence).
  const std::vector<double> &weightsY() const;
  //! Raw weight sums (S_x, S_y) before normalization (current side only; dimensionless).
  std::pair<double, double> rawWeightSums() const;
  //! Weighting in use.
  Weighting weighting() const { return m_settings.weighting; }
  //! Normalization in use.
  WeightNormalization normalization() const { return m_settings.normalization; }
  //! Selector of f_x.
  static unsigned int selectX() { return FEATURE_LINE[0]; }
  //! Selector of f_y.
  static unsigned int selectY() { return FEATURE_LINE[1]; }

  //! vpBasicFeature: dimension and zero state.
  void init() override;
  //! Selected rows of the error's interaction matrix (current side) or of L at the desired pose (desired side), 6 columns.
  vpMatrix interaction(unsigned int select = FEATURE_ALL) override;
  //! Prints the selected values on one line.
  void print(unsigned int select = FEATURE_ALL) const override;
  //! Draws a cross at (f_x, f_y) (de-rotated frame, so the reference camera's orientation).
  void display(const vpCameraParameters &cam, const vpImage<unsigned char> &I, const vpColor &color = vpColor::green,
               unsigned int thickness = 1) const override;
  //! Draws a cross at (f_x, f_y) (de-rotated frame, so the reference camera's orientation).
  void display(const vpCameraParameters &cam, const vpImage<vpRGBa> &I, const vpColor &color = vpColor::green,
               unsigned int thickness = 1) const override;
  //! A new zero feature of the same kind (what vpServo::addFeature(s) needs).
  FeatureWeightedCentroid *duplicate() const override;

private:
  struct Impl; // the two axes and their scratch copies (src/features/FeatureWeightedCentroid.cpp)

  CentroidSettings m_settings;
  std::unique_ptr<Impl> m_impl; // allocated by every constructor, never null
};

} // namespace siftvs

#endif
