/*!
  \file FeatureLineDistortion.h
  \brief f_alpha, f_beta: perspective distortion of the lines between keypoint pairs (paper eq. 5-6),
  for rotations about the camera x and y axes.
*/
#ifndef SIFTVS_FEATURELINEDISTORTION_H
#define SIFTVS_FEATURELINEDISTORTION_H

#include <siftvs/LineDistortionMoments.h>
#include <siftvs/SiftFeature.h>

namespace siftvs
{

/*!
  \brief Line distortion \f$ (f_\alpha, f_\beta) \f$ (dim 2, normalized units).

  \f$ f_\alpha \f$ weights each line length \f$ \ell_{ij} \f$ (de-rotated current points) by
  \f$ -(\hat y_i + \hat y_j) \f$, \f$ f_\beta \f$ by \f$ -(\hat x_i + \hat x_j) \f$, both normalized
  by the total length (LineDistortionMoments); a rotation about x stretches the lines on one side of
  the principal row and shrinks those on the other. The desired values use the desired points. Their
  sensitivity is small (second-order perspective, about 0.02 against 3 for the centroid at 0.3 m):
  these are the noisiest features. Cost O(n^2) per build.
  \throw from buildFrom: TooFewCorrespondences (n < 3), DegeneratePointSet (coincident or collinear
  current points: lines along one direction carry no information about the other rotation).
*/
class FeatureLineDistortion : public SiftFeature
{
public:
  //! Smallest eigenvalue ratio of the current points' covariance accepted by default.
  static constexpr double kDefaultMinEigenRatio = 1e-4;

  //! A zero feature of dimension 2.
  FeatureLineDistortion();

  //! Builds s and its desired pair from prepared correspondences.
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

  void init() override;
  vpMatrix interaction(unsigned int select = FEATURE_ALL) override;
  void print(unsigned int select = FEATURE_ALL) const override;
  //! Draws two bars from the principal point, along y for f_alpha and x for f_beta, of length |f| (scaled).
  void display(const vpCameraParameters &cam, const vpImage<unsigned char> &I, const vpColor &color = vpColor::green,
               unsigned int thickness = 1) const override;
  //! Draws two bars from the principal point, along y for f_alpha and x for f_beta, of length |f| (scaled).
  void display(const vpCameraParameters &cam, const vpImage<vpRGBa> &I, const vpColor &color = vpColor::green,
               unsigned int thickness = 1) const override;
  FeatureLineDistortion *duplicate() const override;

private:
  //! Checks the count and the spread of the current points.
  static void checkPoints(const AlignedCorrespondences &aligned);

  LineDistortionMoments m_moments;
};

} // namespace siftvs

#endif
