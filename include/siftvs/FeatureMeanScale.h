/*!
  \file FeatureMeanScale.h
  \brief f_z: the mean keypoint scale (paper eq. 2), or the spread of the keypoints' positions, for
  translation along the optical axis.
*/
#ifndef SIFTVS_FEATUREMEANSCALE_H
#define SIFTVS_FEATUREMEANSCALE_H

#include <siftvs/EnumNames.h>
#include <siftvs/SiftFeature.h>

namespace siftvs
{

//! What f_z measures of the set's size in the image.
enum class ScaleMode
{
  Mean,    //!< \f$ f_z = \frac1n\sum\sigma_i \f$ (the paper); \f$ \partial f_z/\partial v_z = \bar\sigma/Z \f$
  LogMean, //!< \f$ f_z = \frac1n\sum\ln\sigma_i \f$; \f$ \partial f_z/\partial v_z = 1/Z \f$, whatever the scales
  /*!
    \f$ f_z = \frac12\ln\big(\frac1n\sum\|\mathbf p_i - \bar{\mathbf p}\|^2\big) \f$: the log of the
    positions' rms distance to their centroid; \f$ \partial f_z/\partial v_z = 1/Z \f$ on a
    fronto-parallel plane. It reads depth from positions, which SIFT measures to ~0.15 px, instead of
    scales, whose estimates stick near the reference view (docs/features.md, "Depth from positions").
  */
  Spread
};

//! The names of ScaleMode, as `--depth-feature` takes them and the logs write them.
template <>
struct EnumNames<ScaleMode>
{
  static constexpr const char *what = "depth feature"; //!< for error messages
  static constexpr std::array<EnumName<ScaleMode>, 3> table = {{{ScaleMode::Mean, "scale"},
                                                                {ScaleMode::LogMean, "log-scale"},
                                                                {ScaleMode::Spread, "spread"}}}; //!< one name each
};

/*!
  \brief Mean scale \f$ f_z \f$ (dim 1; normalized units, or their log).

  Current \f$ s = \frac1n\sum_i \sigma_i \f$, desired \f$ s^* = \frac1n\sum_i\hat\sigma_i \f$ over the
  same correspondences. With the blob model \f$ \sigma = S/Z \f$ (docs/features.md, "Keypoint attributes"):
  \f$ L = \frac1n\sum_i \sigma_i\,[0,\ 0,\ \rho_i,\ y_i,\ -x_i,\ 0] \f$ (Mean) or the same without the
  factor \f$ \sigma_i \f$ (LogMean). Moving towards the target (v_z > 0) increases the scales.
  Spread: \f$ L = \frac{1}{n\,m_2}\sum_i (\mathbf p_i - \bar{\mathbf p})^\top L_{\mathbf p_i} \f$,
  \f$ m_2 = \frac1n\sum\|\mathbf p_i - \bar{\mathbf p}\|^2 \f$, with the point interaction matrices
  \f$ L_{\mathbf p_i} \f$ at inverse depths \f$ \rho_i \f$; it is zero for \f$ \omega_z \f$ (a roll
  keeps distances) and grows as the camera approaches.
*/
class FeatureMeanScale : public SiftFeature
{
public:
  //! A zero feature of dimension 1 averaging as \p mode.
  explicit FeatureMeanScale(ScaleMode mode = ScaleMode::Mean);

  /*!
    \brief Builds s and its desired pair.
    \throw siftvs::Exception as AlignedCorrespondences; DegeneratePointSet (Spread) when the current
    or the desired points coincide (rms distance to their centroid below 1e-6).
  */
  void buildFrom(const AlignedCorrespondences &aligned, FeatureMeanScale &desired);
  //! Prepares \p correspondences with \p depth (current camera frame), then builds s and \p desired.
  void buildFrom(const Correspondences &correspondences, const PlaneDepth &depth, FeatureMeanScale &desired);

  //! Mean scale (normalized), mean log-scale, or log rms spread of the positions, as the mode says.
  double get_z() const { return s[0]; }
  //! Averaging mode.
  ScaleMode mode() const { return m_mode; }
  //! Selector of the only row.
  static unsigned int selectZ() { return FEATURE_LINE[0]; }

  //! vpBasicFeature: dimension and zero state.
  void init() override;
  //! Selected rows of the error's interaction matrix (current side) or of L at the desired pose (desired side), 6 columns.
  vpMatrix interaction(unsigned int select = FEATURE_ALL) override;
  //! Prints the selected values on one line.
  void print(unsigned int select = FEATURE_ALL) const override;
  //! Draws a circle at the principal point whose diameter is the mean scale (Spread: twice the rms spread).
  void display(const vpCameraParameters &cam, const vpImage<unsigned char> &I, const vpColor &color = vpColor::green,
               unsigned int thickness = 1) const override;
  //! Draws a circle at the principal point whose diameter is the mean scale.
  void display(const vpCameraParameters &cam, const vpImage<vpRGBa> &I, const vpColor &color = vpColor::green,
               unsigned int thickness = 1) const override;
  //! A new zero feature of the same kind (what vpServo::addFeature(s) needs).
  FeatureMeanScale *duplicate() const override;

private:
  //! Mean (log-)scale and its interaction row over the current keypoints of \p aligned.
  void computeMean(const AlignedCorrespondences &aligned, double &value, Row6 &L) const;
  //! Log rms distance of the current points of \p aligned to their centroid, and its interaction row.
  static void computeSpread(const AlignedCorrespondences &aligned, double &value, Row6 &L);
  //! f_z of the desired keypoints of \p aligned.
  double desiredValue(const AlignedCorrespondences &aligned) const;
  //! Diameter of the drawn circle, normalized units.
  double diameter() const;
  //! f_z and its row for the current side of \p aligned, as the mode says.
  void compute(const AlignedCorrespondences &aligned, double &value, Row6 &L) const;

  ScaleMode m_mode;
};

} // namespace siftvs

#endif
