/*!
  \file SyntheticImages.h
  \brief Test helpers: a deterministic textured plane and image pairs related by a known homography.
*/
#ifndef SIFTVS_TEST_PERCEPTION_SYNTHETICIMAGES_H
#define SIFTVS_TEST_PERCEPTION_SYNTHETICIMAGES_H

#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>
#include <visp3/core/vpCameraParameters.h>

#include <siftvs/SiftPoint.h>

namespace siftvs::perception::test
{

//! Reference image and current image with current pixel ~ H · reference pixel (both CV_8UC1).
struct WarpedPair
{
  cv::Mat reference;
  cv::Mat current;
  cv::Matx33d H; //!< reference pixels → current pixels
};

//! Reference image and several current images, current k pixel ~ H[k] · reference pixel (all CV_8UC1).
struct WarpedSequence
{
  cv::Mat reference;
  std::vector<cv::Mat> frames;
  std::vector<cv::Matx33d> H; //!< per frame: reference pixels → frame pixels
};

//! Random filled circles, ellipses, rectangles and lines of many sizes and grey levels, slightly blurred.
cv::Mat makeTexture(const cv::Size &size, std::uint64_t seed);

/*!
  Renders a pair from one texture twice the image size: the reference is an exact crop (no resampling),
  the current image is the texture warped (bilinear) by H composed with that crop, so no black border
  enters the current image for moderate warps.
*/
WarpedPair makePair(const cv::Size &imageSize, const cv::Matx33d &H, std::uint64_t seed = 7);

//! As makePair() for every homography of \p Hs, from one texture (the reference is the same crop).
WarpedSequence makeSequence(const cv::Size &imageSize, const std::vector<cv::Matx33d> &Hs, std::uint64_t seed = 7);
//! The texture makeSequence() crops and warps for \p imageSize (twice its size).
cv::Mat sequenceTexture(const cv::Size &imageSize, std::uint64_t seed = 7);
/*!
  As makeSequence(), with the reference cropped from \p texture and the frames warped from \p currentTexture (the
  same size: e.g. \p texture perturbed, so that the target no longer looks like its reference).
*/
WarpedSequence makeSequence(const cv::Size &imageSize, const std::vector<cv::Matx33d> &Hs, const cv::Mat &texture,
                            const cv::Mat &currentTexture);

//! A converging motion, as a servo closes its error: frame k is (12°, zoom 1.12, 12 px right, 8 px up) scaled by 0.8^k.
std::vector<cv::Matx33d> convergingWarps(const cv::Size &imageSize, int frames);
//! A small steady drift: frame k is shifted (k, k/2) px and turned 0.1·k° (about 1.5 px a frame at the corners).
std::vector<cv::Matx33d> driftingWarps(const cv::Size &imageSize, int frames);
//! Homography translating content by (dx, dy) pixels.
cv::Matx33d translation(double dx, double dy);

//! Homography rotating content by \p degrees counter-clockwise on screen and zooming by \p zoom about the image centre.
cv::Matx33d rotationZoom(const cv::Size &imageSize, double degrees, double zoom);

//! Square-pixel camera for an image of \p size, principal point at the centre.
vpCameraParameters cameraFor(const cv::Size &size, double focalPx = 350.0);

//! Pixel (u, v) of a normalized point.
cv::Point2d toPixel(const SiftPoint &p, const vpCameraParameters &cam);

//! H applied to a pixel.
cv::Point2d apply(const cv::Matx33d &H, const cv::Point2d &p);

//! Per-correspondence transfer error |H · p_desired − p_current| in pixels.
std::vector<double> transferErrorsPx(const Correspondences &c, const cv::Matx33d &H, const vpCameraParameters &cam);

//! Fraction of values strictly below \p limit (0 for an empty vector).
double fractionBelow(const std::vector<double> &values, double limit);

//! Median (of a copy); NaN for an empty vector.
double median(std::vector<double> values);

//! Angle wrapped into (−π, π].
double wrapPi(double a);

} // namespace siftvs::perception::test

#endif
