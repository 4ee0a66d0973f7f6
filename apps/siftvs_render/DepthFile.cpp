#include "DepthFile.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <limits>

#include <opencv2/imgcodecs.hpp>

#include <siftvs/Exception.h>

namespace siftvs::render
{
namespace
{

// lower-case extension of a path, with its dot
std::string extensionOf(const std::string &path)
{
  const std::size_t dot = path.find_last_of('.');
  std::string ext = dot == std::string::npos ? "" : path.substr(dot);
  for (char &c : ext) {
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return ext;
}


// a float32 .npy file (NumPy format 1.0: magic, version, header length, a dict padded to 64 bytes), row-major
// height x width; OpenCV writes no .npy and Debian's packages offer no small writer
void writeNpy(const std::string &path, const cv::Mat &metres)
{
  std::string header = "{'descr': '<f4', 'fortran_order': False, 'shape': (" + std::to_string(metres.rows) + ", " +
                       std::to_string(metres.cols) + "), }";
  while ((10 + header.size() + 1) % 64 != 0) {
    header += ' ';
  }
  header += '\n';
  std::ofstream out(path, std::ios::binary);
  const auto length = static_cast<std::uint16_t>(header.size());
  out.write("\x93NUMPY\x01\x00", 8);
  out.put(static_cast<char>(length & 0xff));
  out.put(static_cast<char>(length >> 8));
  out.write(header.data(), static_cast<std::streamsize>(header.size()));
  out.write(reinterpret_cast<const char *>(metres.ptr<float>()),
            static_cast<std::streamsize>(metres.total() * sizeof(float)));
  if (!out) {
    throw Exception(Exception::Code::IoError, "cannot write '" + path + "'");
  }
}


// millimetres in 16 bits, 0 where nothing was hit
cv::Mat millimetres(const cv::Mat &depth, const sim::Renderer &renderer)
{
  cv::Mat mm(depth.size(), CV_16UC1);
  for (int v = 0; v < depth.rows; ++v) {
    for (int u = 0; u < depth.cols; ++u) {
      const float z = depth.at<float>(v, u);
      const double value = renderer.isNoHit(z) ? 0.0 : std::round(z * 1000.0);
      mm.at<std::uint16_t>(v, u) = static_cast<std::uint16_t>(std::min(value, 65535.0));
    }
  }
  return mm;
}


// metres, NaN where nothing was hit
cv::Mat metresOrNan(const cv::Mat &depth, const sim::Renderer &renderer)
{
  cv::Mat metres = depth.clone();
  metres.forEach<float>([&renderer](float &z, const int *) {
    if (renderer.isNoHit(z)) {
      z = std::numeric_limits<float>::quiet_NaN();
    }
  });
  return metres;
}


// OpenCV's image writer, or an IoError
void writeImage(const std::string &path, const cv::Mat &image)
{
  if (!cv::imwrite(path, image)) {
    throw Exception(Exception::Code::IoError, "cannot write '" + path + "'");
  }
}

} // namespace


// the format by the extension
void writeDepth(const std::string &path, const cv::Mat &depth, const sim::Renderer &renderer)
{
  const std::string ext = extensionOf(path);
  if (ext == ".png") {
    writeImage(path, millimetres(depth, renderer));
  }
  else if (ext == ".tif" || ext == ".tiff") {
    writeImage(path, metresOrNan(depth, renderer));
  }
  else if (ext == ".npy") {
    writeNpy(path, metresOrNan(depth, renderer));
  }
  else {
    throw Exception(Exception::Code::InvalidArgument,
                    "--depth: unknown format '" + ext + "' (use .png, .tif, .tiff or .npy)");
  }
}

} // namespace siftvs::render
