/*!
  \file Reference.h
  \brief The reference (desired) view's SIFT features and search structures, extracted once and shareable.

  Internal to siftvs::perception (src/perception/, not installed; tests reach it through siftvs_perception_internal).
*/
#ifndef SIFTVS_PERCEPTION_REFERENCE_H
#define SIFTVS_PERCEPTION_REFERENCE_H

#include <cstddef>
#include <memory>
#include <vector>

#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>
#include <visp3/core/vpCameraParameters.h>
#include <visp3/core/vpImage.h>

#include <siftvs/SiftPoint.h>
#include <siftvs/perception/Options.h>

#include "DescriptorIndex.h"

namespace siftvs::perception
{

/*!
  \brief Keypoints, descriptors, normalized points, the descriptor KD-tree and the grey image of one reference
  image.

  Immutable once made by create(): every member function is const and touches no mutable state, so one
  `std::shared_ptr<const Reference>` can be used by any number of SiftMatchers, in any threads, at the same
  time (each matcher keeps its own per-frame buffers and tracking state). It holds only plain vectors,
  cv::Mats that are never written again, and a DescriptorIndex whose searches use caller-owned scratch.
  No OpenCV object with hidden state (cv::SIFT, cv::flann::Index, cv::DescriptorMatcher) is kept here.
*/
class Reference
{
public:
  /*!
    \brief Extracts the reference from an 8-bit image (CV_8UC1, BGR or BGRA).

    \param image the reference (desired) view.
    \param cam intrinsics of this image and of every current image matched against it (distortion ignored).
    \param options extraction settings; current images must be extracted with the same ones.
    \return the new reference (never null). It may hold few or no keypoints: SiftMatcher::setReference()
      is what rejects a reference with fewer than MatchOptions::minMatches keypoints.
    \throw siftvs::Exception (InvalidArgument) for bad options, non-positive px or py, an empty image or an
      unsupported type, or a principal point outside the image (intrinsics for another resolution).
  */
  static std::shared_ptr<const Reference> create(const cv::Mat &image, const vpCameraParameters &cam,
                                                 const SiftOptions &options = SiftOptions());
  //! As create(cv::Mat), from a ViSP grayscale image (read without copying).
  static std::shared_ptr<const Reference> create(const vpImage<unsigned char> &I, const vpCameraParameters &cam,
                                                 const SiftOptions &options = SiftOptions());

  //! Keypoints in full-resolution pixels (OpenCV convention: degrees, diameter).
  const std::vector<cv::KeyPoint> &keypoints() const { return m_keypoints; }
  //! One CV_32F 128-vector per keypoint, same order.
  const cv::Mat &descriptors() const { return m_descriptors; }
  //! The keypoints converted by toSiftPoint() with camera() (the `desired` side of every Correspondence).
  const std::vector<SiftPoint> &points() const { return m_points; }
  //! KD-tree over descriptors() (MatchOptions::fullMatcher = KdTree searches it).
  const DescriptorIndex &index() const { return m_index; }
  /*!
    The reference image itself, CV_8UC1 grey levels at full resolution (a private copy, never written again):
    what MatchOptions::refine aligns into the current image (PatchRefiner::setReference()).
  */
  const cv::Mat &grayImage() const { return m_gray; }
  //! Size of the reference image; current images must have the same.
  const cv::Size &imageSize() const { return m_imageSize; }
  //! Intrinsics given to create().
  const vpCameraParameters &camera() const { return m_cam; }
  //! Extraction settings given to create().
  const SiftOptions &siftOptions() const { return m_options; }
  /*!
    The settings the keypoints were detected with: siftOptions(), or with downscale 1 when the reference was
    sparse at siftOptions().downscale (SiftOptions::sparseKeypoints). Current images are detected with these.
  */
  const SiftOptions &detectionOptions() const { return m_detection; }
  //! Number of keypoints.
  std::size_t size() const { return m_keypoints.size(); }
  //! Wall time create() spent extracting and indexing, ms.
  double buildMs() const { return m_buildMs; }

private:
  //! Use create().
  Reference() = default;
  //! Shared body of the create() overloads (\p gray is CV_8UC1).
  static std::shared_ptr<const Reference> build(const cv::Mat &gray, const vpCameraParameters &cam,
                                                const SiftOptions &options);

  std::vector<cv::KeyPoint> m_keypoints;
  cv::Mat m_descriptors;
  std::vector<SiftPoint> m_points;
  cv::Mat m_gray; //!< CV_8UC1 copy of the reference image
  DescriptorIndex m_index;
  cv::Size m_imageSize;
  vpCameraParameters m_cam;
  SiftOptions m_options;
  SiftOptions m_detection;
  double m_buildMs = 0.0;
};

//! Throws siftvs::Exception (InvalidArgument) unless px, py > 0 (normalization divides by them); \p where starts the message.
void requirePositiveFocal(const vpCameraParameters &cam, const char *where);

//! True when \p a and \p b have the same px, py, u0, v0 (the only parameters normalization uses).
bool sameIntrinsics(const vpCameraParameters &a, const vpCameraParameters &b);

} // namespace siftvs::perception

#endif
