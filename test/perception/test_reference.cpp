// Reference: one extraction of the desired view, immutable and shared by SiftMatchers, also across threads.
#include <cmath>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <visp3/core/vpImage.h>

#include <siftvs/Exception.h>
#include <siftvs/perception/SiftMatcher.h>

#include "KeyPointConversion.h"
#include "Reference.h"

#include "SyntheticImages.h"

namespace
{

using siftvs::Correspondences;
using siftvs::Exception;
using namespace siftvs::perception;
using namespace siftvs::perception::test;

const cv::Size kImage(320, 240);

// vpImage copy of a CV_8UC1 Mat
vpImage<unsigned char> toVisp(const cv::Mat &gray)
{
  vpImage<unsigned char> I(static_cast<unsigned int>(gray.rows), static_cast<unsigned int>(gray.cols));
  for (int r = 0; r < gray.rows; ++r) {
    std::copy(gray.ptr<unsigned char>(r), gray.ptr<unsigned char>(r) + gray.cols, I[static_cast<unsigned int>(r)]);
  }
  return I;
}

// expects fn to throw siftvs::Exception with this code; returns its message
template <class F>
std::string expectThrowCode(F &&fn, Exception::Code code)
{
  try {
    fn();
  }
  catch (const Exception &e) {
    EXPECT_EQ(static_cast<int>(e.code()), static_cast<int>(code)) << e.what();
    return e.what();
  }
  ADD_FAILURE() << "no siftvs::Exception thrown";
  return {};
}

// everything a matcher returns for one frame
struct FrameResult
{
  Correspondences correspondences;
  std::vector<std::pair<int, int>> matches;
  bool tracked = false;
  FallbackReason fallback = FallbackReason::None;
  FramePath path = FramePath::Full;
};

// runs a matcher over a sequence
std::vector<FrameResult> runSequence(SiftMatcher &matcher, const WarpedSequence &seq)
{
  std::vector<FrameResult> results;
  for (const cv::Mat &frame : seq.frames) {
    FrameResult r;
    matcher.match(frame, r.correspondences);
    r.matches = matcher.lastMatches();
    r.tracked = matcher.lastStats().tracked;
    r.fallback = matcher.lastStats().fallback;
    r.path = matcher.lastStats().path;
    results.push_back(r);
  }
  return results;
}

// exact equality of two runs, field by field
void expectSameResults(const std::vector<FrameResult> &a, const std::vector<FrameResult> &b)
{
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].tracked, b[k].tracked) << "frame " << k;
    EXPECT_EQ(a[k].fallback, b[k].fallback) << "frame " << k;
    EXPECT_EQ(a[k].path, b[k].path) << "frame " << k;
    EXPECT_EQ(a[k].matches, b[k].matches) << "frame " << k;
    ASSERT_EQ(a[k].correspondences.size(), b[k].correspondences.size()) << "frame " << k;
    for (std::size_t i = 0; i < a[k].correspondences.size(); ++i) {
      EXPECT_EQ(a[k].correspondences[i].current.x, b[k].correspondences[i].current.x);
      EXPECT_EQ(a[k].correspondences[i].current.angle, b[k].correspondences[i].current.angle);
      EXPECT_EQ(a[k].correspondences[i].desired.y, b[k].correspondences[i].desired.y);
      EXPECT_EQ(a[k].correspondences[i].desired.scale, b[k].correspondences[i].desired.scale);
    }
  }
}

// a smooth little motion: the frames after the first are tracked
WarpedSequence smoothSequence()
{
  std::vector<cv::Matx33d> Hs;
  for (int k = 0; k < 8; ++k) {
    Hs.push_back(translation(6.0 - 0.8 * k, 0.5 * k) * rotationZoom(kImage, 8.0 - 1.0 * k, 1.0 + 0.01 * k));
  }
  return makeSequence(kImage, Hs);
}

// the accessors hold what create() extracted, in both image flavours, with the normalized points precomputed
TEST(PerceptionReference, CreateExtractsOnceWithEverythingPrecomputed)
{
  const cv::Mat texture = makeTexture(kImage, 7);
  const vpCameraParameters cam = cameraFor(kImage);
  const std::shared_ptr<const Reference> fromMat = Reference::create(texture, cam);
  const std::shared_ptr<const Reference> fromVisp = Reference::create(toVisp(texture), cam);
  ASSERT_GT(fromMat->size(), 100u);
  ASSERT_EQ(fromMat->size(), fromVisp->size());
  EXPECT_EQ(fromMat->descriptors().rows, static_cast<int>(fromMat->size()));
  EXPECT_EQ(fromMat->index().size(), static_cast<int>(fromMat->size()));
  EXPECT_EQ(fromMat->imageSize(), kImage);
  EXPECT_EQ(fromMat->siftOptions(), SiftOptions());
  EXPECT_TRUE(sameIntrinsics(fromMat->camera(), cam));
  EXPECT_GT(fromMat->buildMs(), 0.0);
  ASSERT_EQ(fromMat->points().size(), fromMat->size());
  for (std::size_t k = 0; k < fromMat->size(); ++k) {
    EXPECT_EQ(fromMat->keypoints()[k].pt, fromVisp->keypoints()[k].pt);
    const siftvs::SiftPoint p = toSiftPoint(fromMat->keypoints()[k], cam);
    EXPECT_EQ(fromMat->points()[k].x, p.x);
    EXPECT_EQ(fromMat->points()[k].scale, p.scale);
    EXPECT_EQ(fromMat->points()[k].angle, p.angle);
  }
}

