// GrabberObserver: one frame per observe() from any vpFrameGrabber, matched against the reference; the
// grabber's failures, an empty frame and the end of the input as IoError naming the frame; grey and colour
// grabbers alike. PlaneImageGrabber: ViSP's image simulator as a grabber that follows a pose.
#include <stdexcept>

#include <gtest/gtest.h>

#include <siftvs/Exception.h>
#include <siftvs/perception/GrabberObserver.h>
#include <siftvs/perception/PlaneImageGrabber.h>

#include "ViSPPoster.h"

namespace siftvs::perception
{
namespace
{

using namespace test;

constexpr std::size_t kManyMatches = 200; // a fronto-parallel 640x480 view of the texture gives far more
constexpr double kSamePixelTol = 1e-9;    // px: grey and colour reads of one grey frame

// the code of the exception \p f throws, or none
template <typename F>
std::optional<Exception::Code> codeOf(F &&f, std::string *message = nullptr)
{
  try {
    f();
  }
  catch (const Exception &e) {
    if (message != nullptr) {
      *message = e.getStringMessage();
    }
    return e.code();
  }
  return std::nullopt;
}

// a grabber that fails, or returns nothing, from its `fail`-th frame on; counts its opens
class FlakyGrabber : public vpFrameGrabber
{
public:
  FlakyGrabber(PlaneImageGrabber &inner, int fail, bool empty) : m_inner(inner), m_fail(fail), m_empty(empty) {}
  void open(vpImage<unsigned char> &I) override
  {
    ++opens;
    m_inner.open(I);
    width = I.getWidth();
    height = I.getHeight();
  }
  void open(vpImage<vpRGBa> &I) override
  {
    ++opens;
    m_inner.open(I);
    width = I.getWidth();
    height = I.getHeight();
  }
  void acquire(vpImage<unsigned char> &I) override
  {
    if (++m_frames >= m_fail) {
      if (m_empty) {
        I.resize(0, 0);
        return;
      }
      throw std::runtime_error("cable unplugged");
    }
    m_inner.acquire(I);
  }
  void acquire(vpImage<vpRGBa> &I) override { m_inner.acquire(I); }
  void close() override {}
  int opens = 0;

private:
  PlaneImageGrabber &m_inner;
  int m_fail;
  bool m_empty;
  int m_frames = 0;
};

struct GrabberObserverTest : ::testing::Test
{
  vpHomogeneousMatrix wMc; // where the camera is: the goal
  PlaneImageGrabber poster{posterFacing(vpHomogeneousMatrix()), posterCamera(), kPosterRows, kPosterCols,
                           [this] { return wMc; }};
  SiftMatcher matcher{posterCamera()};

