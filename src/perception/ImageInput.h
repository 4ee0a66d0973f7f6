/*!
  \file ImageInput.h
  \brief Brings ViSP and OpenCV images to the 8-bit grayscale cv::Mat that SIFT works on.

  Internal to siftvs::perception (src/perception/, not installed; tests reach it through siftvs_perception_internal).
*/
#ifndef SIFTVS_PERCEPTION_IMAGEINPUT_H
#define SIFTVS_PERCEPTION_IMAGEINPUT_H

#include <opencv2/core/mat.hpp>
#include <visp3/core/vpImage.h>

namespace siftvs::perception
{

/*!
  \brief Wraps a ViSP grayscale image as a CV_8UC1 header, without copying.

  The returned Mat aliases \p I's bitmap: it is valid only while \p I is alive and not resized.
  \throw siftvs::Exception (InvalidArgument) if \p I is empty.
*/
cv::Mat grayView(const vpImage<unsigned char> &I);

/*!
  \brief Returns \p image as 8-bit grayscale: \p image itself when it is CV_8UC1, else its conversion.

  Accepted types: CV_8UC1, CV_8UC3 (BGR, OpenCV's order) and CV_8UC4 (BGRA). Converted pixels are written
  to \p buffer, which keeps its allocation from call to call when the size does not change.
  \throw siftvs::Exception (InvalidArgument) if \p image is empty or of another type.
*/
cv::Mat toGray8(const cv::Mat &image, cv::Mat &buffer);

} // namespace siftvs::perception

#endif
