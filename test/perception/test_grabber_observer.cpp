// GrabberObserver: one frame per observe() from any vpFrameGrabber, matched against the reference; the
// grabber's failures and an empty frame as IoError naming the frame, the end of the input as EndOfInput; grey and colour
// grabbers alike; the frame alone (observeImage) for the photometric method. PlaneImageGrabber: ViSP's image simulator as a grabber that follows a pose.
#include <algorithm>
#include <climits>
#include <stdexcept>
#include <utility>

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
  // the camera rolled +5 deg about its optical axis: the keypoints turned -5 deg from the reference's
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
  EXPECT_EQ(codeOf([&] { observer.observe(c); }, &message), Exception::Code::EndOfInput);
  EXPECT_NE(message.find("ended after 2 frames"), std::string::npos) << message;
  EXPECT_TRUE(observer.ended());
  EXPECT_EQ(observer.frames(), 2u);
}

TEST_F(GrabberObserverTest, GivesTheImageWithoutMatchingForThePhotometricMethod)
{
  wMc = displacement(0, 0, -590, 0, 0, 0) * vpHomogeneousMatrix(0, 0, 0, M_PI, 0, 0); // nothing to match
  GrabberObserver observer(poster, matcher);
  vpImage<unsigned char> I;
  observer.observeImage(I);
  EXPECT_TRUE(std::equal(I.bitmap, I.bitmap + I.getSize(), observer.lastImage().bitmap));
  EXPECT_EQ(I.getWidth(), kPosterCols);
  EXPECT_EQ(observer.frames(), 1u);
  EXPECT_EQ(observer.lastStats().matches, 0u) << "no matching: the stats have the acquisition only";
  EXPECT_GT(observer.lastStats().times.render, 0.0);
  EXPECT_EQ(observer.lastStats().times.extract, 0.0);
  wMc = displacement(5, 0, 0, 0, 0, 0);
  const unsigned char *storage = I.bitmap;
  observer.observeImage(I);
  EXPECT_TRUE(std::equal(I.bitmap, I.bitmap + I.getSize(), observer.lastImage().bitmap));
  EXPECT_EQ(I.bitmap, storage) << "the caller's storage reused";
  FlakyGrabber flaky(poster, 1, false);
  GrabberObserver failing(flaky, matcher);
  EXPECT_EQ(codeOf([&] { failing.observeImage(I); }), Exception::Code::IoError);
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

// the columns and rows of the non-black pixels' bounding box
struct Box
{
  int left = INT_MAX, right = -1, top = INT_MAX, bottom = -1;
};
Box litBox(const vpImage<unsigned char> &I)
{
  Box b;
  for (int i = 0; i < static_cast<int>(I.getRows()); ++i) {
    for (int j = 0; j < static_cast<int>(I.getCols()); ++j) {
      if (I[i][j] > 0) {
        b.left = std::min(b.left, j);
        b.right = std::max(b.right, j);
        b.top = std::min(b.top, i);
        b.bottom = std::max(b.bottom, i);
      }
    }
  }
  return b;
}

// the plane's corners land where the pinhole puts them: u = u0 + px X/Z, v = v0 + py Y/Z (x right, y down)
TEST(PlaneImageGrabber, PutsThePlanesCornersWhereThePinholeProjectsThem)
{
  TexturedPlane plane = posterFacing(vpHomogeneousMatrix());
  plane.texture = 200;                 // lit everywhere, so the lit box is the plane
  constexpr double kPixelTol = 1.0;    // px: the box's edges are whole pixels
  constexpr double kFarEdgeLoss = 2.5; // px, measured: 1.9 and 1.1 (right, bottom) at 0.42 image px per texel
  const double Z = 2 * kGoalDistance, px = 502.3; // the camera 0.6 m behind the goal: the plane 1.2 m ahead
  for (const auto &[sx, sy] : {std::pair{0.0, 0.0}, std::pair{0.1, 0.0}, std::pair{0.0, -0.05}}) { // m, camera moved
    PlaneImageGrabber grabber(plane, posterCamera(), kPosterRows, kPosterCols, [sx = sx, sy = sy, Z] {
      return vpHomogeneousMatrix(sx, sy, kGoalDistance - Z, 0, 0, 0);
    });
    vpImage<unsigned char> I;
    grabber.acquire(I);
    const Box box = litBox(I);
    const double left = 319.5 + px * (-0.4 - sx) / Z, right = 319.5 + px * (0.4 - sx) / Z;
    const double top = 239.5 + px * (-0.3 - sy) / Z, bottom = 239.5 + px * (0.3 - sy) / Z;
    EXPECT_NEAR(box.left, left, kPixelTol) << "shift " << sx << ", " << sy;
    EXPECT_NEAR(box.top, top, kPixelTol) << "shift " << sx << ", " << sy;
    // vpImageSimulator's bilinear lookup needs the texel after, so its last column and row draw nothing:
    // the right and bottom edges end up to kFarEdgeLoss short, never beyond the projection
    EXPECT_LE(box.right, right + kPixelTol) << "shift " << sx << ", " << sy;
    EXPECT_GE(box.right, right - kFarEdgeLoss) << "shift " << sx << ", " << sy;
    EXPECT_LE(box.bottom, bottom + kPixelTol) << "shift " << sx << ", " << sy;
    EXPECT_GE(box.bottom, bottom - kFarEdgeLoss) << "shift " << sx << ", " << sy;
  }
}

TEST(PlaneImageGrabber, DrawsNothingFromBehindThePlaneOrWithItBehindTheCamera)
{
  const TexturedPlane plane = posterFacing(vpHomogeneousMatrix());
  vpImage<unsigned char> I;
  // from beyond the plane, looking back at its back
  PlaneImageGrabber behind(plane, posterCamera(), kPosterRows, kPosterCols,
                           [] { return vpHomogeneousMatrix(0, 0, 1.2, 0, M_PI, 0); });
  behind.acquire(I);
  EXPECT_EQ(I.getMaxValue(), 0);
  // looking away from it (vpImageSimulator would crash on these corners)
  PlaneImageGrabber away(plane, posterCamera(), kPosterRows, kPosterCols,
                         [] { return vpHomogeneousMatrix(0, 0, 0, M_PI, 0, 0); });
  away.acquire(I);
  EXPECT_EQ(I.getMaxValue(), 0);
  // the camera in the plane's middle, half of it behind: not drawn either
  PlaneImageGrabber straddling(plane, posterCamera(), kPosterRows, kPosterCols,
                               [] { return vpHomogeneousMatrix(0, 0, kGoalDistance, M_PI / 2, 0, 0); });
  straddling.acquire(I);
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
