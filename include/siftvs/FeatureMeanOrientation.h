/*!
  \file FeatureMeanOrientation.h
  \brief f_gamma: the mean keypoint orientation (paper eq. 2), for rotation about the optical axis.
*/
#ifndef SIFTVS_FEATUREMEANORIENTATION_H
#define SIFTVS_FEATUREMEANORIENTATION_H

#include <siftvs/SiftFeature.h>

namespace siftvs
{

/*!
  \brief Mean orientation \f$ f_\gamma \f$ (dim 1, rad).

  Current: \f$ s = \bar{\hat\varphi} + \Delta \f$, desired: \f$ s^* = \bar{\hat\varphi} \f$, with
  \f$ \bar{\hat\varphi} \f$ the circular mean of the desired orientations and \f$ \Delta \f$ the
  wrap-safe mean orientation difference of AlignedCorrespondences. The error is wrapped into
  (-pi, pi]: \f$ e = \Delta \f$.

  Interaction: \f$ L = \frac1n\sum_i L_{\varphi_i} \f$ (docs/features.md, "Keypoint attributes"), about
  \f$ [0, 0, 0, \epsilon, \epsilon, -1] \f$: a camera rotation \f$ \omega_z > 0 \f$ turns the keypoints
  by \f$ -\omega_z \f$; perspective adds small \f$ \omega_x, \omega_y \f$ (and, on tilted planes,
  translation) terms.

  \code
  siftvs::FeatureMeanOrientation s_gamma, s_gamma_star;
  s_gamma.buildFrom(correspondences, siftvs::PlaneDepth::constant(0.3), s_gamma_star);
  task.addFeature(s_gamma, s_gamma_star);
  \endcode
*/
class FeatureMeanOrientation : public SiftFeature
{
public:
  //! A zero feature of dimension 1.
  FeatureMeanOrientation();

  //! Builds s and its desired pair from prepared correspondences. \throw siftvs::Exception as AlignedCorrespondences.
  void buildFrom(const AlignedCorrespondences &aligned, FeatureMeanOrientation &desired);
  //! Prepares \p correspondences with \p depth (current camera frame), then builds s and \p desired.
  void buildFrom(const Correspondences &correspondences, const PlaneDepth &depth, FeatureMeanOrientation &desired);

  //! Mean orientation (rad).
  double get_gamma() const { return s[0]; }
  //! Selector of the only row.
  static unsigned int selectGamma() { return FEATURE_LINE[0]; }

  //! vpBasicFeature: dimension and zero state.
  void init() override;
  //! Selected rows of the error's interaction matrix (current side) or of L at the desired pose (desired side), 6 columns.
  vpMatrix interaction(unsigned int select = FEATURE_ALL) override;
  //! Prints the selected values on one line.
  void print(unsigned int select = FEATURE_ALL) const override;
  //! Draws an arrow from the principal point along the mean orientation.
  void display(const vpCameraParameters &cam, const vpImage<unsigned char> &I, const vpColor &color = vpColor::green,
               unsigned int thickness = 1) const override;
  //! Draws an arrow from the principal point along the mean orientation.
  void display(const vpCameraParameters &cam, const vpImage<vpRGBa> &I, const vpColor &color = vpColor::green,
               unsigned int thickness = 1) const override;
  //! A new zero feature of the same kind (what vpServo::addFeature(s) needs).
  FeatureMeanOrientation *duplicate() const override;

protected:
  unsigned int angularRows() const override { return 1u; }
};

} // namespace siftvs

#endif
