#include "Reference.h"

#include <chrono>
#include <string>

#include <siftvs/Exception.h>

#include "ImageInput.h"
#include "KeyPointConversion.h"
#include "SiftExtractor.h"

namespace siftvs::perception
{

// normalization divides by px and py, and a negative one would flip the axes
void requirePositiveFocal(const vpCameraParameters &cam, const char *where)
{
  if (!(cam.get_px() > 0.0) || !(cam.get_py() > 0.0)) {
    throw Exception(Exception::Code::InvalidArgument,
                    std::string(where) + ": camera px and py must be > 0, got px = " + std::to_string(cam.get_px()) +
                        ", py = " + std::to_string(cam.get_py()));
  }
}

// exact comparison: both sides normally come from the same vpCameraParameters
bool sameIntrinsics(const vpCameraParameters &a, const vpCameraParameters &b)
{
  return a.get_px() == b.get_px() && a.get_py() == b.get_py() && a.get_u0() == b.get_u0() && a.get_v0() == b.get_v0();
}

// OpenCV overload: gray pass-through or conversion
std::shared_ptr<const Reference> Reference::create(const cv::Mat &image, const vpCameraParameters &cam,
                                                   const SiftOptions &options)
{
  cv::Mat buffer;
  return build(toGray8(image, buffer), cam, options);
}

// ViSP overload: zero-copy view
std::shared_ptr<const Reference> Reference::create(const vpImage<unsigned char> &I, const vpCameraParameters &cam,
                                                   const SiftOptions &options)
{
  return build(grayView(I), cam, options);
}

// extraction, normalization, the KD-tree and the image copy, all before the object is published as const
std::shared_ptr<const Reference> Reference::build(const cv::Mat &gray, const vpCameraParameters &cam,
                                                  const SiftOptions &options)
{
  const auto t0 = std::chrono::steady_clock::now();
  validate(options);
  requirePositiveFocal(cam, "Reference");
  const double u0 = cam.get_u0();
  const double v0 = cam.get_v0();
  if (!(u0 >= 0.0 && u0 < gray.cols && v0 >= 0.0 && v0 < gray.rows)) {
    throw Exception(Exception::Code::InvalidArgument,
                    "Reference: principal point (" + std::to_string(u0) + ", " + std::to_string(v0) +
                        ") px lies outside the " + std::to_string(gray.cols) + "x" + std::to_string(gray.rows) +
                        " reference image; the intrinsics are for another resolution");
  }
  std::shared_ptr<Reference> ref(new Reference()); // the constructor is private, so no make_shared
  SiftExtractor extractor(options);
  extractor.extract(gray, ref->m_keypoints, ref->m_descriptors);
  ref->m_detection = options;
  if (options.downscale < 1.0 && ref->m_keypoints.size() < static_cast<std::size_t>(options.sparseKeypoints)) {
    // a sparse reference: full resolution finds the small structure the downscaled image smoothed away
    SiftOptions full = options;
    full.downscale = 1.0;
    std::vector<cv::KeyPoint> keypoints;
    cv::Mat descriptors;
    SiftExtractor(full).extract(gray, keypoints, descriptors);
    if (keypoints.size() > ref->m_keypoints.size()) {
      ref->m_keypoints = std::move(keypoints);
      ref->m_descriptors = descriptors;
      ref->m_detection = full;
    }
  }
  ref->m_points.reserve(ref->m_keypoints.size());
  for (const cv::KeyPoint &kp : ref->m_keypoints) {
    ref->m_points.push_back(toSiftPoint(kp, cam));
  }
  ref->m_gray = gray.clone(); // the caller's pixels (a vpImage view) may change after create()
  ref->m_index = DescriptorIndex(ref->m_descriptors);
  ref->m_imageSize = gray.size();
  ref->m_cam = cam;
  ref->m_options = options;
  ref->m_buildMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return ref;
}

} // namespace siftvs::perception
