#include "GeometricVerifier.h"

#include <algorithm>
#include <cstddef>

#include <opencv2/calib3d.hpp>

namespace siftvs::perception
{

namespace
{

// OpenCV method flag of an estimator for a homography (RANSAC's) or a fundamental matrix (FM_RANSAC's)
int methodFlag(Estimator estimator, Geometry geometry)
{
  switch (estimator) {
  case Estimator::Ransac:
    return geometry == Geometry::Fundamental ? static_cast<int>(cv::FM_RANSAC) : static_cast<int>(cv::RANSAC);
  case Estimator::UsacDefault:
    return cv::USAC_DEFAULT;
  case Estimator::UsacFast:
    return cv::USAC_FAST;
  case Estimator::UsacAccurate:
    return cv::USAC_ACCURATE;
  }
  return cv::RANSAC;
}

} // namespace

// only the estimator fields of the options are used
GeometricVerifier::GeometricVerifier(const MatchOptions &options) : m_options(options) { validate(m_options); }

// RANSAC on reference → current positions, then compacts the match list to the inliers
void GeometricVerifier::verify(const std::vector<cv::KeyPoint> &current, const std::vector<cv::KeyPoint> &reference,
                               std::vector<std::pair<int, int>> &matches, cv::Mat &model)
{
  model.release();
  m_lastKeptHomography = false;
  m_lastModelIsHomography = false;
  if (m_options.geometry == Geometry::None) {
    return;
  }
  if (matches.size() < static_cast<std::size_t>(minimumModelMatches(m_options.geometry))) {
    matches.clear();
    return;
  }
  m_refPts.clear();
  m_curPts.clear();
  for (const auto &[ic, ir] : matches) {
    m_curPts.push_back(current[static_cast<std::size_t>(ic)].pt);
    m_refPts.push_back(reference[static_cast<std::size_t>(ir)].pt);
  }
  m_mask.assign(matches.size(), 0);
  const int method = methodFlag(m_options.estimator, m_options.geometry);
  if (m_options.geometry == Geometry::Homography) {
    model = cv::findHomography(m_refPts, m_curPts, method, m_options.ransacThresholdPx, m_mask,
                               m_options.ransacMaxIterations, m_options.ransacConfidence);
    rescoreClassicRansacHomography(model, m_mask);
    m_lastModelIsHomography = !model.empty();
  }
  else {
    model = cv::findFundamentalMat(m_refPts, m_curPts, method, m_options.ransacThresholdPx, m_options.ransacConfidence,
                                   m_options.ransacMaxIterations, m_mask);
    keepHomographyInliersWithoutParallax(method, model);
  }
  // no model (degenerate sample, e.g. all points collinear): nothing can be trusted
  if (model.empty()) {
    matches.clear();
    return;
  }
  std::size_t kept = 0;
  for (std::size_t k = 0; k < matches.size(); ++k) {
    if (m_mask[k] != 0) {
      matches[kept++] = matches[k];
    }
  }
  matches.resize(kept);
}

// F's inliers must outnumber a homography's by fundamentalMinGain, else the view has too little parallax for F;
// with no F at all (an exact copy: every F = [e]x fits and USAC returns none) the homography is the model
void GeometricVerifier::keepHomographyInliersWithoutParallax(int method, cv::Mat &model)
{
  m_lastKeptHomography = false;
  const cv::Mat H = cv::findHomography(m_refPts, m_curPts, method, m_options.ransacThresholdPx, m_homographyMask,
                                       m_options.ransacMaxIterations, m_options.ransacConfidence);
  if (H.empty()) {
    return;
  }
  rescoreClassicRansacHomography(H, m_homographyMask);
  const auto count = [](const std::vector<unsigned char> &mask) {
    return static_cast<double>(std::count_if(mask.begin(), mask.end(), [](unsigned char m) { return m != 0; }));
  };
  if (model.empty()) {
    model = H;
    m_lastModelIsHomography = true;
  }
  else if (count(m_mask) > (1.0 + m_options.fundamentalMinGain) * count(m_homographyMask)) {
    return;
  }
  m_mask.swap(m_homographyMask);
  m_lastKeptHomography = true;
}

// classic RANSAC refits H (least squares, then Levenberg-Marquardt) to its best 4-point sample's inliers but returns
// that sample's mask: score every match against the returned H instead (OpenCV's test: squared error <= threshold²)
void GeometricVerifier::rescoreClassicRansacHomography(const cv::Mat &H, std::vector<unsigned char> &mask) const
{
  if (m_options.estimator != Estimator::Ransac || H.empty()) {
    return;
  }
  const cv::Matx33d h(H);
  const double maxSquared = m_options.ransacThresholdPx * m_options.ransacThresholdPx;
  for (std::size_t k = 0; k < mask.size(); ++k) {
    const cv::Point2f &p = m_refPts[k];
    const cv::Vec3d q = h * cv::Vec3d(p.x, p.y, 1.0);
    const double du = q[0] / q[2] - m_curPts[k].x;
    const double dv = q[1] / q[2] - m_curPts[k].y;
    // a point mapped to infinity (q[2] = 0) gives inf or NaN, which fails the test
    mask[k] = du * du + dv * dv <= maxSquared ? 1 : 0;
  }
}

} // namespace siftvs::perception
