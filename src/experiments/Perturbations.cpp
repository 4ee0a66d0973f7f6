#include <siftvs/experiments/Perturbations.h>

#include <cmath>
#include <cstdint>
#include <string>

#include <opencv2/imgproc.hpp>

#include <siftvs/Exception.h>

#include "Numeric.h"

namespace siftvs::experiments
{

// the ranges each perturbation makes sense in
void Perturbations::validate() const
{
  const auto require = [](bool ok, const char *what) {
    if (!ok) {
      throw Exception(Exception::Code::InvalidArgument, std::string("perturbations: ") + what);
    }
  };
  require(imageNoise >= 0.0 && imageNoise <= 128.0, "image noise must be in [0, 128] grey levels");
  require(blur >= 0.0 && blur <= 20.0, "blur must be in [0, 20] px");
  require(std::abs(distortion) <= 1.0, "distortion k1 must be in [-1, 1]");
  require(occluder >= 0.0 && occluder < 1.0, "the occluder must cover a fraction in [0, 1) of the width");
  require(lightIntensity > 0.0 && lightIntensity <= 10.0, "light intensity must be in (0, 10]");
  require(std::abs(lightAzimuthDeg) <= 360.0, "light azimuth must be in [-360, 360] deg");
  require(intrinsicsError > -0.9 && intrinsicsError < 10.0, "intrinsics error must be in (-0.9, 10)");
  require(depthError > -0.9 && depthError < 10.0, "depth error must be in (-0.9, 10)");
  require(wrongMatches >= 0.0 && wrongMatches < 1.0, "wrong matches must be a fraction in [0, 1)");
}


// focal and principal point scaled
vpCameraParameters perturbedIntrinsics(const vpCameraParameters &cam, double error)
{
  vpCameraParameters wrong;
  wrong.initPersProjWithoutDistortion(cam.get_px() * (1.0 + error), cam.get_py() * (1.0 + error),
                                      cam.get_u0() * (1.0 + error), cam.get_v0() * (1.0 + error));
  return wrong;
}


// SplitMix64's finalizer over both seeds: neighbouring runs get unrelated streams
unsigned int runPerturbationSeed(unsigned int base, unsigned int run)
{
  return static_cast<unsigned int>(detail::splitMix64(static_cast<std::uint64_t>(base) << 32 | run) >> 32);
}


// the settings and the true intrinsics
ImagePerturber::ImagePerturber(const Perturbations &p, const vpCameraParameters &cam)
  : m_p(p), m_cam(cam), m_rng(p.seed)
{}


// for each distorted pixel, the undistorted one it shows: x_d = x (1 + k1 r^2) inverted radially
void ImagePerturber::buildDistortionMaps(const cv::Size &size)
{
  const double k1 = m_p.distortion;
  const double px = m_cam.get_px(), py = m_cam.get_py(), u0 = m_cam.get_u0(), v0 = m_cam.get_v0();
  // barrel distortion folds the image beyond r = 1/sqrt(-3 k1), where r (1 + k1 r^2) peaks
  if (k1 < 0.0) {
    const double cornerX = std::max(u0, size.width - 1 - u0) / px, cornerY = std::max(v0, size.height - 1 - v0) / py;
    const double corner = std::hypot(cornerX, cornerY);
    const double limit = -std::pow(2.0 / (3.0 * corner), 2) / 3.0;
    if (k1 < limit) {
      throw Exception(Exception::Code::InvalidArgument,
                      "perturbations: distortion k1 = " + std::to_string(k1) +
                          " folds this image over itself (its corners are " + std::to_string(corner) +
                          " from the axis); barrel distortion needs k1 >= " + std::to_string(limit));
    }
  }
  m_mapX.create(size, CV_32FC1);
  m_mapY.create(size, CV_32FC1);
  for (int v = 0; v < size.height; ++v) {
    for (int u = 0; u < size.width; ++u) {
      const double xd = (u - u0) / px, yd = (v - v0) / py;
      const double rd = std::hypot(xd, yd);
      // Newton on g(r) = r + k1 r^3 - rd from r = rd: monotone (g concave for k1 < 0, convex for
      // k1 > 0, increasing on the image) and quadratic near the root
      double r = rd;
      for (int it = 0; it < 20; ++it) {
        const double step = (r + k1 * r * r * r - rd) / (1.0 + 3.0 * k1 * r * r);
        r -= step;
        if (std::abs(step) < 1e-12) {
          break;
        }
      }
      const double scale = rd > 0.0 ? r / rd : 1.0;
      m_mapX.at<float>(v, u) = static_cast<float>(xd * scale * px + u0);
      m_mapY.at<float>(v, u) = static_cast<float>(yd * scale * py + v0);
    }
  }
}


// distortion, blur, noise, occluder
void ImagePerturber::apply(cv::Mat &gray, bool currentFrame)
{
  if (m_p.distortion != 0.0) {
    if (m_mapX.size() != gray.size()) {
      buildDistortionMaps(gray.size());
    }
    cv::remap(gray, m_undistorted, m_mapX, m_mapY, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
    m_undistorted.copyTo(gray);
  }
  if (m_p.blur > 0.0) {
    cv::GaussianBlur(gray, gray, cv::Size(0, 0), m_p.blur);
  }
  if (m_p.imageNoise > 0.0) {
    m_noise.create(gray.size(), CV_16SC1);
    m_rng.fill(m_noise, cv::RNG::NORMAL, 0.0, m_p.imageNoise);
    gray.convertTo(m_sum, CV_16SC1);
    m_sum += m_noise;
    m_sum.convertTo(gray, CV_8UC1); // saturates to 0..255
  }
  if (currentFrame && m_p.occluder > 0.0) {
    const int width = std::max(1, static_cast<int>(std::lround(m_p.occluder * gray.cols)));
    const double phase = 0.5 * (1.0 - std::cos(2.0 * detail::kPi * m_frame / kOccluderPeriod)); // 0 -> 1 -> 0
    const int left = static_cast<int>(std::lround(phase * (gray.cols - width)));
    gray(cv::Rect(left, 0, width, gray.rows)).setTo(cv::Scalar(40));
    ++m_frame;
  }
}


// a new run: the noise from its own seed, the occluder from the start of its sweep
void ImagePerturber::reseed(unsigned int seed)
{
  m_rng = cv::RNG(seed);
  m_frame = 0;
}


// a fraction and its generator
WrongMatchInjector::WrongMatchInjector(double fraction, unsigned int seed) : m_fraction(fraction), m_rng(seed) {}


// another correspondence's current keypoint for a fraction of them
void WrongMatchInjector::apply(Correspondences &c)
{
  if (m_fraction <= 0.0 || c.size() < 2) {
    return;
  }
  m_clean = c;
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::uniform_int_distribution<std::size_t> pick(0, c.size() - 1);
  for (std::size_t i = 0; i < c.size(); ++i) {
    if (unit(m_rng) < m_fraction) {
      std::size_t j = pick(m_rng);
      j = j == i ? (j + 1) % c.size() : j;
      c[i].current = m_clean[j].current;
    }
  }
}

// the inner observer and what to change
PerturbedObserver::PerturbedObserver(control::Observer &inner, const Perturbations &p, const vpCameraParameters &cam)
  : m_inner(inner),
    m_true(cam),
    m_wrong(perturbedIntrinsics(cam, p.intrinsicsError)),
    m_intrinsics(p.intrinsicsError != 0.0),
    m_seed(p.seed),
    m_wrongMatches(p.wrongMatches, p.seed)
{
  p.validate();
}


// pixel with the true intrinsics, then normalized with the wrong ones
SiftPoint PerturbedObserver::reexpress(const SiftPoint &p) const
{
  SiftPoint q = p;
  q.x = (m_true.get_px() * p.x + m_true.get_u0() - m_wrong.get_u0()) / m_wrong.get_px();
  q.y = (m_true.get_py() * p.y + m_true.get_v0() - m_wrong.get_v0()) / m_wrong.get_py();
  q.scale = p.scale * m_true.get_px() / m_wrong.get_px();
  return q;
}


// the inner correspondences, perturbed
void PerturbedObserver::observe(Correspondences &out)
{
  m_inner.observe(out);
  if (m_intrinsics) {
    for (Correspondence &c : out) {
      c.current = reexpress(c.current);
      c.desired = reexpress(c.desired);
    }
  }
  m_wrongMatches.apply(out);
}

} // namespace siftvs::experiments
