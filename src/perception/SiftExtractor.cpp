#include "SiftExtractor.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <opencv2/imgproc.hpp>

#include <siftvs/Exception.h>

#include "KeyPointRescaling.h"

namespace siftvs::perception
{

// validates first so that cv::SIFT::create never sees an out-of-range value
SiftExtractor::SiftExtractor(const SiftOptions &options) : m_options(options)
{
  validate(m_options);
  m_sift = cv::SIFT::create(m_options.maxFeatures, m_options.octaveLayers, m_options.contrastThreshold,
                            m_options.edgeThreshold, m_options.sigma);
}

// detect on the (possibly resized) image, then express everything in full-resolution pixels
void SiftExtractor::extract(const cv::Mat &gray, std::vector<cv::KeyPoint> &keypoints, cv::Mat &descriptors)
{
  if (gray.empty() || gray.type() != CV_8UC1) {
    throw Exception(Exception::Code::InvalidArgument, "SiftExtractor::extract: expected a non-empty CV_8UC1 image");
  }
  const double offset = m_options.correctUpsamplingOffset ? kOpenCvSiftUpsamplingOffsetPx : 0.0;
  if (m_options.downscale < 1.0) {
    const cv::Size small(std::max(1, static_cast<int>(std::lround(gray.cols * m_options.downscale))),
                         std::max(1, static_cast<int>(std::lround(gray.rows * m_options.downscale))));
    // INTER_AREA low-passes before decimating; it shares resize's half-pixel-centred geometry
    cv::resize(gray, m_resized, small, 0.0, 0.0, cv::INTER_AREA);
    m_sift->detectAndCompute(m_resized, cv::noArray(), keypoints, descriptors);
    toFullResolution(keypoints, small, gray.size(), offset);
  }
  else {
    m_sift->detectAndCompute(gray, cv::noArray(), keypoints, descriptors);
    if (offset != 0.0) {
      toFullResolution(keypoints, gray.size(), gray.size(), offset);
    }
  }
  capFeatures(keypoints, descriptors);
}

// OpenCV's retainBest keeps every keypoint tied with the n-th response (duplicated orientations share it)
void SiftExtractor::capFeatures(std::vector<cv::KeyPoint> &keypoints, cv::Mat &descriptors)
{
  const auto cap = static_cast<std::size_t>(m_options.maxFeatures);
  if (cap == 0 || keypoints.size() <= cap) {
    return;
  }
  m_order.resize(keypoints.size());
  std::iota(m_order.begin(), m_order.end(), std::size_t{0});
  std::stable_sort(m_order.begin(), m_order.end(),
                   [&](std::size_t a, std::size_t b) { return keypoints[a].response > keypoints[b].response; });
  m_order.resize(cap);
  std::sort(m_order.begin(), m_order.end()); // keep OpenCV's order among the survivors
  m_keptKps.clear();
  m_keptDesc.create(static_cast<int>(cap), descriptors.cols, descriptors.type());
  for (std::size_t k = 0; k < cap; ++k) {
    m_keptKps.push_back(keypoints[m_order[k]]);
    descriptors.row(static_cast<int>(m_order[k])).copyTo(m_keptDesc.row(static_cast<int>(k)));
  }
  keypoints.swap(m_keptKps);
  cv::swap(descriptors, m_keptDesc);
}

} // namespace siftvs::perception
