/*!
  \file OutlierRejection.h
  \brief Wrong correspondences out before the means: robust residuals of each keypoint's
  orientation change, scale ratio and position against the set's own consensus.

  Internal to siftvs::features: beside its sources in src/features, not installed.
*/
#ifndef SIFTVS_SRC_FEATURES_OUTLIERREJECTION_H
#define SIFTVS_SRC_FEATURES_OUTLIERREJECTION_H

#include <cstddef>
#include <utility>
#include <vector>

#include <siftvs/SiftPoint.h>

namespace siftvs
{

/*!
  \brief Drops the correspondences that disagree with the others, so that the paper's means (of
  orientations, scales, positions, line lengths) become trimmed means and the features' interaction
  matrices, computed on the kept set, stay exact for what is computed.

  A robust consensus of the set is taken first: the orientation change
  \f$ \bar\Delta \f$ (median of the wrapped differences around their circular mean), the log scale
  ratio \f$ \bar\kappa \f$ (median), and the similarity \f$ \mathbf p \approx e^{\bar\kappa} R(\bar\Delta)
  \hat{\mathbf p} + \mathbf t \f$ (t: component-wise median), refined to an affine map \f$ \mathbf p \approx
  M \hat{\mathbf p} + \mathbf t \f$ by reweighted least squares (it takes up the first-order
  perspective of a tilted view). Each correspondence then has three
  residuals: \f$ |\mathrm{wrap}(\varphi_i - \hat\varphi_i - \bar\Delta)| \f$, \f$ |\log(\sigma_i/\hat\sigma_i)
  - \bar\kappa| \f$ and \f$ \|\mathbf p_i - M \hat{\mathbf p}_i - \mathbf t\| \f$,
  each divided by its robust scale (1.4826 MAD, floored at kMinOrientationScale, kMinLogScaleScale,
  kMinPositionScale). A correspondence is kept when all three are below kCutoff (Tukey's biweight
  rejection point). Perspective (tilted views) bends the similarity's residuals smoothly over the
  image; the MAD scale absorbs that, while wrong matches lie far off. If fewer than half would be
  kept, the set has no consensus and is returned whole (the medians break down beyond 50 %).
  Buffers are reused: no allocation once warm.
*/
class OutlierRejection
{
public:
  //! Rejection point in robust-scale units (Tukey's 4.685).
  static constexpr double kCutoff = 4.685;
  //! Smallest orientation residual scale, rad: a tilt turns keypoints by tens of degrees, differently by direction.
  static constexpr double kMinOrientationScale = 0.1;
  //! Smallest log-scale residual scale: a tilted target spans depths, and SIFT scales vary by ~5 %.
  static constexpr double kMinLogScaleScale = 0.1;
  //! Smallest position residual scale, normalized units (about 12 px at f = 600 px: perspective bends a similarity).
  static constexpr double kMinPositionScale = 0.02;

  /*!
    \brief The kept correspondences of \p in (same order), in a buffer of this object valid until
    the next call. Correspondences with a non-finite or non-positive field are kept: the caller's
    validation reports them.
  */
  const Correspondences &filter(const Correspondences &in);

  //! Correspondences dropped by the last filter().
  std::size_t rejected() const { return m_rejected; }
  /*!
    True when the last filter() found no consensus (more than half the set outside the cut: the
    medians themselves are unreliable) and kept the whole set; the means are then plain, and biased
    by whatever outliers there are.
  */
  bool consensusLost() const { return m_consensusLost; }

  //! Reweighted fits of the affine map that refine the position residuals.
  static constexpr int kAffineIterations = 3;

private:
  //! The consensus similarity p = s R(delta) p* + t (s = exp(kappa); cd, sd: cos and sin of delta).
  struct Similarity
  {
    double delta = 0.0, kappa = 0.0, s = 1.0, cd = 1.0, sd = 0.0, tx = 0.0, ty = 0.0;
    //! s R(delta) p, the similarity without its translation.
    std::pair<double, double> mapped(const SiftPoint &p) const
    {
      return {s * (cd * p.x - sd * p.y), s * (sd * p.x + cd * p.y)};
    }
  };

  //! The similarity's delta and kappa (medians), with s, cd, sd.
  void rotationAndScale(const Correspondences &in, Similarity &similarity);
  //! The similarity's translation (component-wise medians).
  void translation(const Correspondences &in, Similarity &similarity);
  //! The orientation, log-scale and position residuals about the similarity, absolute.
  void absoluteResiduals(const Correspondences &in, const Similarity &similarity);
  //! Replaces the similarity's position residuals by those of a robust affine fit p = M p* + t.
  void refineToAffine(const Correspondences &in);
  //! Fills m_kept with the correspondences within the cut.
  void keepWithinCut(const Correspondences &in);

  Correspondences m_kept;
  std::vector<double> m_orientation, m_logScale, m_position, m_scratch;
  std::size_t m_rejected = 0;
  bool m_consensusLost = false;
};

} // namespace siftvs

#endif
