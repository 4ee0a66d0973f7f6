#include <siftvs/perception/GeometricVerifier.h>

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
  }
  else {
    model = cv::findFundamentalMat(m_refPts, m_curPts, method, m_options.ransacThresholdPx, m_options.ransacConfidence,
                                   m_options.ransacMaxIterations, m_mask);
    if (!model.empty()) {
      keepHomographyInliersWithoutParallax(method);
    }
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

// F's inliers must outnumber a homography's by fundamentalMinGain, else the view has too little parallax for F
void GeometricVerifier::keepHomographyInliersWithoutParallax(int method)
{
  m_lastKeptHomography = false;
  const cv::Mat H = cv::findHomography(m_refPts, m_curPts, method, m_options.ransacThresholdPx, m_homographyMask,
                                       m_options.ransacMaxIterations, m_options.ransacConfidence);
  if (H.empty()) {
    return;
  }
  const auto count = [](const std::vector<unsigned char> &mask) {
    return static_cast<double>(std::count_if(mask.begin(), mask.end(), [](unsigned char m) { return m != 0; }));
  };
  if (count(m_mask) <= (1.0 + m_options.fundamentalMinGain) * count(m_homographyMask)) {
    m_mask.swap(m_homographyMask);
    m_lastKeptHomography = true;
  }
}

} // namespace siftvs::perception
