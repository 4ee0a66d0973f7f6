// siftvs_live's dry run on a recorded approach: ViSP's image simulator renders the poster from poses that
// close in on the reference pose (each a known displacement, shrinking linearly to zero), written as an
// image sequence; `siftvs_live --video ... --reference ... --robot none --headless --log ...` must log, in
// every frame, a twist pointing back to the reference (the signs of v_z, of the dominant lateral
// component and of the roll agree with the motion that undoes the frame's displacement) whose size
// shrinks as the camera closes in; and it must refuse bad command lines with status 2 and a reason.
#include <cmath>

#include <gtest/gtest.h>
#include <visp3/core/vpThetaUVector.h>

#include "../common/TemporaryDirectory.h"
#include "LiveRun.h"

namespace siftvs::live::test
{
namespace
{

constexpr int kFrames = 10;
constexpr double kShrinkTolerance = 1.02; // |v| may stay equal while saturated, never grow by more than 2 %

// the displacement c*Mc of frame k (0-based): (40, -10, 80) mm and 10 deg of roll, scaled by 1 - k/10 (the
// last frame a tenth of the way out)
vpHomogeneousMatrix frameDisplacement(int k)
{
  const double s = 1.0 - static_cast<double>(k) / kFrames;
  return displacement(40 * s, -10 * s, 80 * s, 0, 0, 10 * s);
}

// the sign of a number, 0 for 0
int sign(double x) { return (x > 0) - (x < 0); }

TEST(LiveSequence, TheDryRunsTwistPointsBackToTheReferenceAndShrinks)
{
  siftvs::test::TemporaryDirectory dir("live_sequence");
  const std::filesystem::path d = dir.path();
  const vpHomogeneousMatrix wMgoal;
  vpHomogeneousMatrix wMc;
  PlaneImageGrabber poster(posterFacing(wMgoal), posterCamera(), kPosterRows, kPosterCols, [&wMc] { return wMc; });
  vpImage<unsigned char> I;
  poster.render(wMgoal, I);
  writePng(I, d / "reference.png");
  for (int k = 0; k < kFrames; ++k) {
    poster.render(wMgoal * frameDisplacement(k), I);
    writePng(I, d / cv::format("frame%03d.png", k + 1));
  }

  const int status =
      runLive("--video '" + (d / "frame%03d.png").string() + "' --reference '" + (d / "reference.png").string() + "' " +
                  intrinsicsArguments() + " --robot none --headless --log '" + (d / "log.csv").string() + "'",
              d / "out.txt");
  ASSERT_EQ(status, 3) << readText(d / "out.txt"); // the video's end: its own status, not a failure
  EXPECT_NE(readText(d / "out.txt").find("the input ended after 10 iterations"), std::string::npos)
      << readText(d / "out.txt");
  EXPECT_EQ(readText(d / "out.txt").find("error"), std::string::npos) << readText(d / "out.txt");
  EXPECT_NE(readText(d / "out.txt").find("ended after 10 frames"), std::string::npos) << readText(d / "out.txt");
  const auto rows = readCsv(d / "log.csv");
  ASSERT_EQ(rows.size(), static_cast<std::size_t>(kFrames));
  // the rates a user sees: frames per second at the end, and per frame in the log with the path it took
  EXPECT_NE(readText(d / "out.txt").find("frames per second"), std::string::npos) << readText(d / "out.txt");
  EXPECT_NE(readText(d / "log.csv").find(",followed,"), std::string::npos) << readText(d / "log.csv");
  for (const auto &r : rows) {
    EXPECT_GT(r.at("rate_hz"), 0.0);
  }

  double previous = INFINITY;
  for (int k = 0; k < kFrames; ++k) {
    const auto &r = rows[k];
    ASSERT_EQ(r.at("commanded"), 1.0) << "frame " << k + 1;
    EXPECT_GT(r.at("inliers"), 100.0) << "frame " << k + 1;
    // the motion that undoes c*Mc, in the current camera frame: towards c*, c_t_c* = -cRc* c*_t_c
    const vpHomogeneousMatrix cMcd = frameDisplacement(k).inverse();
    const vpTranslationVector t = cMcd.getTranslationVector();
    const vpThetaUVector tu(cMcd.getRotationMatrix());
    const int lateral = std::abs(t[0]) > std::abs(t[1]) ? 0 : 1;
    const char *lateralName = lateral == 0 ? "v_x" : "v_y";
    EXPECT_EQ(sign(r.at("v_z")), sign(t[2])) << "frame " << k + 1 << ": v_z " << r.at("v_z");
    EXPECT_EQ(sign(r.at(lateralName)), sign(t[lateral])) << "frame " << k + 1 << ": " << lateralName;
    EXPECT_EQ(sign(r.at("w_z")), sign(tu[2])) << "frame " << k + 1 << ": w_z " << r.at("w_z");
    const double size = std::hypot(std::hypot(r.at("v_x"), r.at("v_y")), r.at("v_z"));
    EXPECT_LE(size, previous * kShrinkTolerance) << "frame " << k + 1;
    previous = size;
  }
  // the first frames command the 0.2 m/s limit (lambda = 7.5 /s on 90 mm); the last, a tenth of the way out, far less
  const auto speed = [](const std::map<std::string, double> &r) {
    return std::hypot(std::hypot(r.at("v_x"), r.at("v_y")), r.at("v_z"));
  };
  EXPECT_LT(speed(rows[kFrames - 1]), 0.5 * speed(rows[0])) << readText(d / "log.csv");
  EXPECT_LT(rows[kFrames - 1].at("error_norm"), 0.2 * rows[0].at("error_norm")) << readText(d / "log.csv");
}

TEST(LiveSequence, BadCommandLinesAreRefusedWithAReason)
{
  siftvs::test::TemporaryDirectory dir("live_arguments");
  const std::filesystem::path out = dir.path() / "out.txt";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"--robot none --headless", "exactly one of --video"},
      {"--video a%03d.png --v4l2 /dev/video0 --headless", "exactly one of --video"},
      {"--video a%03d.png --headless " + intrinsicsArguments(), "--reference IMAGE or --capture-reference"},
      {"--video a%03d.png --capture-reference --headless " + intrinsicsArguments(), "needs --after"},
      {"--video a%03d.png --capture-reference --after 2 --headless --fx 500", "go together"},
      {"--video a%03d.png --capture-reference --after 2 --headless --fx 500 --fy 500 --u0 320 --v0 240",
       "--desired-depth"},
      {"--video a%03d.png --capture-reference --after 2 --robot none --start \"1 0 0 0 0 0\" " + intrinsicsArguments(),
       "does not move"},
      {"--video a%03d.png --robot arm " + intrinsicsArguments(), "--robot"},
      {"--video a%03d.png --dof 5 " + intrinsicsArguments(), "--dof"},
      {"--video a%03d.png --method photometric " + intrinsicsArguments(), "siftvs_live servoes on and draws SIFT"},
      {"--video a%03d.png --method hybrid " + intrinsicsArguments(), "unknown method 'hybrid'"},
  };
  for (const auto &[arguments, reason] : cases) {
    EXPECT_EQ(runLive(arguments, out), 2) << arguments;
    EXPECT_NE(readText(out).find(reason), std::string::npos) << arguments << "\n" << readText(out);
  }
  // a missing video is an error of the input, not of the command line
  EXPECT_EQ(runLive("--video '" + (dir.path() / "none%03d.png").string() +
                        "' --capture-reference --after 0 --headless " + intrinsicsArguments(),
                    out),
            1);
  EXPECT_NE(readText(out).find("cannot open --video"), std::string::npos) << readText(out);
  // a reference of another size than the camera's images: refused before the loop starts, and says why
  vpImage<unsigned char> small;
  vpImageConvert::convert(siftvs::perception::test::makeTexture(cv::Size(320, 240), 5), small);
  writePng(small, dir.path() / "small.png");
  writePng(vpImage<unsigned char>(480, 640, 128), dir.path() / "frame001.png");
  EXPECT_EQ(runLive("--video '" + (dir.path() / "frame%03d.png").string() + "' --reference '" +
                        (dir.path() / "small.png").string() + "' --headless " + intrinsicsArguments(),
                    out),
            2);
  EXPECT_EQ(readText(out).find("iterations"), std::string::npos) << readText(out);
  EXPECT_NE(readText(out).find("the reference is 320x240 px and the input's frames are 640x480"), std::string::npos)
      << readText(out);
  EXPECT_EQ(runLive("--v4l2 /dev/video-none --capture-reference --after 0 --headless " + intrinsicsArguments(), out),
            1);
  EXPECT_NE(readText(out).find("cannot open --v4l2 /dev/video-none"), std::string::npos) << readText(out);
}

} // namespace
} // namespace siftvs::live::test
