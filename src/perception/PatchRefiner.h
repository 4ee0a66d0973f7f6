/*!
  \file PatchRefiner.h
  \brief Photometric alignment of a reference keypoint's patch into the current image (local affine, gain, bias).

  Internal to siftvs::perception (src/perception/, not installed; tests reach it through siftvs_perception_internal).
*/
#ifndef SIFTVS_PERCEPTION_PATCHREFINER_H
#define SIFTVS_PERCEPTION_PATCHREFINER_H

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include <opencv2/core/mat.hpp>
#include <opencv2/core/matx.hpp>
#include <opencv2/core/types.hpp>
#include <visp3/core/vpCameraParameters.h>

#include <siftvs/SiftPoint.h>
#include <siftvs/perception/Options.h>

namespace siftvs::perception
{

/*!
  \brief Where a reference keypoint is thought to be in the current image, and the local map around it.

  Pixels of the current image (OpenCV: integer coordinates are pixel centres, u right, v down); \p A maps a
  reference-pixel offset (du, dv) from the reference keypoint to the current-pixel offset A·(du, dv).
*/
struct PatchGuess
{
  cv::Point2d c;                      //!< current-image position of the reference keypoint, px
  cv::Matx22d A = cv::Matx22d::eye(); //!< local affine map reference → current (dimensionless)
};

/*!
  \brief One aligned patch: the model I(c + A d) ≈ gain · T(x_r + d) + bias over the patch offsets d.

  \p c, \p A as in PatchGuess; \p gain and \p bias map reference grey levels (0–255) to current ones. When
  refine() rejects the patch, the fields hold the last iterate and \p status says why.
*/
struct RefinedPatch
{
  cv::Point2d c;                      //!< current-image position of the reference keypoint, px
  cv::Matx22d A = cv::Matx22d::eye(); //!< local affine map reference → current
  double gain = 1.0;                  //!< photometric gain (dimensionless)
  double bias = 0.0;                  //!< photometric bias, grey levels
  double zncc = 0.0;                  //!< zero-mean normalised cross-correlation at the last linearisation, [−1, 1]
  double positionSigmaPx = 0.0;       //!< predicted standard deviation of c along its worst direction, px
  int iterations = 0;                 //!< Gauss–Newton steps computed (1: the guess was already converged)
  int referenceLevel = 0;             //!< pyramid level of the reference the patch was read from (0: full size)
  int currentLevel = 0;               //!< pyramid level of the current image it was aligned in (0: full size)
  RefineStatus status = RefineStatus::Refined; //!< Refined, or why refine() returned false
};

/*!
  \brief Initial guess from a homography \p H (reference → current pixels): c0 = H(x_r), A0 = the Jacobian of
  H at \p xr. Not finite (so refine() answers BadGuess) when H sends \p xr to infinity.
*/
PatchGuess guessFromHomography(const cv::Matx33d &H, const cv::Point2d &xr);

/*!
  \brief Initial guess from a matched keypoint pair (full-resolution pixels, OpenCV degrees and diameters):
  c0 = current.pt, A0 = s·R(θ) with s = current.size / reference.size and θ = current.angle − reference.angle.

  OpenCV's angles are measured like atan2(dv, du) in pixel axes (v down), so R(θ) = [[cos θ, −sin θ],
  [sin θ, cos θ]] acting on (du, dv) turns the reference keypoint's direction into the current one's
  (tested with cv::warpAffine: content turned counter-clockwise on screen by φ gives θ ≈ −φ and A0 ≈ the
  warp's linear part).
*/
PatchGuess guessFromKeypoints(const cv::KeyPoint &reference, const cv::KeyPoint &current);

/*!
  \brief The current SiftPoint of a refined patch whose reference keypoint is \p desired.

  - position: \p patch.c normalised with \p cam (vpPixelMeterConversion, as toSiftPoint());
  - scale: desired.scale · sqrt(det A) (det A is the same in pixel and normalised axes);
  - angle: desired.angle + atan2(A'10 − A'01, A'00 + A'11), wrapped into (−π, π], where A' is A in
    normalised axes (diag(1/px, 1/py) · A · diag(px, py); = A for square pixels): the rotation of the
    similarity closest to A, the same angle convention as toSiftPoint() (atan2(dy, dx), y down).
*/
SiftPoint refinedSiftPoint(const RefinedPatch &patch, const SiftPoint &desired, const vpCameraParameters &cam);

/*!
  \brief Aligns the patch of reference pixels around a reference keypoint into the current image.

  Model: minimise Σ_d (I(c + A d) − g·T(x_r + d) − b)² over c (2), A (2×2), gain g and bias b, with T the
  reference and I the current grey image (0–255, float) and d the offsets of the patch. The patch is the
  (2h + 1)² reference pixels p = round(x_r) + k, k ∈ {−h…h}² (h = RefineOptions::halfSizePx), so d = p − x_r
  and T is read at pixel centres, without interpolation; I is sampled by Keys' bicubic convolution
  (a = −1/2: bilinear sampling blurs by a kernel that changes with the sub-pixel phase, and the affine map
  absorbs that blur as a scale change: measured on a half-pixel shift, 95th percentiles of 1.5–4 % in scale
  and up to 0.5 px of position error).

  Solver: forward-additive Gauss–Newton on the 8 parameters with the Jacobian predicted from the reference:
  at the solution ∇I(c + A d) = g·A⁻ᵀ∇T(x_r + d), so the rows [Ix, Iy, Ix·du, Ix·dv, Iy·du, Iy·dv, −T, −1]
  are taken with (Ix, Iy) = g·A⁻ᵀ∇T at the current A, g. ∇T is the five-tap derivative
  (−1, 8, 0, −8, 1)/12 of the reference (referencePlanes(), once per setReference()). Why not the current
  image's own gradient: the noise of the current image enters its gradient, JᵀJ then overestimates the
  curvature by the gradient noise energy, and each step covers only a fraction of the way (measured with
  static noise σ = 12 grey levels: 70 % of the patches did not converge in 12 iterations and the others kept
  0.06 px of the initial offset as a bias). With the reference's gradient, Jᵀ = P·J0ᵀ where J0 is the
  reference-frame Jacobian and P depends only on A and g, so the normal equations reduce to H0·δ0 = −Σ J0·r
  with H0 = Σ J0·J0ᵀ factorised once per patch (LDLᵀ, 8×8 on the stack), and c, A move by A·δ0/g: each
  iteration costs one bicubic sample and a few sums per pixel (SSE2 when available). The five-tap derivative
  (not central differences, which read fine texture's gradients ~16 % low at 1 rad/px) saves ~0.7 iteration.

  Rejections (refine() returns false, RefinedPatch::status says why), in this order: a non-finite or
  mirroring guess; a sample outside either image; a flat patch (smallest eigenvalue of the translation
  block of JᵀJ / samples, at the guess with unit gain, < minGradient², checked before iterating) or singular
  normal equations; |c − c0| > maxShiftPx; no convergence (no step below convergencePx at the patch
  corners within maxIterations); |sqrt(det A / det A0) − 1| > maxScaleChange; ZNCC < minCorrelation; g <= 0
  (after the correlation, whose sign g shares); predicted position standard deviation > maxPositionSigmaPx.

  Scale levels (RefineOptions::scaleLevels): a patch whose guess shrinks it by s = sqrt(det A0) < 2^−½ is
  aligned with the reference at pyramid level l = round(−log2 s) (cv::pyrDown, so a level-k pixel x_k is the
  full-size x_0 = 2^k·x_k), clamped to scaleLevels: the full-size reference holds detail the current image has
  lost, which the gain-and-affine model cannot explain (measured at 1/2.5: 812 of 823 patches aligned, median
  0.017 px, against 757 and 0.041 px on the full-size reference). An enlarged patch (s > 1) stays on the
  full-size current image: a magnified image is smooth, so sampling it every s pixels loses nothing, while its
  pyramid would add a blur the reference does not have (measured at ×2.5: median 0.0065 px at full size against
  0.055 px on the current image's level 1). The coarse alignment (refineAll() with `coarser` > 0) raises both
  images. Alignment on levels (l, m) runs with c/2^m and A·2^l/2^m, and its pixel thresholds and results are
  converted so that every option and every field stays in full-size current pixels.

  No heap allocation per patch, nor per frame once the image sizes and the thread count are stable (member
  buffers). refineAll() spreads patches over OpenCV's threads; one object is not safe to call from several
  threads. It keeps its own copy of the reference planes.
*/
class PatchRefiner
{
public:
  /*!
    \param options the alignment's settings. \param coarseLevels reference levels made beyond
      RefineOptions::scaleLevels, for refineAll()'s coarse alignment, in [0, 4].
    \throw siftvs::Exception (InvalidArgument) naming the bad field of \p options (enabled is ignored).
  */
  explicit PatchRefiner(const RefineOptions &options = RefineOptions(), int coarseLevels = 0);

