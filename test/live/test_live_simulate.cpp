// siftvs_live closing the loop on ViSP's simulators: --simulate shows a texture on a plane to the simulated
// camera, --robot camera-sim (vpSimulatorCamera) and viper850-sim (vpSimulatorViper850) servo to the goal
// from --start, within the paper's 0.5 mm (the program reports the simulator's truth); --record writes one
// video frame per logged frame; the reference taken from the input (--capture-reference --after N) and the
// camera read from ViSP's calibration XML (--intrinsics) work as their flags say; the iteration limit and an
// interrupt end a run with their own exit statuses.
#include <sstream>

#include <gtest/gtest.h>
#include <opencv2/videoio.hpp>
#include <visp3/core/vpXmlParserCamera.h>

#include "../common/TemporaryDirectory.h"
#include "LiveRun.h"

namespace siftvs::live::test
{
namespace
{

constexpr double kConvergedMm = 0.5;
constexpr double kConvergedDeg = 0.5;

// the texture of the poster tests, as a file
std::filesystem::path writeTexture(const std::filesystem::path &dir)
{
  const std::filesystem::path path = dir / "texture.png";
  writePng(posterFacing(vpHomogeneousMatrix()).texture, path);
  return path;
}

// "the simulator's truth: X mm and Y deg" from the program's output
bool truthOf(const std::string &output, double &mm, double &deg)
{
  const std::string key = "the simulator's truth: ";
  const std::size_t at = output.find(key);
  if (at == std::string::npos) {
    return false;
  }
  std::istringstream in(output.substr(at + key.size()));
  std::string mmWord, andWord;
  return static_cast<bool>(in >> mm >> mmWord >> andWord >> deg) && mmWord == "mm" && andWord == "and";
}


class LiveSimulate : public ::testing::TestWithParam<const char *>
{};

TEST_P(LiveSimulate, TheSimulatedRobotConvergesAndTheVideoHasEveryFrame)
{
  siftvs::test::TemporaryDirectory dir("live_simulate");
  const std::filesystem::path d = dir.path();
  const std::string arguments = "--simulate '" + writeTexture(d).string() + "' --robot " + GetParam() +
                                " --start \"40 -30 60 10 -8 50\" --headless --log '" + (d / "log.csv").string() +
                                "' --record '" + (d / "run.mp4").string() + "'";
  ASSERT_EQ(runLive(arguments, d / "out.txt"), 0) << readText(d / "out.txt");
  const std::string output = readText(d / "out.txt");
  EXPECT_NE(output.find("settled after"), std::string::npos) << output;
  double mm = INFINITY, deg = INFINITY;
  ASSERT_TRUE(truthOf(output, mm, deg)) << output;
  EXPECT_LT(mm, kConvergedMm);
  EXPECT_LT(deg, kConvergedDeg);

  const auto rows = readCsv(d / "log.csv");
  ASSERT_GT(rows.size(), 10u);
  // the simulator's truth, logged: the path starts at --start's 40, -30, 60 mm and ends at the goal
  const double startMm = std::hypot(std::hypot(rows.front().at("truth_x_mm"), rows.front().at("truth_y_mm")),
                                    rows.front().at("truth_z_mm"));
  EXPECT_GT(startMm, 50.0);
  EXPECT_LT(
      std::hypot(std::hypot(rows.back().at("truth_x_mm"), rows.back().at("truth_y_mm")), rows.back().at("truth_z_mm")),
      kConvergedMm);
  cv::VideoCapture video((d / "run.mp4").string());
  ASSERT_TRUE(video.isOpened());
  int frames = 0;
  for (cv::Mat frame; video.read(frame); ++frames) {
    ASSERT_EQ(frame.cols, static_cast<int>(kPosterCols));
  }
  EXPECT_EQ(frames, static_cast<int>(rows.size()));
}

INSTANTIATE_TEST_SUITE_P(Robots, LiveSimulate, ::testing::Values("camera-sim", "viper850-sim"));

// the ends that are not failures have their own words and exit statuses (ExitStatus.h): the iteration limit 4,
// an interrupt 130 (the robot stopped first)
TEST(LiveEnds, TheIterationLimitAndAnInterruptHaveTheirOwnStatus)
{
  siftvs::test::TemporaryDirectory dir("live_ends");
  const std::filesystem::path d = dir.path();
  const std::string simulated =
      "--simulate '" + writeTexture(d).string() + "' --robot camera-sim --start \"40 -30 60 10 -8 50\" --headless";
  ASSERT_EQ(runLive(simulated + " --max-iterations 3", d / "limit.txt"), 4) << readText(d / "limit.txt");
  EXPECT_NE(readText(d / "limit.txt").find("the iteration limit: 3 iterations without settling"), std::string::npos)
      << readText(d / "limit.txt");
  // a slow servo (lambda 0.05 /s, real-time periods) interrupted by SIGINT after 2 s, as Ctrl-C does
  ASSERT_EQ(runLive(simulated + " --gain 0.05", d / "interrupt.txt", "timeout --preserve-status -s INT 2 "), 130)
      << readText(d / "interrupt.txt");
  EXPECT_NE(readText(d / "interrupt.txt").find("interrupted after"), std::string::npos)
      << readText(d / "interrupt.txt");
  EXPECT_NE(readText(d / "interrupt.txt").find("the robot was stopped"), std::string::npos)
      << readText(d / "interrupt.txt");
}

TEST(LiveInput, TakesTheReferenceFromTheInputAndTheCameraFromACalibrationFile)
{
  siftvs::test::TemporaryDirectory dir("live_input");
  const std::filesystem::path d = dir.path();
  // frames 1-3 at the goal, then 4-6 moved off it: the reference is frame 3 (after 2 frames)
  PlaneImageGrabber poster(posterFacing(vpHomogeneousMatrix()), posterCamera(), kPosterRows, kPosterCols,
                           [] { return vpHomogeneousMatrix(); });
  vpImage<unsigned char> I;
  for (int k = 0; k < 6; ++k) {
    poster.render(k < 3 ? vpHomogeneousMatrix() : displacement(0, 0, 30.0 * (k - 2), 0, 0, 0), I);
    writePng(I, d / cv::format("frame%03d.png", k + 1));
  }
  vpCameraParameters cam = posterCamera();
  vpXmlParserCamera xml;
  ASSERT_EQ(xml.save(cam, (d / "camera.xml").string(), "Poster", kPosterCols, kPosterRows),
            vpXmlParserCamera::SEQUENCE_OK);

  const std::string arguments = "--video '" + (d / "frame%03d.png").string() + "' --capture-reference --after 2 " +
                                "--intrinsics '" + (d / "camera.xml").string() +
                                "' --camera-name Poster --desired-depth 0.6 --robot none --headless --log '" +
                                (d / "log.csv").string() + "'";
  ASSERT_EQ(runLive(arguments, d / "out.txt"), 3) << readText(d / "out.txt"); // the video's end
  const auto rows = readCsv(d / "log.csv");
  ASSERT_EQ(rows.size(), 3u); // frames 4-6; 1-3 went to the reference
  for (const auto &r : rows) {
    EXPECT_LT(r.at("v_z"), 0.0) << "frame " << r.at("frame"); // 30-90 mm closer than the reference: back off
  }
  // a camera name the file does not have is an error of the input
  EXPECT_EQ(runLive("--video '" + (d / "frame%03d.png").string() + "' --capture-reference --after 2 --intrinsics '" +
                        (d / "camera.xml").string() + "' --camera-name Other --desired-depth 0.6 --headless",
                    d / "bad.txt"),
            1);
  EXPECT_NE(readText(d / "bad.txt").find("no camera \"Other\""), std::string::npos) << readText(d / "bad.txt");
}

} // namespace
} // namespace siftvs::live::test