// bad inputs are refused like SiftMatcher::setReference(image) refuses them
TEST(PerceptionReference, BadInputsAreRejected)
{
  const vpCameraParameters cam = cameraFor(kImage);
  expectThrowCode([&] { Reference::create(cv::Mat(), cam); }, Exception::Code::InvalidArgument);
  expectThrowCode([&] { Reference::create(cv::Mat(kImage, CV_16UC1, cv::Scalar(0)), cam); },
                  Exception::Code::InvalidArgument);
  SiftOptions bad;
  bad.downscale = 0.0;
  expectThrowCode([&] { Reference::create(makeTexture(kImage, 7), cam, bad); }, Exception::Code::InvalidArgument);
  const std::string msg =
      expectThrowCode([&] { Reference::create(makeTexture(kImage, 7), cameraFor(cv::Size(640, 480))); },
                      Exception::Code::InvalidArgument);
  EXPECT_NE(msg.find("principal point"), std::string::npos) << msg;
  vpCameraParameters negative;
  negative.initPersProjWithoutDistortion(-300.0, 300.0, 160.0, 120.0);
  expectThrowCode([&] { Reference::create(makeTexture(kImage, 7), negative); }, Exception::Code::InvalidArgument);
  // a blank image makes an (empty) reference; a matcher is what refuses it
  const std::shared_ptr<const Reference> blank = Reference::create(cv::Mat(kImage, CV_8UC1, cv::Scalar(0)), cam);
  EXPECT_EQ(blank->size(), 0u);
  SiftMatcher matcher(cam);
  expectThrowCode([&] { matcher.setReference(blank); }, Exception::Code::TooFewCorrespondences);
  EXPECT_FALSE(matcher.hasReference());
}

// a matcher uses the shared object itself, and refuses one it could not match against
TEST(PerceptionReference, MatchersShareTheObjectAndCheckCompatibility)
{
  const vpCameraParameters cam = cameraFor(kImage);
  const std::shared_ptr<const Reference> ref = Reference::create(makeTexture(kImage, 7), cam);
  SiftMatcher a(ref);
  SiftMatcher b(cam);
  b.setReference(ref);
  EXPECT_EQ(a.reference(), ref);
  EXPECT_EQ(b.reference(), ref);
  EXPECT_EQ(&a.referenceKeypoints(), &ref->keypoints()); // no copy
  EXPECT_TRUE(sameIntrinsics(a.cameraParameters(), cam));
  EXPECT_EQ(a.siftOptions(), ref->siftOptions());
  // setReference(image) makes a reference that can be handed on
  SiftMatcher c(cam);
  c.setReference(makeTexture(kImage, 7));
  SiftMatcher d(c.reference());
  EXPECT_EQ(d.reference(), c.reference());

  expectThrowCode([&] { b.setReference(std::shared_ptr<const Reference>()); }, Exception::Code::InvalidArgument);
  expectThrowCode([&] { SiftMatcher m{std::shared_ptr<const Reference>()}; }, Exception::Code::InvalidArgument);
  SiftMatcher otherCamera(cameraFor(kImage, 300.0));
  const std::string camMsg = expectThrowCode([&] { otherCamera.setReference(ref); }, Exception::Code::InvalidArgument);
  EXPECT_NE(camMsg.find("intrinsics"), std::string::npos) << camMsg;
  SiftOptions full;
  full.downscale = 1.0;
  SiftMatcher otherOptions(cam, full);
  const std::string optMsg = expectThrowCode([&] { otherOptions.setReference(ref); }, Exception::Code::InvalidArgument);
  EXPECT_NE(optMsg.find("SiftOptions"), std::string::npos) << optMsg;
  EXPECT_FALSE(otherOptions.hasReference());
  // a refused reference leaves the previous one in place
  b.setReference(Reference::create(makeTexture(kImage, 8), cam));
  const std::shared_ptr<const Reference> kept = b.reference();
  EXPECT_THROW(b.setReference(std::shared_ptr<const Reference>()), Exception);
  EXPECT_EQ(b.reference(), kept);
}

// one reference, two matchers in two threads at once: each gives what one matcher alone gives, with guided
// matching (the shared KD-tree and descriptors) and with following (each matcher's own alignment state)
TEST(PerceptionReference, TwoThreadsSharingOneReferenceMatchLikeOneAlone)
{
  const WarpedSequence seq = smoothSequence();
  const std::shared_ptr<const Reference> ref = Reference::create(seq.reference, cameraFor(kImage));
  MatchOptions guided;
  guided.follow.enabled = false;
  for (const auto &[options, path] :
       {std::pair(guided, FramePath::Guided), std::pair(MatchOptions(), FramePath::Followed)}) {
    SCOPED_TRACE(toString(path));
    SiftMatcher alone(ref, options);
    const std::vector<FrameResult> expected = runSequence(alone, seq);
    int predicted = 0;
    for (const FrameResult &r : expected) {
      predicted += r.path == path ? 1 : 0;
    }
    EXPECT_GE(predicted, 5); // the frames of that path run concurrently below

    constexpr int kRepeats = 3; // more overlap between the threads' frames
    std::vector<std::vector<FrameResult>> results(2 * kRepeats);
    const auto runRepeats = [&](std::size_t first) {
      SiftMatcher m(ref, options);
      for (std::size_t k = 0; k < kRepeats; ++k) {
        m.resetTracking();
        results[first + k] = runSequence(m, seq);
      }
    };
    std::thread first(runRepeats, 0);
    std::thread second(runRepeats, kRepeats);
    first.join();
    second.join();
    for (const auto &r : results) {
      expectSameResults(expected, r);
    }
  }
  EXPECT_EQ(ref.use_count(), 1); // ref alone: every matcher released its share
}

} // namespace