  /*!
    \brief The reference grey image T (CV_8UC1 or CV_32FC1, grey levels 0–255): copied with its derivatives
    into referencePlanes() (one pass, reused buffers), so \p gray may change afterwards.
    \throw siftvs::Exception (InvalidArgument) for an empty image or another type.
  */
  void setReference(const cv::Mat &gray);

  /*!
    \brief The current grey image I (CV_8UC1): converted to float into a reused buffer, read by every refine()
    until the next call; its coarser levels are made on the first patch that needs them.
    \throw siftvs::Exception (InvalidArgument) for an empty image or another type.
  */
  void setCurrent(const cv::Mat &gray8);

  /*!
    \brief Aligns the patch around the reference keypoint \p xr (reference pixels) from \p guess.
    \param xr reference keypoint position, full-resolution reference pixels.
    \param guess initial c0 (current pixels) and A0, e.g. guessFromHomography() or guessFromKeypoints().
    \param[out] out the result; also filled (last iterate, status) when the patch is rejected.
    \return true when \p out.status is Refined.
    \throw siftvs::Exception (NotInitialized) before setReference() and setCurrent().
  */
  bool refine(const cv::Point2d &xr, const PatchGuess &guess, RefinedPatch &out);

  /*!
    \brief refine() for many patches, spread over OpenCV's threads (cv::parallel_for_, cv::getNumThreads()):
    \p out[k] is what refine(\p xr[k], \p guesses[k], \p out[k]) gives, whatever the thread count.
    \param xr reference keypoint positions, full-resolution reference pixels.
    \param guesses one initial guess per position.
    \param[out] out resized to xr.size(); a rejected patch's entry holds its status.
    \throw siftvs::Exception (InvalidArgument) when the sizes differ, (NotInitialized) before setReference() and
    setCurrent().
  */
  void refineAll(const std::vector<cv::Point2d> &xr, const std::vector<PatchGuess> &guesses,
                 std::vector<RefinedPatch> &out);

