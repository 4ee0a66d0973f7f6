#include "Texture.h"

#include <siftvs/Exception.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <string>

namespace siftvs::sim
{
namespace
{

// Throws unless texId names a 2d or cube texture of m (a cube's six faces are stored as one width × 6·width image).
void checkTexture(const mjModel &m, int texId)
{
  if (texId < 0 || texId >= m.ntex || (m.tex_type[texId] != mjTEXTURE_2D && m.tex_type[texId] != mjTEXTURE_CUBE)) {
    throw Exception(Exception::Code::InvalidArgument, "siftvs::sim::replaceTexture: texture id " +
                                                          std::to_string(texId) + " is not a 2d or cube texture");
  }
}

} // namespace

// Convert to RGB, resize, copy into tex_rgb.
void replaceTexture(mjModel &m, int texId, const cv::Mat &image)
{
  checkTexture(m, texId);
  if (image.empty() || image.depth() != CV_8U ||
      (image.channels() != 1 && image.channels() != 3 && image.channels() != 4)) {
    throw Exception(Exception::Code::InvalidArgument,
                    "siftvs::sim::replaceTexture: need a non-empty 8-bit image with 1, 3 or 4 channels");
  }
  cv::Mat rgb;
  switch (image.channels()) {
  case 1:
    cv::cvtColor(image, rgb, cv::COLOR_GRAY2RGB);
    break;
  case 3:
    cv::cvtColor(image, rgb, cv::COLOR_BGR2RGB);
    break;
  default:
    cv::cvtColor(image, rgb, cv::COLOR_BGRA2RGB);
    break;
  }
  const int w = m.tex_width[texId];
  const int h = m.tex_height[texId];
  if (rgb.cols != w || rgb.rows != h) {
    const bool shrinking = rgb.cols > w || rgb.rows > h;
    cv::Mat resized;
    cv::resize(rgb, resized, cv::Size(w, h), 0.0, 0.0, shrinking ? cv::INTER_AREA : cv::INTER_LINEAR);
    rgb = resized;
  }
  if (!rgb.isContinuous()) {
    rgb = rgb.clone();
  }
  std::memcpy(m.tex_rgb + m.tex_adr[texId], rgb.data, static_cast<std::size_t>(3) * w * h);
}

namespace
{

//! Largest side (px) of a PNG or JPEG texture file accepted; MuJoCo textures are far smaller.
constexpr std::uint32_t kMaxTextureFileSide = 16384;
/*!
  Most pixels accepted (2^26, 67 Mpx: a 201 MB BGR image). fuzz_texture peaked at 2 GB of memory; a
  159-byte JPEG declaring 16384 x 16384 px, made by hand, made the decoder fill 1.8 GB in 5.8 s.
*/
constexpr std::uint64_t kMaxTextureFilePixels = std::uint64_t{1} << 26;

// Throws when a file declares more than kMaxTextureFileSide pixels on a side or kMaxTextureFilePixels in all.
void checkDeclaredSize(const std::string &imagePath, std::uint32_t width, std::uint32_t height)
{
  if (width > kMaxTextureFileSide || height > kMaxTextureFileSide ||
      std::uint64_t{width} * height > kMaxTextureFilePixels) {
    throw Exception(Exception::Code::IoError, "siftvs::sim::replaceTexture: image '" + imagePath + "' declares " +
                                                  std::to_string(width) + " x " + std::to_string(height) +
                                                  " pixels, more than " + std::to_string(kMaxTextureFileSide) +
                                                  " per side or " + std::to_string(kMaxTextureFilePixels) + " in all");
  }
}

// A big-endian integer of `bytes` bytes (at most 4) read from `file`; false at the end of the file.
bool readBigEndian(std::ifstream &file, int bytes, std::uint32_t &value)
{
  value = 0;
  for (int k = 0; k < bytes; ++k) {
    const int c = file.get();
    if (c == std::char_traits<char>::eof()) {
      return false;
    }
    value = (value << 8) | static_cast<std::uint32_t>(c);
  }
  return true;
}

// Walks a JPEG's marker segments from after SOI to its frame header (SOFn) and checks the size it
// declares; each segment is skipped by its length, so only a few bytes per segment are read.
void checkJpegFrame(const std::string &imagePath, std::ifstream &file)
{
  file.clear();
  file.seekg(2);
  for (;;) {
    std::uint32_t marker = 0;
    do { // fill bytes 0xFF may precede a marker
      if (!readBigEndian(file, 1, marker)) {
        break;
      }
    } while (marker == 0xff);
    const bool isFrame = marker >= 0xc0 && marker <= 0xcf && marker != 0xc4 && marker != 0xc8 && marker != 0xcc;
    std::uint32_t length = 0;
    if (!file || marker == 0xda || marker == 0xd9 || !readBigEndian(file, 2, length) || length < 2) {
      throw Exception(Exception::Code::IoError, "siftvs::sim::replaceTexture: cannot read image '" + imagePath +
                                                    "' (a JPEG without a valid frame header before its data)");
    }
    if (isFrame) {
      std::uint32_t precision = 0, height = 0, width = 0;
      if (!readBigEndian(file, 1, precision) || !readBigEndian(file, 2, height) || !readBigEndian(file, 2, width)) {
        throw Exception(Exception::Code::IoError, "siftvs::sim::replaceTexture: cannot read image '" + imagePath +
                                                      "' (truncated JPEG frame header)");
      }
      checkDeclaredSize(imagePath, width, height);
      return;
    }
    file.seekg(static_cast<std::streamoff>(length) - 2, std::ios::cur);
  }
}

// Only PNG and JPEG are read, and the size each declares is checked first: cv::imread allocates the
// header's size before it reads any data, so a 15-byte PBM header claiming 899 969 x 969 pixels made it
// allocate 2.6 GB (fuzz_texture).
void checkImageHeader(const std::string &imagePath)
{
  std::array<unsigned char, 24> head{};
  std::ifstream file(imagePath, std::ios::binary);
  file.read(reinterpret_cast<char *>(head.data()), static_cast<std::streamsize>(head.size()));
  const auto got = static_cast<std::size_t>(file.gcount());
  const std::array<unsigned char, 8> png{0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (got >= 24 && std::equal(png.begin(), png.end(), head.begin())) {
    const auto be32 = [&](std::size_t at) {
      return (std::uint32_t{head[at]} << 24) | (std::uint32_t{head[at + 1]} << 16) |
             (std::uint32_t{head[at + 2]} << 8) | std::uint32_t{head[at + 3]};
    };
    checkDeclaredSize(imagePath, be32(16), be32(20));
    return;
  }
  if (got >= 3 && head[0] == 0xff && head[1] == 0xd8 && head[2] == 0xff) {
    checkJpegFrame(imagePath, file);
    return;
  }
  throw Exception(Exception::Code::IoError, "siftvs::sim::replaceTexture: cannot read image '" + imagePath +
                                                "' (missing, or not a PNG or JPEG file)");
}

} // namespace

// IMREAD_COLOR drops alpha and expands grey, so every decodable file becomes 3-channel BGR.
void replaceTexture(mjModel &m, int texId, const std::string &imagePath)
{
  checkTexture(m, texId);
  checkImageHeader(imagePath);
  cv::Mat image;
  try {
    image = cv::imread(imagePath, cv::IMREAD_COLOR);
  }
  catch (const cv::Exception &e) {
    // OpenCV throws, rather than returning an empty image, for a header whose size exceeds its
    // limits (found by fuzz_texture: a PBM header claiming 555 555 555 columns)
    throw Exception(Exception::Code::IoError,
                    "siftvs::sim::replaceTexture: cannot read image '" + imagePath + "': " + e.what());
  }
  if (image.empty()) {
    throw Exception(Exception::Code::IoError,
                    "siftvs::sim::replaceTexture: cannot read image '" + imagePath + "' (missing or not decodable)");
  }
  replaceTexture(m, texId, image);
}

// tex_rgb is RGB, top row first.
cv::Mat textureImage(const mjModel &m, int texId)
{
  checkTexture(m, texId);
  const cv::Mat rgb(m.tex_height[texId], m.tex_width[texId], CV_8UC3, m.tex_rgb + m.tex_adr[texId]);
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  return bgr;
}

} // namespace siftvs::sim