  void SetUp() override
  {
    vpImage<unsigned char> reference;
    poster.render(vpHomogeneousMatrix(), reference);
    matcher.setReference(reference);
  }
};

TEST_F(GrabberObserverTest, MatchesEachFrameOfTheGrabber)
{
  GrabberObserver observer(poster, matcher);
  Correspondences c;
  wMc = displacement(10, -5, 20, 2, -1, 5);
  observer.observe(c);
  EXPECT_GT(c.size(), kManyMatches);
  EXPECT_EQ(observer.lastStats().inliers, c.size());
  EXPECT_GT(observer.lastStats().times.render, 0.0); // the acquisition, ms
  EXPECT_GT(observer.lastStats().times.extract, 0.0);
  EXPECT_EQ(observer.frames(), 1u);
  EXPECT_EQ(observer.lastImage().getWidth(), kPosterCols);
  // the image moved right-handed about the optical axis: the current keypoints turned +5 deg from the reference
  double turn = 0.0;
  for (const Correspondence &k : c) {
    turn += std::remainder(k.current.angle - k.desired.angle, 2 * M_PI);
  }
  EXPECT_NEAR(vpMath::deg(turn / static_cast<double>(c.size())), -5.0, 0.5);
  observer.observe(c);
  EXPECT_EQ(observer.frames(), 2u);
  EXPECT_TRUE(observer.lastStats().tracked); // the second frame tracked from the first
}

TEST_F(GrabberObserverTest, ReadsColourGrabbersAlike)
{
  wMc = displacement(5, 5, 10, 1, 1, 3);
  GrabberObserver grey(poster, matcher);
  Correspondences fromGrey, fromColour;
  grey.observe(fromGrey);
  SiftMatcher second(matcher.reference());
  GrabberObserverOptions colour;
  colour.colour = true;
  GrabberObserver rgba(poster, second, colour);
  rgba.observe(fromColour);
  ASSERT_EQ(fromGrey.size(), fromColour.size());
  for (std::size_t i = 0; i < fromGrey.size(); ++i) {
    EXPECT_NEAR(fromGrey[i].current.x, fromColour[i].current.x, kSamePixelTol);
    EXPECT_NEAR(fromGrey[i].current.y, fromColour[i].current.y, kSamePixelTol);
  }
}

TEST_F(GrabberObserverTest, TurnsTheGrabbersFailuresIntoIoErrors)
{
  Correspondences c;
  std::string message;
  FlakyGrabber flaky(poster, 2, false);
  GrabberObserver observer(flaky, matcher);
  EXPECT_EQ(flaky.opens, 1); // not open: opened here
  observer.observe(c);
  EXPECT_EQ(codeOf([&] { observer.observe(c); }, &message), Exception::Code::IoError);
  EXPECT_NE(message.find("frame 2"), std::string::npos) << message;
  EXPECT_NE(message.find("cable unplugged"), std::string::npos) << message;

  FlakyGrabber empty(poster, 1, true);
  GrabberObserver emptyObserver(empty, matcher);
  EXPECT_EQ(codeOf([&] { emptyObserver.observe(c); }, &message), Exception::Code::IoError);
  EXPECT_NE(message.find("empty image at frame 1"), std::string::npos) << message;
}

TEST_F(GrabberObserverTest, SaysWhenTheInputEnded)
{
  int left = 2;
  GrabberObserverOptions options;
  options.ended = [&left] { return left-- <= 0; };
  GrabberObserver observer(poster, matcher, options);
  Correspondences c;
  observer.observe(c);
  observer.observe(c);
  EXPECT_FALSE(observer.ended());
  std::string message;
  EXPECT_EQ(codeOf([&] { observer.observe(c); }, &message), Exception::Code::IoError);
  EXPECT_NE(message.find("ended after 2 frames"), std::string::npos) << message;
  EXPECT_TRUE(observer.ended());
  EXPECT_EQ(observer.frames(), 2u);
}

TEST_F(GrabberObserverTest, TooFewMatchesStayTooFewCorrespondences)
{
  wMc = displacement(0, 0, -590, 0, 0, 0) * vpHomogeneousMatrix(0, 0, 0, M_PI, 0, 0); // looking away
  GrabberObserver observer(poster, matcher);
  Correspondences c;
  EXPECT_EQ(codeOf([&] { observer.observe(c); }), Exception::Code::TooFewCorrespondences);
  EXPECT_EQ(observer.frames(), 1u);
}

TEST_F(GrabberObserverTest, NeedsAReference)
{
  SiftMatcher none(posterCamera());
  EXPECT_EQ(codeOf([&] { GrabberObserver observer(poster, none); }), Exception::Code::NotInitialized);
}

TEST(PlaneImageGrabber, ShowsThePlaneFrontoParallelFromTheGoal)
{
  const TexturedPlane plane = posterFacing(vpHomogeneousMatrix());
  PlaneImageGrabber grabber(plane, posterCamera(), kPosterRows, kPosterCols, [] { return vpHomogeneousMatrix(); });
  vpImage<unsigned char> I;
  grabber.acquire(I);
  ASSERT_EQ(I.getRows(), kPosterRows);
  ASSERT_EQ(I.getCols(), kPosterCols);
  // 0.8 m at 0.6 m fills 670 px: the whole image is poster, no black background at the corners
  EXPECT_GT(I[0][0] + I[0][kPosterCols - 1] + I[kPosterRows - 1][0], 0);
  // the image centre is the texture's centre, within a pixel of texture (800 px over 670 image px)
  const int centre = I[239][319];
  int best = 255;
  for (int di = -1; di <= 1; ++di) {
    for (int dj = -1; dj <= 1; ++dj) {
      best = std::min(best, std::abs(centre - static_cast<int>(plane.texture[299 + di][399 + dj])));
    }
  }
  EXPECT_LE(best, 24);
  // from behind the plane: nothing is drawn
  PlaneImageGrabber behind(plane, posterCamera(), kPosterRows, kPosterCols,
                           [] { return vpHomogeneousMatrix(0, 0, 1.2, 0, M_PI, 0); });
  behind.acquire(I);
  EXPECT_EQ(I.getMaxValue(), 0);
}

TEST(PlaneImageGrabber, RejectsBadArguments)
{
  const auto pose = [] { return vpHomogeneousMatrix(); };
  TexturedPlane plane = posterFacing(vpHomogeneousMatrix());
  EXPECT_EQ(codeOf([&] { PlaneImageGrabber g(plane, posterCamera(), 0, kPosterCols, pose); }),
            Exception::Code::InvalidArgument);
  EXPECT_EQ(codeOf([&] { PlaneImageGrabber g(plane, posterCamera(), kPosterRows, kPosterCols, {}); }),
            Exception::Code::InvalidArgument);
  plane.width = -1.0;
  EXPECT_EQ(codeOf([&] { PlaneImageGrabber g(plane, posterCamera(), kPosterRows, kPosterCols, pose); }),
            Exception::Code::InvalidArgument);
  plane = posterFacing(vpHomogeneousMatrix());
  plane.texture.resize(0, 0);
  EXPECT_EQ(codeOf([&] { PlaneImageGrabber g(plane, posterCamera(), kPosterRows, kPosterCols, pose); }),
            Exception::Code::InvalidArgument);
}

} // namespace
} // namespace siftvs::perception
