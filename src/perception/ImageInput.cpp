#include "ImageInput.h"

#include <string>

#include <opencv2/imgproc.hpp>

#include <siftvs/Exception.h>

namespace siftvs::perception
{

// header over the ViSP bitmap; cv::Mat needs a non-const pointer but the view is only read
cv::Mat grayView(const vpImage<unsigned char> &I)
{
  if (I.getWidth() == 0 || I.getHeight() == 0 || I.bitmap == nullptr) {
    throw Exception(Exception::Code::InvalidArgument, "perception: the image is empty");
  }
  return cv::Mat(static_cast<int>(I.getHeight()), static_cast<int>(I.getWidth()), CV_8UC1,
                 const_cast<unsigned char *>(I.bitmap));
}

// pass-through for gray, cvtColor into the reusable buffer otherwise
cv::Mat toGray8(const cv::Mat &image, cv::Mat &buffer)
{
  if (image.empty()) {
    throw Exception(Exception::Code::InvalidArgument, "perception: the image is empty");
  }
  switch (image.type()) {
  case CV_8UC1:
    return image;
  case CV_8UC3:
    cv::cvtColor(image, buffer, cv::COLOR_BGR2GRAY);
    return buffer;
  case CV_8UC4:
    cv::cvtColor(image, buffer, cv::COLOR_BGRA2GRAY);
    return buffer;
  default:
    throw Exception(Exception::Code::InvalidArgument, "perception: unsupported image type " +
                                                          cv::typeToString(image.type()) +
                                                          " (expected CV_8UC1, CV_8UC3 BGR or CV_8UC4 BGRA)");
  }
}

} // namespace siftvs::perception
