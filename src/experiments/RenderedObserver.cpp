#include <siftvs/experiments/RenderedObserver.h>

#include <chrono>
#include <cstring>

#include <opencv2/imgproc.hpp>


namespace siftvs::experiments
{
namespace
{

using Clock = std::chrono::steady_clock;

// ms since a time point
double msSince(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }


// the match's stats with the render time already measured
void keepRender(const control::ObservationStats &match, control::ObservationStats &stats)
{
  const double render = stats.times.render;
  stats = match;
  stats.times.render = render;
}

} // namespace


// the scene's camera and a matcher with its reference
RenderedObserver::RenderedObserver(sim::SceneSetup &scene, perception::SiftMatcher &matcher)
  : m_scene(scene), m_matcher(matcher)
{}


// image and correspondence perturbations from now on
void RenderedObserver::setPerturbations(const Perturbations &p, const vpCameraParameters &cam)
{
  p.validate();
  m_perturber = p.touchesImages() ? std::make_unique<ImagePerturber>(p, cam) : nullptr;
  m_wrong = p.wrongMatches > 0.0 ? std::make_unique<WrongMatchInjector>(p.wrongMatches, p.seed) : nullptr;
  m_perturbationSeed = p.seed;
}


// every stream from the run's seed
void RenderedObserver::reseedPerturbations(unsigned int runSeed)
{
  const unsigned int seed = runPerturbationSeed(m_perturbationSeed, runSeed);
  if (m_perturber) {
    m_perturber->reseed(seed);
  }
  if (m_wrong) {
    m_wrong->reseed(seed);
  }
}


// colour rendered once, grey converted the same way for the reference and every current image
const cv::Mat &RenderedObserver::renderGray(bool current)
{
  m_scene.renderer().renderBgr(m_scene.model().data(), m_scene.cameraId(), m_bgr);
  cv::cvtColor(m_bgr, m_gray, cv::COLOR_BGR2GRAY);
  if (m_perturber) {
    m_perturber->apply(m_gray, current);
  }
  return m_gray;
}


// render, then match; the stats describe a failed match too
void RenderedObserver::observe(Correspondences &out)
{
  m_stats = control::ObservationStats{};
  const auto t0 = Clock::now();
  renderGray(true);
  m_stats.times.render = msSince(t0);
  try {
    m_matcher.match(m_gray, out);
  }
  catch (...) {
    keepRender(perception::observationStats(m_matcher.lastStats()), m_stats);
    throw;
  }
  keepRender(perception::observationStats(m_matcher.lastStats()), m_stats);
  if (m_wrong) {
    m_wrong->apply(out);
  }
}


// render, then the grey image copied out (rows of the same size: no reallocation after the first)
void RenderedObserver::observeImage(vpImage<unsigned char> &out)
{
  m_stats = control::ObservationStats{};
  const auto t0 = Clock::now();
  renderGray(true);
  const auto t1 = Clock::now();
  const auto rows = static_cast<unsigned int>(m_gray.rows), cols = static_cast<unsigned int>(m_gray.cols);
  if (out.getRows() != rows || out.getCols() != cols) {
    out.resize(rows, cols);
  }
  for (unsigned int i = 0; i < rows; ++i) {
    std::memcpy(out[i], m_gray.ptr<unsigned char>(static_cast<int>(i)), cols);
  }
  m_stats.times.render = std::chrono::duration<double, std::milli>(t1 - t0).count();
  m_stats.times.extract = msSince(t1);
}

} // namespace siftvs::experiments
