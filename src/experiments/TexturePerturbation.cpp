#include <siftvs/experiments/TexturePerturbation.h>

#include <array>
#include <cmath>
#include <random>

#include <opencv2/imgproc.hpp>

#include <siftvs/Exception.h>

#include "Numeric.h"

namespace siftvs::experiments
{
namespace
{

// the streams of the parts: each part its own, so a part alone draws what it draws within Vitvs
enum Stream : std::uint64_t
{
  kEraseStream = 1,
  kBrightnessStream = 2,
  kContrastStream = 3,
  kNoiseStream = 4
};

// uniform in [0, 1) from 53 random bits (the standard fixes mt19937_64's output, not its distributions')
double unit(std::mt19937_64 &engine) { return detail::unitFrom53Bits(engine()); }

// uniform in [a, b)
double uniform(std::mt19937_64 &engine, double a, double b) { return a + (b - a) * unit(engine); }

// the ranges must describe distributions
void check(const TexturePerturbationRanges &r)
{
  const auto require = [](bool ok, const char *what) {
    if (!ok) {
      throw Exception(Exception::Code::InvalidArgument, std::string("texture perturbation: ") + what);
    }
  };
  require(r.eraseProbability >= 0.0 && r.eraseProbability <= 1.0, "the erase probability must be in [0, 1]");
  require(r.eraseMinArea > 0.0 && r.eraseMinArea <= r.eraseMaxArea && r.eraseMaxArea < 1.0,
          "the erased area fractions must satisfy 0 < min <= max < 1");
  require(r.eraseMinAspect > 0.0 && r.eraseMinAspect <= r.eraseMaxAspect && std::isfinite(r.eraseMaxAspect),
          "the erased aspect ratios must satisfy 0 < min <= max");
  require(r.brightnessMin > 0.0 && r.brightnessMin <= r.brightnessMax && std::isfinite(r.brightnessMax),
          "the brightness factors must satisfy 0 < min <= max");
  require(r.contrastMin >= 0.0 && r.contrastMin <= r.contrastMax && std::isfinite(r.contrastMax),
          "the contrast factors must satisfy 0 <= min <= max");
  require(r.noiseSigma >= 0.0 && r.noiseSigma <= 1.0, "the noise std must be in [0, 1] of full scale");
}

// RandomErasing's rectangle, or an empty one when it draws none
cv::Rect eraseRectangle(const cv::Size &size, const TexturePerturbationRanges &r, std::mt19937_64 &engine)
{
  if (unit(engine) >= r.eraseProbability) {
    return {};
  }
  const double area = static_cast<double>(size.area());
  const double logMin = std::log(r.eraseMinAspect), logMax = std::log(r.eraseMaxAspect);
  for (int attempt = 0; attempt < 10; ++attempt) {
    const double target = area * uniform(engine, r.eraseMinArea, r.eraseMaxArea);
    const double aspect = std::exp(uniform(engine, logMin, logMax));
    const int h = static_cast<int>(std::lround(std::sqrt(target * aspect)));
    const int w = static_cast<int>(std::lround(std::sqrt(target / aspect)));
    if (h >= 1 && w >= 1 && h < size.height && w < size.width) {
      const int top = static_cast<int>(unit(engine) * (size.height - h + 1));
      const int left = static_cast<int>(unit(engine) * (size.width - w + 1));
      return {left, top, w, h};
    }
  }
  return {};
}

// the mean grey level (BT.601 weights for colour, as torchvision's rgb_to_grayscale)
double meanGrey(const cv::Mat &image)
{
  const cv::Scalar m = cv::mean(image);
  if (image.channels() == 1) {
    return m[0];
  }
  return 0.114 * m[0] + 0.587 * m[1] + 0.299 * m[2]; // OpenCV stores BGR
}


// values into [0, 255], any number of channels (MatExpr's min and max are for one channel)
void clampToFullScale(cv::Mat &work)
{
  cv::threshold(work, work, 255.0, 255.0, cv::THRESH_TRUNC);
  cv::threshold(work, work, 0.0, 0.0, cv::THRESH_TOZERO);
}

} // namespace


// from the name table
std::string toString(TexturePerturbation kind) { return nameOf(kind); }


// erase, brightness, contrast, noise: each part from its own stream of the seed
TexturePerturbationDraw perturbTexture(const cv::Mat &clean, TexturePerturbation kind, std::uint64_t seed, cv::Mat &out,
                                       const TexturePerturbationRanges &ranges)
{
  if (clean.empty() || clean.depth() != CV_8U || (clean.channels() != 1 && clean.channels() != 3)) {
    throw Exception(Exception::Code::InvalidArgument,
                    "texture perturbation: the texture must be a non-empty 8-bit image with 1 or 3 channels");
  }
  check(ranges);
  const auto stream = [seed](Stream s) { return std::mt19937_64(detail::splitMix64(detail::splitMix64(seed) ^ s)); };
  const bool all = kind == TexturePerturbation::Vitvs;
  TexturePerturbationDraw draw;
  cv::Mat work;
  clean.convertTo(work, CV_32F);
  if (all || kind == TexturePerturbation::Erase) {
    std::mt19937_64 engine = stream(kEraseStream);
    draw.erasedRect = eraseRectangle(clean.size(), ranges, engine);
    draw.erased = !draw.erasedRect.empty();
    if (draw.erased) {
      work(draw.erasedRect).setTo(cv::Scalar::all(0.0));
      draw.erasedFraction = static_cast<double>(draw.erasedRect.area()) / static_cast<double>(clean.size().area());
    }
  }
  if (all || kind == TexturePerturbation::BrightnessContrast) {
    std::mt19937_64 brightness = stream(kBrightnessStream), contrast = stream(kContrastStream);
    draw.brightness = uniform(brightness, ranges.brightnessMin, ranges.brightnessMax);
    draw.contrast = uniform(contrast, ranges.contrastMin, ranges.contrastMax);
    work.convertTo(work, CV_32F, draw.brightness);
    clampToFullScale(work);
    const double mean = meanGrey(work);
    work.convertTo(work, CV_32F, draw.contrast, (1.0 - draw.contrast) * mean);
    clampToFullScale(work);
  }
  if (all || kind == TexturePerturbation::StaticNoise) {
    draw.noiseSigma = 255.0 * ranges.noiseSigma;
    cv::Mat noise(work.size(), work.type());
    cv::RNG rng(detail::splitMix64(seed ^ kNoiseStream));
    rng.fill(noise, cv::RNG::NORMAL, 0.0, draw.noiseSigma);
    work += noise;
  }
  work.convertTo(out, clean.type()); // rounds and saturates to 0..255
  return draw;
}

} // namespace siftvs::experiments
