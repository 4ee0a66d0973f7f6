/*!
  \file FeatureLineDistortion.h
  \brief f_alpha, f_beta: perspective distortion of the lines between keypoint pairs (paper eq. 5-6),
  for rotations about the camera x and y axes.
*/
#ifndef SIFTVS_FEATURELINEDISTORTION_H
#define SIFTVS_FEATURELINEDISTORTION_H

#include <cstddef>
#include <memory>

#include <siftvs/SiftFeature.h>

namespace siftvs
{

namespace detail
{
struct FeatureAccess; // siftvs's own tests' access to the internals (src/features, not installed)
} // namespace detail

/*!
  \brief Line distortion \f$ (f_\alpha, f_\beta) \f$ (dim 2, normalized units).

  \f$ f_\alpha \f$ weights each line length \f$ \ell_{ij} \f$ (de-rotated current points) by
  \f$ -(\hat y_i + \hat y_j) \f$, \f$ f_\beta \f$ by \f$ -(\hat x_i + \hat x_j) \f$, both normalized
  by the total length (docs/features.md, "Line distortion"); a rotation about x stretches the lines on
  one side of the principal row and shrinks those on the other. The desired values use the desired points. Their
  sensitivity is small (second-order perspective, about 0.02 against 3 for the centroid at 0.3 m):
  these are the noisiest features.

  The sums run over about \f$ n k \f$ pairs chosen from the desired keypoints only (a hash ring
  of the reference keypoints; k = setPairsPerKeypoint(), all pairs when \f$ n \le 2k+1 \f$), the
  same pairs for s and s*. Cost O(n k) per build.
  \throw from buildFrom: TooFewCorrespondences (n < 3), DegeneratePointSet (coincident or collinear
  current points: lines along one direction carry no information about the other rotation).
*/
class FeatureLineDistortion : public SiftFeature
{
public:
  //! Smallest eigenvalue ratio of the current points' covariance accepted by default.
  static constexpr double kDefaultMinEigenRatio = 1e-4;
  //! setPairsPerKeypoint() value meaning all n(n-1)/2 pairs (the paper's moments, O(n^2)).
  static constexpr std::size_t kAllPairs = 0;
  /*!
    \brief Default k: 16 pairs per keypoint. Measured (docs/features.md, n = 300 and 1000): the noise of
    \f$ f_\alpha, f_\beta \f$ is at most 7 % above all pairs' under keypoint noise and 12 % above under
    a changing match set (k = 8: 10 % and 22 %), the 6DOF loops take the same iterations; at n = 1000
    it uses 3.2 % of the pairs.
  */
  static constexpr std::size_t kDefaultPairsPerKeypoint = 16;

  //! A zero feature of dimension 2.
  FeatureLineDistortion();
  //! A copy: k, values, pairs and pairing state.
  FeatureLineDistortion(const FeatureLineDistortion &other);
  //! Moves \p other's state in; \p other stays a valid feature.
  FeatureLineDistortion(FeatureLineDistortion &&other);
  //! Copies \p other's k, values, pairs and pairing state.
  FeatureLineDistortion &operator=(const FeatureLineDistortion &other);
  //! Moves \p other's state in; \p other stays a valid feature.
  FeatureLineDistortion &operator=(FeatureLineDistortion &&other);
  //! Frees the pair buffers.
  ~FeatureLineDistortion() override;

  /*!
    \brief Number of pairs per keypoint k (dimensionless): the sums run over about \f$ n k \f$ pairs,
    each keypoint paired with its k successors on a hash ring of the reference keypoints (so it appears
    in 2k pairs); all \f$ n(n-1)/2 \f$ pairs when \f$ n \le 2k+1 \f$ or k = kAllPairs (0).
    Default kDefaultPairsPerKeypoint. buildFrom() gives the desired feature the current feature's k,
    so that its own interaction() uses the same pairs.
    \param k >= 1, or kAllPairs.
  */
  void setPairsPerKeypoint(std::size_t k);
  //! k, see setPairsPerKeypoint().
  std::size_t pairsPerKeypoint() const;

  //! Builds s and its desired pair from prepared correspondences (\p desired takes this feature's k).
  void buildFrom(const AlignedCorrespondences &aligned, FeatureLineDistortion &desired);
  //! Prepares \p correspondences with \p depth (current camera frame), then builds s and \p desired.
  void buildFrom(const Correspondences &correspondences, const PlaneDepth &depth, FeatureLineDistortion &desired);

  //! f_alpha (normalized).
  double get_alpha() const { return s[0]; }
  //! f_beta (normalized).
  double get_beta() const { return s[1]; }
  //! Selector of f_alpha.
  static unsigned int selectAlpha() { return FEATURE_LINE[0]; }
  //! Selector of f_beta.
  static unsigned int selectBeta() { return FEATURE_LINE[1]; }

  //! vpBasicFeature: dimension and zero state.
  void init() override;
  //! Selected rows of the error's interaction matrix (current side) or of L at the desired pose (desired side), 6 columns.
  vpMatrix interaction(unsigned int select = FEATURE_ALL) override;
  //! Prints the selected values on one line.
  void print(unsigned int select = FEATURE_ALL) const override;
  //! Draws two bars from the principal point, along y for f_alpha and x for f_beta, of length |f| (scaled).
  void display(const vpCameraParameters &cam, const vpImage<unsigned char> &I, const vpColor &color = vpColor::green,
               unsigned int thickness = 1) const override;
  //! Draws two bars from the principal point, along y for f_alpha and x for f_beta, of length |f| (scaled).
  void display(const vpCameraParameters &cam, const vpImage<vpRGBa> &I, const vpColor &color = vpColor::green,
               unsigned int thickness = 1) const override;
  //! A new zero feature of the same kind and pair count k (what vpServo::addFeature(s) needs).
  FeatureLineDistortion *duplicate() const override;

private:
  friend struct detail::FeatureAccess; // the tests read the pairs of the last build (src/features/FeatureAccess.h)
  struct Impl;                         // the moments and their pairs (src/features/FeatureLineDistortion.cpp)

  //! Checks the count and the spread of the current points.
  static void checkPoints(const AlignedCorrespondences &aligned);

  std::unique_ptr<Impl> m_impl; // allocated by every constructor, never null
};

} // namespace siftvs

#endif