  /*!
    \brief refineAll() \p coarser levels up from the ones the scale asks for (both images, as far as they go) and
    with \p options instead of options(), still in full-size pixels: a coarse alignment whose basin is 2^coarser
    times wider, to correct a prediction before the fine one (at most the coarseLevels of the constructor).
    \throw siftvs::Exception as refineAll(), and InvalidArgument for bad \p options or \p coarser outside
    [0, coarseLevels].
  */
  void refineAll(const std::vector<cv::Point2d> &xr, const std::vector<PatchGuess> &guesses,
                 std::vector<RefinedPatch> &out, int coarser, const RefineOptions &options);

  //! Options in use.
  const RefineOptions &options() const { return m_options; }
  //! The reference as CV_32FC3 planes (T, ∂T/∂u, ∂T/∂v): grey levels and the five-tap derivative
  //! (−1, 8, 0, −8, 1)/12 in grey levels/px (v down), 0 on the two-pixel border; empty before setReference().
  const cv::Mat &referencePlanes() const;
  //! The current image as CV_32FC1 grey levels; empty before setCurrent().
  const cv::Mat &currentImage() const;

  /*!
    \brief The pyramid levels (reference, current) a patch whose guess has the local map \p A is aligned
    between (see the class); (0, 0) for a mirroring or non-finite A, which refine() rejects anyway.
  */
  std::pair<int, int> levelsFor(const cv::Matx22d &A) const;
  //! The levels of levelsFor() \p coarser levels up, but none beyond level \p coarser unless the scale put it there.
  std::pair<int, int> levelsFor(const cv::Matx22d &A, int coarser) const;

private:
  RefineOptions m_options;
  int m_coarseLevels = 0; //!< reference levels beyond scaleLevels, for coarse alignment
  //! CV_32FC3 (T, Tu, Tv) per reference level, made by setReference(); [0] is full size
  std::vector<cv::Mat> m_reference;
  cv::Mat m_referenceFloat; //!< scratch of setReference(): the reference level being made, float
  cv::Mat m_referenceNext;  //!< scratch of setReference(): the next level
  //! CV_32FC1 I per current level, reused across frames; [0] by setCurrent(), the others on demand
  std::vector<cv::Mat> m_current;
  int m_currentLevels = 0; //!< how many of m_current hold this frame's image
  //! Makes the current levels up to \p level (those \p guesses need, for refineAll()) before any patch reads them.
  void ensureCurrentLevel(int level);
  //! Per-patch buffers, one entry per sample (row-major over the patch).
  struct Scratch
  {
    std::vector<float> T;  //!< reference samples T(p)
    std::vector<float> Tu; //!< their derivatives along u, v
    std::vector<float> Tv;
    std::vector<float> du; //!< offsets du = p_u − x_r of one row, reference px
  };
  //! Fewer patches than this per thread are not worth a thread.
  static constexpr std::size_t kMinPatchesPerStripe = 32;

  void sizeScratch(Scratch &scratch) const;
  void requireImages() const;
  //! Chooses the levels, converts to them and back around refineAt(); reads only the images and options.
  bool refineWith(Scratch &scratch, const cv::Point2d &xr, const PatchGuess &guess, RefinedPatch &out, int coarser,
                  const RefineOptions &o) const;
  //! The alignment itself on one pair of levels, in their pixels and with \p o's thresholds in them.
  static bool refineAt(Scratch &scratch, const cv::Mat &reference, const cv::Mat &current, const RefineOptions &o,
                       const cv::Point2d &xr, const PatchGuess &guess, RefinedPatch &out);

  std::vector<Scratch> m_scratch; //!< one per stripe of refineAll(); the first also serves refine()
};

} // namespace siftvs::perception

#endif
