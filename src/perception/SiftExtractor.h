/*!
  \file SiftExtractor.h
  \brief SIFT keypoints and descriptors of one image, in full-resolution pixels.

  Internal to siftvs::perception (src/perception/, not installed; tests reach it through siftvs_perception_internal).
*/
#ifndef SIFTVS_PERCEPTION_SIFTEXTRACTOR_H
#define SIFTVS_PERCEPTION_SIFTEXTRACTOR_H

#include <cstddef>
#include <vector>

#include <opencv2/core/mat.hpp>
#include <opencv2/features2d.hpp>

#include <siftvs/perception/Options.h>

namespace siftvs::perception
{

//! Bias of OpenCV 4.6 SIFT keypoint positions, in pixels of the image given to it (see SiftOptions::correctUpsamplingOffset).
constexpr double kOpenCvSiftUpsamplingOffsetPx = 0.25;

/*!
  \brief Runs `cv::SIFT` with SiftOptions: optional downscale, hard feature cap, positions mapped back.

  Keeps its resize and scratch buffers between calls. Not thread-safe: use one extractor per thread.
*/
class SiftExtractor
{
public:
  //! Builds the detector; \throw siftvs::Exception (InvalidArgument) for bad \p options (see validate()).
  explicit SiftExtractor(const SiftOptions &options = SiftOptions());

  /*!
    \brief Detects and describes keypoints of an 8-bit grayscale image.

    \param gray CV_8UC1 image at full resolution (see toGray8()).
    \param[out] keypoints keypoints in full-resolution pixels (pt: pixel centres at integers; size: diameter in
      pixels; angle: degrees in [0, 360), clockwise on screen). At most SiftOptions::maxFeatures when it is > 0.
    \param[out] descriptors one CV_32F 128-vector per keypoint, same order.
    \throw siftvs::Exception (InvalidArgument) if \p gray is empty or not CV_8UC1.
  */
  void extract(const cv::Mat &gray, std::vector<cv::KeyPoint> &keypoints, cv::Mat &descriptors);

  //! Options in use.
  const SiftOptions &options() const { return m_options; }

private:
  //! Keeps the SiftOptions::maxFeatures strongest keypoints (OpenCV's own cap can keep extra ties) and their rows.
  void capFeatures(std::vector<cv::KeyPoint> &keypoints, cv::Mat &descriptors);

  SiftOptions m_options;
  cv::Ptr<cv::SIFT> m_sift;
  cv::Mat m_resized;                   //!< detection image when downscale < 1
  std::vector<std::size_t> m_order;    //!< scratch for capFeatures()
  std::vector<cv::KeyPoint> m_keptKps; //!< scratch for capFeatures()
  cv::Mat m_keptDesc;                  //!< scratch for capFeatures()
};

} // namespace siftvs::perception

#endif
