// bench_perception: the naive ten-line OpenCV pipeline against siftvs' default SiftMatcher, in the same
// process on the same frames: 20 rendered views of the free-camera scene along a converging 6DOF
// trajectory (RenderedSequence.h), at 320×240, 640×480 and 1280×960; first frame and tracked frames apart.
// Then the levers one at a time at 640×480 (BM_Lever). A summary table with ratios is printed at the end.
// Times are wall clock (what a servo waits for); cpu_ms counters add the CPU time of all of the process'
// threads (the work, less sensitive to other processes on a shared machine). --cv_threads=N sets
// cv::setNumThreads(N) for both pipelines (default: OpenCV's own choice).
// Run: bench_perception [--cv_threads=1] [--benchmark_repetitions=3] [--benchmark_filter=...]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <benchmark/benchmark.h>
#include <opencv2/calib3d.hpp>
#include <opencv2/core/utility.hpp>
#include <opencv2/features2d.hpp>

#include <siftvs/perception/SiftMatcher.h>

#include "Reference.h"

#include "RenderedSequence.h"

namespace
{

using namespace siftvs;
using namespace siftvs::perception;
using Clock = std::chrono::steady_clock;

// milliseconds since a steady_clock instant
double msSince(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

// CPU time of the whole process (every thread), ms
double processCpuMs()
{
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) * 1e3 + static_cast<double>(ts.tv_nsec) * 1e-6;
}

// the project's texture, and the texture of another keypoint density (its coarse detail only), in % of detail
constexpr int kProjectTexture = 100;
constexpr int kCoarseTexture = 8;

// the sequence of one resolution and texture, rendered on first use and kept for the whole run
const bench::RenderedSequence &sequence(int width, int detailPct = kProjectTexture)
{
  static std::map<std::pair<int, int>, std::unique_ptr<bench::RenderedSequence>> cache;
  auto &slot = cache[{width, detailPct}];
  if (!slot) {
    bench::SequenceSpec spec;
    spec.width = width;
    spec.height = width * 3 / 4;
    spec.textureDetail = detailPct / 100.0;
    slot = std::make_unique<bench::RenderedSequence>(bench::recordSequence(spec));
  }
  return *slot;
}

// --- accuracy against the true plane homography ---------------------------------------------------

// median of a copy (NaN when empty)
double median(std::vector<double> v)
{
  if (v.empty()) {
    return std::nan("");
  }
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

// H applied to a pixel
cv::Point2d transfer(const cv::Matx33d &H, const cv::Point2d &p)
{
  const cv::Vec3d q = H * cv::Vec3d(p.x, p.y, 1.0);
  return {q[0] / q[2], q[1] / q[2]};
}

// Jacobian of a pixel homography at p
cv::Matx22d jacobian(const cv::Matx33d &H, const cv::Point2d &p)
{
  const double w = H(2, 0) * p.x + H(2, 1) * p.y + H(2, 2);
  const cv::Point2d q = transfer(H, p);
  return cv::Matx22d(H(0, 0) - q.x * H(2, 0), H(0, 1) - q.x * H(2, 1), H(1, 0) - q.y * H(2, 0),
                     H(1, 1) - q.y * H(2, 1)) *
         (1.0 / w);
}

// per-correspondence errors of a frame against the truth, accumulated over a run
struct Accuracy
{
  std::vector<double> positionPx;        // |H·p_ref − p_cur|
  std::vector<double> scaleRel;          // |size ratio / sqrt|det J| − 1|
  std::vector<double> angleDeg;          // |angle_cur − angle of J^-T applied to the reference gradient direction|
  std::vector<double> positionBySize[4]; // positionPx of current keypoints < 8, 8–16, 16–32, >= 32 px in diameter

  // adds one correspondence (OpenCV keypoints: pixels, diameter, degrees clockwise on screen)
  void add(const cv::KeyPoint &cur, const cv::KeyPoint &ref, const cv::Matx33d &H)
  {
    const cv::Point2d pr(ref.pt.x, ref.pt.y);
    positionPx.push_back(cv::norm(transfer(H, pr) - cv::Point2d(cur.pt.x, cur.pt.y)));
    positionBySize[cur.size < 8.0f ? 0 : cur.size < 16.0f ? 1 : cur.size < 32.0f ? 2 : 3].push_back(positionPx.back());
    const cv::Matx22d J = jacobian(H, pr);
    scaleRel.push_back(std::abs(cur.size / ref.size / std::sqrt(std::abs(cv::determinant(J))) - 1.0));
    const double a = ref.angle * M_PI / 180.0;
    const cv::Vec2d g = J.inv().t() * cv::Vec2d(std::cos(a), std::sin(a)); // SIFT angles follow gradients
    const double d = std::remainder(cur.angle * M_PI / 180.0 - std::atan2(g[1], g[0]), 2.0 * M_PI);
    angleDeg.push_back(std::abs(d) * 180.0 / M_PI);
  }
};

// --- the naive pipeline: what a user writes in ten lines ---------------------------------------------

//! cv::SIFT::create() → BFMatcher(NORM_L2).knnMatch k = 2 → ratio 0.8 → findHomography RANSAC (defaults).
struct NaivePipeline
{
  cv::Ptr<cv::SIFT> sift = cv::SIFT::create();
  std::vector<cv::KeyPoint> refKeypoints;
  cv::Mat refDescriptors;
  // results of the last frame
  std::vector<cv::KeyPoint> keypoints;
  cv::Mat descriptors;
  std::vector<std::pair<int, int>> inliers; // (current, reference)
  double extractMs = 0.0, matchMs = 0.0, verifyMs = 0.0;

  // extracts the reference once
  explicit NaivePipeline(const cv::Mat &reference)
  {
    sift->detectAndCompute(reference, cv::noArray(), refKeypoints, refDescriptors);
  }

  // one frame, timed per stage
  void run(const cv::Mat &frame)
  {
    auto t0 = Clock::now();
    sift->detectAndCompute(frame, cv::noArray(), keypoints, descriptors);
    extractMs = msSince(t0);
    t0 = Clock::now();
    cv::BFMatcher matcher(cv::NORM_L2);
    std::vector<std::vector<cv::DMatch>> knn;
    matcher.knnMatch(descriptors, refDescriptors, knn, 2);
    std::vector<cv::Point2f> refPts, curPts;
    std::vector<std::pair<int, int>> pairs;
    for (const auto &m : knn) {
      if (m.size() == 2 && m[0].distance < 0.8f * m[1].distance) {
        refPts.push_back(refKeypoints[static_cast<std::size_t>(m[0].trainIdx)].pt);
        curPts.push_back(keypoints[static_cast<std::size_t>(m[0].queryIdx)].pt);
        pairs.emplace_back(m[0].queryIdx, m[0].trainIdx);
      }
    }
    matchMs = msSince(t0);
    t0 = Clock::now();
    std::vector<unsigned char> mask;
    inliers.clear();
    if (refPts.size() >= 4) {
      cv::findHomography(refPts, curPts, cv::RANSAC, 3.0, mask);
    }
    verifyMs = msSince(t0);
    for (std::size_t k = 0; k < mask.size(); ++k) {
      if (mask[k] != 0) {
        inliers.push_back(pairs[k]);
      }
    }
  }
};

// --- results kept for the summary --------------------------------------------------------------------

// all per-frame times of one pipeline at one resolution, over every repetition
struct Times
{
  std::vector<double> perFrame; // mean ms per frame of each repetition
  // adds a repetition's mean
  void add(double ms) { perFrame.push_back(ms); }
  //! median over repetitions
  double med() const { return median(perFrame); }
  //! smallest and largest repetition
  std::pair<double, double> spread() const
  {
    if (perFrame.empty()) {
      return {std::nan(""), std::nan("")};
    }
    const auto [lo, hi] = std::minmax_element(perFrame.begin(), perFrame.end());
    return {*lo, *hi};
  }
};

// what the summary prints for one resolution
struct ResolutionResult
{
  Times naive, first, tracked, fallback;
  Times naiveCpu, firstCpu, trackedCpu; // CPU ms per frame
  double naiveMedErr = std::nan(""), defaultMedErr = std::nan("");
  double naiveInliers = 0.0, defaultInliers = 0.0;
  int trackedFrames = 0, fallbackFrames = 0, frames = 0;
  int followedFrames = 0, guidedFrames = 0; // of the tracked ones
  double referenceKeypoints = 0.0;
  Times followed; // followed frames only
};
//! per (width, texture detail %)
std::map<std::pair<int, int>, ResolutionResult> g_results;

// mean of a vector (0 when empty)
double mean(const std::vector<double> &v)
{
  double s = 0.0;
  for (double x : v) {
    s += x;
  }
  return v.empty() ? 0.0 : s / static_cast<double>(v.size());
}

// --- benchmarks ------------------------------------------------------------------------------------

// the naive pipeline over the whole sequence; one iteration = one frame, manual time = that frame
void BM_Naive(benchmark::State &state)
{
  const int width = static_cast<int>(state.range(0));
  const int detail = static_cast<int>(state.range(1));
  const bench::RenderedSequence &seq = sequence(width, detail);
  NaivePipeline naive(seq.reference);
  std::size_t frame = 0;
  std::vector<double> times;
  Accuracy acc;
  double inliers = 0.0, extract = 0.0, match = 0.0, verify = 0.0, cpu = 0.0;
  for (auto _ : state) {
    const std::size_t f = frame++ % seq.frames.size();
    const double c0 = processCpuMs();
    naive.run(seq.frames[f]);
    cpu += processCpuMs() - c0;
    const double ms = naive.extractMs + naive.matchMs + naive.verifyMs;
    state.SetIterationTime(ms / 1000.0);
    times.push_back(ms);
    extract += naive.extractMs;
    match += naive.matchMs;
    verify += naive.verifyMs;
    inliers += static_cast<double>(naive.inliers.size());
    for (const auto &[ic, ir] : naive.inliers) {
      acc.add(naive.keypoints[static_cast<std::size_t>(ic)], naive.refKeypoints[static_cast<std::size_t>(ir)],
              seq.trueH[f]);
    }
  }
  const auto n = static_cast<double>(times.size());
  ResolutionResult &r = g_results[{width, detail}];
  r.naive.add(mean(times));
  r.naiveCpu.add(cpu / n);
  r.naiveMedErr = median(acc.positionPx);
  r.naiveInliers = inliers / n;
  state.counters["extract_ms"] = extract / n;
  state.counters["match_ms"] = match / n;
  state.counters["verify_ms"] = verify / n;
  state.counters["cpu_ms"] = cpu / n;
  state.counters["inliers"] = inliers / n;
  state.counters["med_err_px"] = r.naiveMedErr;
}
BENCHMARK(BM_Naive)
    ->ArgNames({"width", "texture_detail_pct"})
    ->Args({320, kProjectTexture})
    ->Args({640, kProjectTexture})
    ->Args({1280, kProjectTexture})
    ->Args({640, kCoarseTexture})
    ->UseManualTime()
    ->Iterations(20) // one pass over the sequence: 1280×960 costs seconds per frame
    ->Unit(benchmark::kMillisecond);

// which frames a run of the default pipeline times
enum class Part
{
  First,  //!< frame 0 on a fresh matcher (full matching, as after setReference())
  Tracked //!< the whole sequence; time = mean over the frames that were tracked
};

// siftvs' default SiftMatcher on a Reference built once (outside the timing, as in a servo)
void BM_Default(benchmark::State &state, Part part)
{
  const int width = static_cast<int>(state.range(0));
  const int detail = static_cast<int>(state.range(1));
  const bench::RenderedSequence &seq = sequence(width, detail);
  const std::shared_ptr<const Reference> reference = Reference::create(seq.reference, seq.cam);
  SiftMatcher matcher(reference);
  Correspondences out;
  ResolutionResult &r = g_results[{width, detail}];
  r.referenceKeypoints = static_cast<double>(reference->size());
  std::vector<double> firstTimes, trackedTimes, fallbackTimes, firstCpu, trackedCpu, followedTimes;
  int followedFrames = 0, guidedFrames = 0;
  Accuracy acc;
  double inliers = 0.0;
  int framesMatched = 0;
  for (auto _ : state) {
    matcher.resetTracking();
    const std::size_t frames = part == Part::First ? 1 : seq.frames.size();
    std::vector<double> tracked;
    for (std::size_t f = 0; f < frames; ++f) {
      const double c0 = processCpuMs();
      const auto t0 = Clock::now();
      matcher.match(seq.frames[f], out);
      const double ms = msSince(t0);
      const double cpu = processCpuMs() - c0;
      const MatchStats &s = matcher.lastStats();
      if (f == 0) {
        firstTimes.push_back(ms);
        firstCpu.push_back(cpu);
      }
      else if (s.path != FramePath::Full) { // followed or guided: predicted from the last frame
        tracked.push_back(ms);
        trackedCpu.push_back(cpu);
        if (s.path == FramePath::Followed) {
          followedTimes.push_back(ms);
          ++followedFrames;
        }
        else {
          ++guidedFrames;
        }
      }
      else {
        fallbackTimes.push_back(ms);
      }
      inliers += static_cast<double>(s.inliers);
      ++framesMatched;
      for (const auto &[ic, ir] : matcher.lastMatches()) {
        acc.add(matcher.currentKeypoints()[static_cast<std::size_t>(ic)],
                reference->keypoints()[static_cast<std::size_t>(ir)], seq.trueH[f]);
      }
    }
    trackedTimes.insert(trackedTimes.end(), tracked.begin(), tracked.end());
    state.SetIterationTime((part == Part::First ? firstTimes.back() : mean(tracked)) / 1000.0);
  }
  const double ms = part == Part::First ? mean(firstTimes) : mean(trackedTimes);
  const double cpu = part == Part::First ? mean(firstCpu) : mean(trackedCpu);
  (part == Part::First ? r.first : r.tracked).add(ms);
  (part == Part::First ? r.firstCpu : r.trackedCpu).add(cpu);
  state.counters["cpu_ms"] = cpu;
  if (part == Part::Tracked) {
    r.fallback.add(mean(fallbackTimes));
    const auto passes = static_cast<int>(state.iterations());
    r.trackedFrames = static_cast<int>(trackedTimes.size()) / passes;
    r.followedFrames = followedFrames / passes;
    r.guidedFrames = guidedFrames / passes;
    r.followed.add(median(followedTimes));
    state.counters["followed_frames"] = r.followedFrames;
    state.counters["followed_ms_median"] = median(followedTimes);
    r.fallbackFrames = static_cast<int>(fallbackTimes.size()) / passes;
    r.frames = static_cast<int>(seq.frames.size());
    r.defaultMedErr = median(acc.positionPx);
    r.defaultInliers = inliers / framesMatched;
    state.counters["tracked_frames"] = r.trackedFrames;
    state.counters["fallback_frames"] = r.fallbackFrames;
    state.counters["fallback_ms"] = mean(fallbackTimes);
  }
  state.counters["inliers"] = inliers / framesMatched;
  state.counters["med_err_px"] = median(acc.positionPx);
  if (!r.naive.perFrame.empty()) {
    state.counters["x_naive"] = ms / r.naive.med();
    state.counters["x_naive_cpu"] = cpu / r.naiveCpu.med();
  }
}
BENCHMARK_CAPTURE(BM_Default, first, Part::First)
    ->ArgNames({"width", "texture_detail_pct"})
    ->Args({320, kProjectTexture})
    ->Args({640, kProjectTexture})
    ->Args({1280, kProjectTexture})
    ->Args({640, kCoarseTexture})
    ->UseManualTime()
    ->Iterations(10)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Default, tracked, Part::Tracked)
    ->ArgNames({"width", "texture_detail_pct"})
    ->Args({320, kProjectTexture})
    ->Args({640, kProjectTexture})
    ->Args({1280, kProjectTexture})
    ->Args({640, kCoarseTexture})
    ->UseManualTime()
    ->Iterations(3) // passes over the 20 frames
    ->Unit(benchmark::kMillisecond);

// --- levers, one at a time, at 640×480 ---------------------------------------------------------------

// a named option set
struct Lever
{
  const char *name;
  SiftOptions sift;
  MatchOptions match;
};

// the matching options before the photometric refinement became the default: levers 0–14 are measured
// without it, so that their table stays comparable with the naive pipeline's correspondences
MatchOptions unrefined()
{
  MatchOptions mo;
  mo.refine.enabled = false;
  return mo;
}

// the levers, cumulative from the first default to the unrefined one (#6), variations of #6, then the
// default (#15: #6 with the refinement)
std::vector<Lever> levers()
{
  SiftOptions previous;
  previous.downscale = 1.0;
  previous.maxFeatures = 0;
  SiftOptions half = previous;
  half.downscale = 0.5;
  MatchOptions old = unrefined();
  old.fullMatcher = FullMatcher::Exhaustive;
  old.estimator = Estimator::Ransac;
  old.tracking.enabled = false;
  std::vector<Lever> v;
  v.push_back({"0 previous default: downscale 1, all keypoints, exhaustive, RANSAC, no tracking", previous, old});
  v.push_back({"1 + downscale 0.5", half, old});
  MatchOptions kd = old;
  kd.fullMatcher = FullMatcher::KdTree;
  v.push_back({"2 + KD-tree full matching", half, kd});
  MatchOptions usac = kd;
  usac.estimator = Estimator::UsacFast;
  v.push_back({"3 + USAC verification", half, usac});
  v.push_back({"4 + tracking (guided matching)", half, unrefined()});
  SiftOptions budget = half;
  budget.maxFeatures = 1000;
  v.push_back({"5 + maxFeatures 1000", budget, unrefined()});
  v.push_back({"6 + downscale 0.6 = the default without refinement", SiftOptions(), unrefined()});
  MatchOptions ransac = unrefined();
  ransac.estimator = Estimator::Ransac;
  v.push_back({"7 default with RANSAC", SiftOptions(), ransac});
  MatchOptions lastModel = unrefined();
  lastModel.tracking.constantVelocity = false;
  v.push_back({"8 default, prediction = last model", SiftOptions(), lastModel});
  MatchOptions exhaustive = unrefined();
  exhaustive.fullMatcher = FullMatcher::Exhaustive;
  v.push_back({"9 default with exhaustive full matching", SiftOptions(), exhaustive});
  for (const double ds : {0.7, 0.8, 1.0}) {
    SiftOptions scaled;
    scaled.downscale = ds;
    v.push_back({ds == 0.7   ? "10 default at downscale 0.7"
                 : ds == 0.8 ? "11 default at downscale 0.8"
                             : "12 default at downscale 1",
                 scaled, unrefined()});
  }
  SiftOptions contrast = half;
  contrast.contrastThreshold = 0.08;
  v.push_back({"13 lever 4 + contrastThreshold 0.08 (instead of the budget)", contrast, unrefined()});
  SiftOptions layers = half;
  layers.octaveLayers = 2;
  v.push_back({"14 lever 4 + octaveLayers 2 (instead of the budget)", layers, unrefined()});
  v.push_back({"15 lever 6 + photometric refinement = the default (cost; its error counters read SIFT's keypoints)",
               SiftOptions(), MatchOptions()});
  return v;
}

// one lever over the whole 640×480 sequence per iteration; time = mean per frame
void BM_Lever(benchmark::State &state)
{
  const Lever lever = levers()[static_cast<std::size_t>(state.range(0))];
  const bench::RenderedSequence &seq = sequence(640);
  const std::shared_ptr<const Reference> reference = Reference::create(seq.reference, seq.cam, lever.sift);
  SiftMatcher matcher(reference, lever.match);
  Correspondences out;
  Accuracy acc;
  double extract = 0.0, match = 0.0, verify = 0.0, total = 0.0, inliers = 0.0;
  int frames = 0, tracked = 0;
  for (auto _ : state) {
    matcher.resetTracking();
    double pass = 0.0;
    for (std::size_t f = 0; f < seq.frames.size(); ++f) {
      matcher.match(seq.frames[f], out);
      const MatchStats &s = matcher.lastStats();
      extract += s.extractMs;
      match += s.matchMs;
      verify += s.verifyMs;
      total += s.totalMs;
      pass += s.totalMs;
      inliers += static_cast<double>(s.inliers);
      tracked += s.tracked ? 1 : 0;
      ++frames;
      for (const auto &[ic, ir] : matcher.lastMatches()) {
        acc.add(matcher.currentKeypoints()[static_cast<std::size_t>(ic)],
                reference->keypoints()[static_cast<std::size_t>(ir)], seq.trueH[f]);
      }
    }
    state.SetIterationTime(pass / static_cast<double>(seq.frames.size()) / 1000.0);
  }
  state.SetLabel(lever.name);
  state.counters["extract_ms"] = extract / frames;
  state.counters["match_ms"] = match / frames;
  state.counters["verify_ms"] = verify / frames;
  state.counters["tracked"] = static_cast<double>(tracked) / frames;
  state.counters["inliers"] = inliers / frames;
  state.counters["med_err_px"] = median(acc.positionPx);
  state.counters["med_scale_rel"] = median(acc.scaleRel);
  state.counters["med_angle_deg"] = median(acc.angleDeg);
  // localisation error grows with keypoint size: the same sizes compared across levers
  const char *bins[4] = {"err_size_lt8", "err_size_8_16", "err_size_16_32", "err_size_ge32"};
  for (int b = 0; b < 4; ++b) {
    state.counters[bins[b]] = median(acc.positionBySize[b]);
    state.counters[std::string("n") + bins[b]] = static_cast<double>(acc.positionBySize[b].size()) / frames;
  }
  const ResolutionResult &r = g_results[{640, kProjectTexture}];
  if (!r.naive.perFrame.empty()) {
    state.counters["x_naive"] = total / frames / r.naive.med();
  }
}
BENCHMARK(BM_Lever)->DenseRange(0, 15)->UseManualTime()->Iterations(2)->Unit(benchmark::kMillisecond);

// following's budget (FollowOptions::maxPatches) on the 640×480 sequence: time of the followed frames, their
// correspondences and their position error against the true homography
void BM_FollowBudget(benchmark::State &state)
{
  const bench::RenderedSequence &seq = sequence(640, static_cast<int>(state.range(1)));
  const std::shared_ptr<const Reference> reference = Reference::create(seq.reference, seq.cam);
  MatchOptions options;
  options.follow.maxPatches = static_cast<int>(state.range(0));
  SiftMatcher matcher(reference, options);
  Correspondences out;
  Accuracy acc;
  std::vector<double> followedMs;
  double correspondences = 0.0;
  for (auto _ : state) {
    matcher.resetTracking();
    std::vector<double> pass;
    for (std::size_t f = 0; f < seq.frames.size(); ++f) {
      const auto t0 = Clock::now();
      matcher.match(seq.frames[f], out);
      const double ms = msSince(t0);
      if (matcher.lastStats().path != FramePath::Followed) {
        continue;
      }
      pass.push_back(ms);
      correspondences += static_cast<double>(out.size());
      for (const auto &[ic, ir] : matcher.lastMatches()) {
        acc.add(matcher.currentKeypoints()[static_cast<std::size_t>(ic)],
                reference->keypoints()[static_cast<std::size_t>(ir)], seq.trueH[f]);
      }
    }
    followedMs.insert(followedMs.end(), pass.begin(), pass.end());
    state.SetIterationTime(median(pass) / 1000.0);
  }
  state.counters["followed_frames"] = static_cast<double>(followedMs.size()) / static_cast<double>(state.iterations());
  state.counters["followed_ms_median"] = median(followedMs);
  state.counters["correspondences"] = correspondences / static_cast<double>(followedMs.size());
  state.counters["med_err_px"] = median(acc.positionPx);
}
BENCHMARK(BM_FollowBudget)
    ->ArgNames({"max_patches", "texture_detail_pct"})
    ->Args({200, kProjectTexture})
    ->Args({400, kProjectTexture})
    ->Args({700, kProjectTexture})
    ->Args({1000, kProjectTexture})
    ->Args({100000, kProjectTexture})
    ->Args({400, kCoarseTexture})
    ->Args({1000, kCoarseTexture})
    ->UseManualTime()
    ->Iterations(3)
    ->Unit(benchmark::kMillisecond);

// "a – b" of a spread
std::string spreadString(const Times &t)
{
  const auto [lo, hi] = t.spread();
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.1f–%.1f", lo, hi);
  return buf;
}

// the summary table: medians over repetitions, spread, ratios against the naive pipeline of the same run
void printSummary()
{
  if (g_results.empty()) {
    return;
  }
  std::printf("\nbench_perception summary, OpenCV threads %d ", cv::getNumThreads());
  std::printf(" (ms per frame: median over repetitions [min–max]; ratio = default / "
              "naive, same run)\n");
  std::printf("| image | texture (reference keypoints) | naive | default first frame | ratio | default tracked | ratio "
              "| followed frame | ratio | CPU ratio first/tracked | followed/guided/fallback frames | fallback frame "
              "| inliers naive/default | median error naive/default px |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const auto &[key, r] : g_results) {
    if (r.naive.perFrame.empty() && r.tracked.perFrame.empty()) {
      continue;
    }
    const auto [width, detail] = key;
    const double naive = r.naive.med();
    std::printf("| %dx%d | %s (%.0f) | %.1f [%s] | %.1f [%s] | %.3f | %.1f [%s] | %.3f | %.2f [%s] | %.4f | %.3f/%.3f "
                "| %d/%d/%d of %d | %.1f | %.0f/%.0f | %.3f/%.3f |\n",
                width, width * 3 / 4, detail == kProjectTexture ? "project's" : "coarse detail", r.referenceKeypoints,
                naive, spreadString(r.naive).c_str(), r.first.med(), spreadString(r.first).c_str(),
                r.first.med() / naive, r.tracked.med(), spreadString(r.tracked).c_str(), r.tracked.med() / naive,
                r.followed.med(), spreadString(r.followed).c_str(), r.followed.med() / naive,
                r.firstCpu.med() / r.naiveCpu.med(), r.trackedCpu.med() / r.naiveCpu.med(), r.followedFrames,
                r.guidedFrames, r.fallbackFrames, r.frames, r.fallback.med(), r.naiveInliers, r.defaultInliers,
                r.naiveMedErr, r.defaultMedErr);
  }
}

} // namespace

// Google Benchmark's main, then the summary
int main(int argc, char **argv)
{
  // our one flag, taken out before Google Benchmark sees the arguments
  int kept = 1;
  for (int k = 1; k < argc; ++k) {
    if (std::strncmp(argv[k], "--cv_threads=", 13) == 0) {
      cv::setNumThreads(std::atoi(argv[k] + 13));
    }
    else {
      argv[kept++] = argv[k];
    }
  }
  argc = kept;
  std::printf("bench_perception: OpenCV threads %d\n", cv::getNumThreads());
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) {
    return 1;
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  printSummary();
  return 0;
}
