#include <siftvs/perception/MemoryObserver.h>

#include <algorithm>
#include <chrono>
#include <string>
#include <utility>

#include <siftvs/Exception.h>
#include <siftvs/control/EssentialMatrixController.h>
#include <siftvs/control/PlaneHomographyController.h>
#include <siftvs/perception/SiftMatcher.h>

#include "ImageInput.h"
#include "SiftExtractor.h"
#include "SiftMatcherInternals.h"
#include "ViewLocalizer.h"

namespace siftvs::perception
{
namespace
{

using Clock = std::chrono::steady_clock;

// ms since a time point
double msSince(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }


// the localization settings a search can use
void validate(const LocalizeOptions &o)
{
  if (o.candidates < 1 || o.maxChecks < 1 || !(o.ratio > 0.0 && o.ratio <= 1.0)) {
    throw Exception(Exception::Code::InvalidArgument,
                    "MemoryObserver: localization needs >= 1 candidate, >= 1 check and a ratio in (0, 1]");
  }
}


// the memory's references, in view order
std::vector<std::shared_ptr<const Reference>> referencesOf(const VisualMemory &memory)
{
  std::vector<std::shared_ptr<const Reference>> refs;
  for (std::size_t i = 0; i < memory.size(); ++i) {
    refs.push_back(memory.reference(i));
  }
  return refs;
}

} // namespace


//! The memory, the camera's image, a matcher per view (made on first use), the index.
class MemoryObserver::Impl
{
public:
  Impl(std::shared_ptr<const VisualMemory> memory, Grabber grab, const MatchOptions &match,
       const LocalizeOptions &localize)
    : m_memory(std::move(memory)),
      m_grab(std::move(grab)),
      m_match(match),
      m_localize(localize),
      m_localizer(referencesOf(*m_memory)),
      m_extractor(m_memory->siftOptions()),
      m_matchers(m_memory->size())
  {}

  //! The matcher of \p view, sharing the memory's reference.
  SiftMatcher &matcherOf(std::size_t view)
  {
    if (view >= m_matchers.size()) {
      throw Exception(Exception::Code::InvalidArgument, "MemoryObserver: view " + std::to_string(view) +
                                                            " out of range (" + std::to_string(m_matchers.size()) +
                                                            " key views)");
    }
    if (!m_matchers[view]) {
      m_matchers[view] = std::make_unique<SiftMatcher>(m_memory->reference(view), m_match);
    }
    return *m_matchers[view];
  }

  //! The captured image's SIFT features, extracted on the first use after capture() only.
  ExtractedFeatures features()
  {
    if (!m_extracted) {
      const auto t0 = Clock::now();
      m_extractor.extract(grayView(m_image), m_keypoints, m_descriptors);
      m_extractMs = msSince(t0);
      m_extracted = true;
    }
    return ExtractedFeatures{m_keypoints, m_descriptors};
  }

  //! The stats of the last match, with the capture's and the extraction's times on the first observation after
  //! capture().
  void recordStats(const SiftMatcher &matcher)
  {
    m_stats = observationStats(matcher.lastStats());
    m_stats.times.render = m_captureMs;
    m_stats.times.extract += m_extractMs;
    m_captureMs = 0.0;
    m_extractMs = 0.0;
  }

