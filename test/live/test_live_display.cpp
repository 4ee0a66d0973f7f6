// siftvs_live's window, under a virtual X server (Xvfb): the screenshot it takes from the window holds a
// keypoint marker (a green cross) at every match an independent SiftMatcher finds on the same frame, and
// is the same picture the headless run draws; when the window goes (the X server killed under it), the
// program stops the robot, says so and exits with status 1.
#include <cstdlib>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include <siftvs/perception/SiftMatcher.h>

#include "../common/TemporaryDirectory.h"
#include "LiveRun.h"

namespace siftvs::live::test
{
namespace
{

constexpr double kMarkedFraction =
    0.95; // matches with a green marker pixel within 1 px (the centroid's drawing covers a few)
constexpr double kSamePixels = 1.0; // the window's pixels and the headless drawing's: all the same

// \p text with every ' written as '\'' (for sh -c '...')
std::string quotedForShell(const std::string &text)
{
  std::string out;
  for (const char c : text) {
    out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  }
  return out;
}

// a pure green pixel of the drawing (vpColor::green) within one pixel of (row, col)
bool greenNear(const cv::Mat &bgr, double row, double col)
{
  for (int di = -1; di <= 1; ++di) {
    for (int dj = -1; dj <= 1; ++dj) {
      const int i = static_cast<int>(std::lround(row)) + di, j = static_cast<int>(std::lround(col)) + dj;
      if (i >= 0 && j >= 0 && i < bgr.rows && j < bgr.cols && bgr.at<cv::Vec3b>(i, j) == cv::Vec3b(0, 255, 0)) {
        return true;
      }
    }
  }
  return false;
}

TEST(LiveDisplay, TheWindowShowsAMarkerAtEveryMatch)
{
  ASSERT_EQ(std::system("command -v xvfb-run > /dev/null"), 0) << "needs xvfb-run: scripts/install-deps.sh installs it";
  siftvs::test::TemporaryDirectory dir("live_display");
  const std::filesystem::path d = dir.path();
  const vpHomogeneousMatrix wMgoal;
  PlaneImageGrabber poster(posterFacing(wMgoal), posterCamera(), kPosterRows, kPosterCols,
                           [] { return vpHomogeneousMatrix(); });
  vpImage<unsigned char> reference, frame;
  poster.render(wMgoal, reference);
  poster.render(wMgoal * displacement(20, 10, 40, 2, -2, 8), frame);
  writePng(reference, d / "reference.png");
  writePng(frame, d / "frame001.png");

  const std::string arguments = "--video '" + (d / "frame%03d.png").string() + "' --reference '" +
                                (d / "reference.png").string() + "' " + intrinsicsArguments() + " --robot none";
  // the program's own status, written from inside the X session: xvfb-run's may be its cleanup's (exit 5
  // when it cannot remove its temporary directory, seen under load on CI)
  const std::string script = "'" SIFTVS_LIVE_PROGRAM "' " + arguments + " --screenshot '" +
                             (d / "window.png").string() + "' > '" + (d / "window.txt").string() +
                             "' 2>&1; echo $? > '" + (d / "window_status.txt").string() + "'";
  std::system(
      ("xvfb-run -a -s '-screen 0 1280x1024x24' sh -c '" + quotedForShell(script) + "' > /dev/null 2>&1").c_str());
  ASSERT_EQ(readText(d / "window_status.txt"), "3\n") // the one-frame video's end
      << readText(d / "window.txt");
  ASSERT_EQ(runLive(arguments + " --headless --screenshot '" + (d / "drawn.png").string() + "'", d / "drawn.txt"), 3)
      << readText(d / "drawn.txt");
  const cv::Mat window = cv::imread((d / "window.png").string(), cv::IMREAD_COLOR);
  const cv::Mat drawn = cv::imread((d / "drawn.png").string(), cv::IMREAD_COLOR);
  ASSERT_EQ(window.rows, static_cast<int>(kPosterRows));
  ASSERT_EQ(window.cols, static_cast<int>(kPosterCols));
  ASSERT_EQ(drawn.size(), window.size());

  // the matches, found again by a matcher of our own (the first frame of a run is fully matched)
  siftvs::perception::SiftMatcher matcher(posterCamera());
  matcher.setReference(reference);
  matcher.match(frame);
  const std::vector<siftvs::perception::PixelMatch> matches = matcher.lastPixelMatches();
  ASSERT_GT(matches.size(), 100u);
  std::size_t marked = 0;
  for (const auto &m : matches) {
    marked += greenNear(window, m.current.get_i(), m.current.get_j());
  }
  RecordProperty("marked", std::to_string(marked) + " of " + std::to_string(matches.size()));
  EXPECT_GE(static_cast<double>(marked), kMarkedFraction * static_cast<double>(matches.size()))
      << marked << " of " << matches.size() << " matches marked";
  // and not everywhere: the raw frame is grey, so green is only where something was drawn
  cv::Mat green;
  cv::inRange(window, cv::Scalar(0, 255, 0), cv::Scalar(0, 255, 0), green);
  EXPECT_LT(cv::countNonZero(green), window.rows * window.cols / 4);

  cv::Mat same;
  cv::compare(window, drawn, same, cv::CMP_EQ);
  cv::cvtColor(same, same, cv::COLOR_BGR2GRAY);
  RecordProperty("same_pixels",
                 std::to_string(cv::countNonZero(same == 255)) + " of " + std::to_string(window.rows * window.cols));
  EXPECT_GE(cv::countNonZero(same == 255), static_cast<int>(kSamePixels * window.rows * window.cols));
}

TEST(LiveDisplay, LosingTheWindowStopsTheRobotAndSaysSo)
{
  ASSERT_EQ(std::system("command -v xvfb-run > /dev/null"), 0) << "needs xvfb-run: scripts/install-deps.sh installs it";
  siftvs::test::TemporaryDirectory dir("live_window_loss");
  const std::filesystem::path d = dir.path();
  writePng(posterFacing(vpHomogeneousMatrix()).texture, d / "texture.png");
  // the program waits in its preview for key r; the X server is killed under it after 3 s
  const std::string script = "'" SIFTVS_LIVE_PROGRAM "' --simulate '" + (d / "texture.png").string() +
                             "' --robot camera-sim --capture-reference > '" + (d / "out.txt").string() +
                             "' 2>&1 & p=$!; sleep 3; pkill -f \"Xvfb $DISPLAY \"; wait $p; echo $? > '" +
                             (d / "status.txt").string() + "'";
  const std::string command =
      "xvfb-run -a -s '-screen 0 1280x1024x24' sh -c '" + quotedForShell(script) + "' > /dev/null 2>&1";
  std::system(command.c_str());
  EXPECT_EQ(readText(d / "status.txt"), "1\n") << readText(d / "out.txt");
  EXPECT_NE(readText(d / "out.txt").find("the window was closed; the robot was stopped"), std::string::npos)
      << readText(d / "out.txt");
}

} // namespace
} // namespace siftvs::live::test