  std::shared_ptr<const VisualMemory> m_memory;
  Grabber m_grab;
  MatchOptions m_match;
  LocalizeOptions m_localize;
  ViewLocalizer m_localizer;
  SiftExtractor m_extractor;
  std::vector<std::unique_ptr<SiftMatcher>> m_matchers;
  vpImage<unsigned char> m_image;
  double m_captureMs = 0.0;
  bool m_captured = false;
  control::ObservationStats m_stats;
  std::vector<cv::KeyPoint> m_keypoints; // the captured image's features, once extracted
  cv::Mat m_descriptors;
  bool m_extracted = false;
  double m_extractMs = 0.0;
  std::vector<std::size_t> m_votes;
  Correspondences m_scratch;
};


// checked, then the index over every view
MemoryObserver::MemoryObserver(std::shared_ptr<const VisualMemory> memory, Grabber grab, const MatchOptions &match,
                               const LocalizeOptions &localize)
{
  if (!memory) {
    throw Exception(Exception::Code::InvalidArgument, "MemoryObserver: no memory");
  }
  if (!grab) {
    throw Exception(Exception::Code::InvalidArgument, "MemoryObserver: no grabber");
  }
  perception::validate(match);
  validate(localize);
  m_impl = std::make_unique<Impl>(std::move(memory), std::move(grab), match, localize);
}

MemoryObserver::~MemoryObserver() = default;

// the memory's
std::size_t MemoryObserver::viewCount() const { return m_impl->m_memory->size(); }
const control::ViewGraph &MemoryObserver::graph() const { return m_impl->m_memory->graph(); }
std::size_t MemoryObserver::goal() const { return m_impl->m_memory->goal(); }
const vpImage<unsigned char> &MemoryObserver::image() const { return m_impl->m_image; }
const VisualMemory &MemoryObserver::memory() const { return *m_impl->m_memory; }
const control::ObservationStats &MemoryObserver::lastStats() const { return m_impl->m_stats; }


// one image from the camera, of the memory's size
void MemoryObserver::capture()
{
  const auto t0 = Clock::now();
  m_impl->m_grab(m_impl->m_image);
  m_impl->m_captureMs = msSince(t0);
  m_impl->m_extracted = false;
  const vpImage<unsigned char> &first = m_impl->m_memory->view(0).image;
  if (m_impl->m_image.getWidth() != first.getWidth() || m_impl->m_image.getHeight() != first.getHeight()) {
    m_impl->m_captured = false;
    throw Exception(Exception::Code::InvalidArgument,
                    "MemoryObserver: the camera gave a " + std::to_string(m_impl->m_image.getWidth()) + "x" +
                        std::to_string(m_impl->m_image.getHeight()) + " image, the memory's views are " +
                        std::to_string(first.getWidth()) + "x" + std::to_string(first.getHeight()));
  }
  m_impl->m_captured = true;
}


// votes through the index, then a full match of the best-voted views
std::vector<control::ViewCandidate> MemoryObserver::localize()
{
  Impl &m = *m_impl;
  if (!m.m_captured) {
    throw Exception(Exception::Code::NotInitialized, "MemoryObserver: localize() before capture()");
  }
  const ExtractedFeatures features = m.features();
  const double extractMs = m.m_extractMs;
  m.m_extractMs = 0.0;
  const auto t1 = Clock::now();
  m.m_localizer.vote(m.m_descriptors, m.m_localize, m.m_votes);
  std::vector<std::size_t> verify = ViewLocalizer::best(m.m_votes, m.m_localize.candidates);
  if (std::find(verify.begin(), verify.end(), m.m_memory->goal()) == verify.end()) {
    verify.push_back(m.m_memory->goal()); // a start that sees the goal may servo to it directly
  }
  std::vector<control::ViewCandidate> candidates;
  for (const std::size_t view : verify) {
    SiftMatcher &matcher = m.matcherOf(view);
    matcher.resetTracking();
    try {
      if (matcher.detectionOptions() == m.m_extractor.options()) {
        SiftMatcherInternals::matchExtracted(matcher, m.m_image, features, m.m_scratch);
      }
      else { // a sparse view detects at full resolution: the shared features are not its own
        matcher.match(m.m_image, m.m_scratch);
      }
    }
    catch (const Exception &e) {
      if (e.code() == Exception::Code::TooFewCorrespondences) {
        continue;
      }
      throw;
    }
    const MatchStats &s = matcher.lastStats();
    const double ratio =
        s.mutualMatches > 0 ? std::min(1.0, double(m.m_scratch.size()) / double(s.mutualMatches)) : 0.0;
    candidates.push_back(control::ViewCandidate{view, m.m_scratch.size(), ratio});
  }
  std::stable_sort(
      candidates.begin(), candidates.end(),
      [](const control::ViewCandidate &a, const control::ViewCandidate &b) { return a.matches > b.matches; });
  m.m_stats = control::ObservationStats{};
  m.m_stats.keypoints = m.m_keypoints.size();
  m.m_stats.times.render = m.m_captureMs;
  m.m_stats.times.extract = extractMs;
  m.m_stats.times.match = msSince(t1);
  m.m_captureMs = 0.0;
  return candidates;
}


// the captured image against one view
void MemoryObserver::observe(std::size_t view, Correspondences &out)
{
  Impl &m = *m_impl;
  if (!m.m_captured) {
    throw Exception(Exception::Code::NotInitialized, "MemoryObserver: observe() before capture()");
  }
  SiftMatcher &matcher = m.matcherOf(view);
  try {
    if (m.m_extracted && matcher.detectionOptions() == m.m_extractor.options()) { // this image's features are
                                                                                  // there already: reused
      SiftMatcherInternals::matchExtracted(matcher, m.m_image, m.features(), out);
    }
    else { // followed after a verified frame, as one reference is (FollowOptions), else detected by the matcher
      matcher.match(m.m_image, out);
    }
  }
  catch (...) {
    m.recordStats(matcher);
    throw;
  }
  m.recordStats(matcher);
}


// every view's tracking forgotten
void MemoryObserver::reset()
{
  for (std::unique_ptr<SiftMatcher> &matcher : m_impl->m_matchers) {
    if (matcher) {
      matcher->resetTracking();
    }
  }
}


// the method for the goal, the plane's homography for the intermediate views that have one
control::RouteFollower::ControllerFactory routeControllers(std::shared_ptr<const VisualMemory> memory,
                                                           const control::ControllerConfig &config, Geometry legs)
{
  if (!memory) {
    throw Exception(Exception::Code::InvalidArgument, "routeControllers: no memory");
  }
  return [memory, config, legs](std::size_t view) -> std::unique_ptr<control::TwistController> {
    const KeyView &k = memory->view(view);
    if (view != memory->goal() && k.plane) {
      if (legs == Geometry::Fundamental) {
        return std::make_unique<control::EssentialMatrixController>(*k.plane, config.gain, config.maxLinear,
                                                                    config.maxAngular);
      }
      return std::make_unique<control::PlaneHomographyController>(*k.plane, config.gain, config.maxLinear,
                                                                  config.maxAngular);
    }
    control::ControllerConfig c = config;
    c.desiredDepth = k.desiredDepth;
    return control::makeController(c);
  };
}

} // namespace siftvs::perception
