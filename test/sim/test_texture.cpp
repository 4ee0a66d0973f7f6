// The target texture can be replaced at run time by a PNG or JPEG decoded with OpenCV, also through
// SceneSetup (the model's texels and the renderer's copy at once).
#include <siftvs/Exception.h>
#include <siftvs/sim/FreeCamera.h>
#include <siftvs/sim/Model.h>
#include <siftvs/sim/PoseDisplacement.h>
#include <siftvs/sim/Renderer.h>
#include <siftvs/sim/Scene.h>
#include <siftvs/sim/SceneSetup.h>

#include "ModelPaths.h"
#include "Texture.h"

#include <gtest/gtest.h>

#include "../common/TemporaryDirectory.h"
#include <opencv2/core.hpp>
#include <opencv2/features2d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <tuple>
#include <unistd.h>

namespace
{

constexpr double kJpegMeanError = 3.0;      // grey levels: JPEG at quality 95 on a smooth image
constexpr double kRenderedUniformStd = 6.0; // grey levels over a uniformly textured view
constexpr int kTextureSide = 1024;
constexpr int kMinSiftKeypoints = 800; // "hundreds" in the 320 x 240 reference view (about 1900 seen)
constexpr int kMinSiftMatches = 400;   // ratio-test matches, reference vs a displaced view (about 970 seen)
constexpr double kSiftRatio = 0.8;     // Lowe's ratio test

namespace fs = std::filesystem;
using siftvs::Exception;
using siftvs::sim::Model;

// A path in this test binary's own unique temporary directory (removed at exit).
fs::path tempPath(const std::string &name)
{
  static const siftvs::test::TemporaryDirectory dir("sim_texture");
  return dir / name;
}

// A smooth colour gradient, kind to JPEG.
cv::Mat gradientImage(int w, int h)
{
  cv::Mat img(h, w, CV_8UC3);
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      img.at<cv::Vec3b>(v, u) = cv::Vec3b(static_cast<uchar>(255 * u / (w - 1)), static_cast<uchar>(255 * v / (h - 1)),
                                          static_cast<uchar>(128));
    }
  }
  return img;
}

TEST(Texture, DefaultTextureHasTheExpectedSize)
{
  Model model(siftvs::sim::scenePath(siftvs::sim::SceneKind::FreeCamera));
  const int tex = siftvs::sim::targetGeometry(model).textureId;
  ASSERT_GE(tex, 0);
  EXPECT_EQ(model.model()->tex_width[tex], kTextureSide);
  EXPECT_EQ(model.model()->tex_height[tex], kTextureSide);
}

TEST(Texture, OpenCvDecodingMatchesMujocosPngLoaderByteForByte)
{
  Model model(siftvs::sim::scenePath(siftvs::sim::SceneKind::FreeCamera));
  const int tex = siftvs::sim::targetGeometry(model).textureId;
  const cv::Mat original = siftvs::sim::textureImage(*model.model(), tex);
  siftvs::sim::replaceTexture(*model.model(), tex, gradientImage(64, 64));
  siftvs::sim::replaceTexture(*model.model(), tex, siftvs::sim::defaultTexturePath());
  const cv::Mat reloaded = siftvs::sim::textureImage(*model.model(), tex);
  EXPECT_EQ(cv::norm(original, reloaded, cv::NORM_INF), 0.0); // same orientation, same bytes
}

TEST(Texture, JpegIsDecodedAndResized)
{
  const fs::path jpeg = tempPath("gradient.jpg");
  const cv::Mat source = gradientImage(320, 200);
  ASSERT_TRUE(cv::imwrite(jpeg.string(), source, {cv::IMWRITE_JPEG_QUALITY, 95}));
  Model model(siftvs::sim::scenePath(siftvs::sim::SceneKind::FreeCamera));
  const int tex = siftvs::sim::targetGeometry(model).textureId;
  siftvs::sim::replaceTexture(*model.model(), tex, jpeg.string());
  const cv::Mat texture = siftvs::sim::textureImage(*model.model(), tex);
  ASSERT_EQ(texture.cols, kTextureSide);
  ASSERT_EQ(texture.rows, kTextureSide);
  cv::Mat expected;
  cv::resize(source, expected, texture.size(), 0, 0, cv::INTER_LINEAR);
  EXPECT_LT(cv::norm(texture, expected, cv::NORM_L1) / static_cast<double>(texture.total() * 3), kJpegMeanError);
  // Top-left is dark in blue/green, bottom-right bright: the image is not flipped.
  EXPECT_LT(texture.at<cv::Vec3b>(0, 0)[0], 20);
  EXPECT_GT(texture.at<cv::Vec3b>(kTextureSide - 1, kTextureSide - 1)[0], 235);
  fs::remove(jpeg);
}

TEST(Texture, GreyAndAlphaImagesAreAccepted)
{
  Model model(siftvs::sim::scenePath(siftvs::sim::SceneKind::FreeCamera));
  const int tex = siftvs::sim::targetGeometry(model).textureId;
  siftvs::sim::replaceTexture(*model.model(), tex, cv::Mat(10, 10, CV_8UC1, cv::Scalar(77)));
  EXPECT_EQ(siftvs::sim::textureImage(*model.model(), tex).at<cv::Vec3b>(500, 500), cv::Vec3b(77, 77, 77));
  siftvs::sim::replaceTexture(*model.model(), tex, cv::Mat(10, 10, CV_8UC4, cv::Scalar(1, 2, 3, 4)));
  EXPECT_EQ(siftvs::sim::textureImage(*model.model(), tex).at<cv::Vec3b>(3, 3), cv::Vec3b(1, 2, 3));
}

TEST(Texture, BadInputsGiveDocumentedErrors)
{
  Model model(siftvs::sim::scenePath(siftvs::sim::SceneKind::FreeCamera));
  const int tex = siftvs::sim::targetGeometry(model).textureId;
  try {
    siftvs::sim::replaceTexture(*model.model(), tex, std::string("/no/such/image.png"));
    FAIL();
  }
  catch (const Exception &e) {
    EXPECT_EQ(e.code(), Exception::Code::IoError);
    EXPECT_NE(std::string(e.what()).find("/no/such/image.png"), std::string::npos);
  }
  const fs::path notImage = tempPath("not_an_image.png");
  {
    std::ofstream(notImage) << "definitely not a PNG";
  }
  try {
    siftvs::sim::replaceTexture(*model.model(), tex, notImage.string());
    FAIL();
  }
  catch (const Exception &e) {
    EXPECT_EQ(e.code(), Exception::Code::IoError);
  }
  fs::remove(notImage);
  // a header whose size exceeds OpenCV's limits makes cv::imread throw cv::Exception (fuzz_texture)
  const fs::path hugeHeader = tempPath("huge.pbm");
  {
    std::ofstream(hugeHeader, std::ios::binary) << "P4 555555555\n2\n";
  }
  try {
    siftvs::sim::replaceTexture(*model.model(), tex, hugeHeader.string());
    FAIL();
  }
  catch (const Exception &e) {
    EXPECT_EQ(e.code(), Exception::Code::IoError);
    EXPECT_NE(std::string(e.what()).find("huge.pbm"), std::string::npos) << e.what();
  }
  fs::remove(hugeHeader);
  // headers that make cv::imread allocate gigabytes before it reads any data (fuzz_texture: a 15-byte PBM
  // claiming 899 969 x 969 pixels) are refused before decoding: only PNG and JPEG are read, and the size
  // each declares is checked (a JPEG's in its frame header, after an APP0 segment here)
  const std::string bigPbm = "P4 899969 969\n";
  const std::string bigPng = std::string("\x89PNG\r\n\x1a\n\0\0\0\x0dIHDR\0\0\x75\x30\0\0\x75\x30", 24); // 30000^2
  const std::string app0("\xff\xd8\xff\xe0\0\x06JFIF", 10);
  const std::string bigJpeg =
      app0 + std::string("\xff\xc0\0\x0b\x08\x9c\x40\x4e\x20\x01\x01\x11\x00", 13); // 20000 x 40000
  // within the side limit but 2^27 px (8192 wide, 16384 high): a 159-byte JPEG of 16384 x 16384 px made
  // the decoder fill 1.8 GB
  const std::string manyPixelsJpeg = app0 + std::string("\xff\xc0\0\x0b\x08\x40\x00\x20\x00\x01\x01\x11\x00", 13);
  const std::string scanFirst = app0 + std::string("\xff\xda\0\x02", 4);
  for (const auto &[name, bytes, reason] :
       {std::tuple{"big.pbm", bigPbm, "not a PNG or JPEG"}, std::tuple{"big.png", bigPng, "30000 x 30000 pixels"},
        std::tuple{"big.jpg", bigJpeg, "20000 x 40000 pixels"},
        std::tuple{"many.jpg", manyPixelsJpeg, "8192 x 16384 pixels"},
        std::tuple{"scan_first.jpg", scanFirst, "without a valid frame header"},
        std::tuple{"truncated.jpg", app0 + std::string("\xff\xc0\0\x0b\x08\x9c", 6), "truncated JPEG frame header"}}) {
    const fs::path path = tempPath(name);
    {
      std::ofstream(path, std::ios::binary) << bytes;
    }
    try {
      siftvs::sim::replaceTexture(*model.model(), tex, path.string());
      FAIL() << name;
    }
    catch (const Exception &e) {
      EXPECT_EQ(e.code(), Exception::Code::IoError);
      EXPECT_NE(std::string(e.what()).find(reason), std::string::npos) << e.what();
    }
    fs::remove(path);
  }
  const int skybox = model.id(mjOBJ_TEXTURE, "skybox");
  try {
    siftvs::sim::replaceTexture(*model.model(), skybox, cv::Mat(4, 4, CV_8UC3));
    FAIL();
  }
  catch (const Exception &e) {
    EXPECT_EQ(e.code(), Exception::Code::InvalidArgument);
  }
  try {
    siftvs::sim::replaceTexture(*model.model(), tex, cv::Mat(4, 4, CV_32FC3));
    FAIL();
  }
  catch (const Exception &e) {
    EXPECT_EQ(e.code(), Exception::Code::InvalidArgument);
  }
}

TEST(Texture, UploadChangesTheRenderedImage)
{
  Model model(siftvs::sim::scenePath(siftvs::sim::SceneKind::FreeCamera));
  model.resetToKeyframe("reference");
  const int tex = siftvs::sim::targetGeometry(model).textureId;
  siftvs::sim::RenderOptions options;
  options.width = 160;
  options.height = 120;
  siftvs::sim::Renderer renderer(model.model(), options);
  cv::Mat before;
  renderer.renderBgr(model.data(), 0, before);
  siftvs::sim::replaceTexture(*model.model(), tex, cv::Mat(8, 8, CV_8UC3, cv::Scalar(200, 200, 200)));
  renderer.uploadTexture(tex);
  cv::Mat after;
  renderer.renderBgr(model.data(), 0, after);
  cv::Scalar meanBefore, stdBefore, meanAfter, stdAfter;
  cv::meanStdDev(before, meanBefore, stdBefore);
  cv::meanStdDev(after, meanAfter, stdAfter);
  EXPECT_GT(stdBefore[0], 30.0);               // the default texture is busy
  EXPECT_LT(stdAfter[0], kRenderedUniformStd); // the uniform one is flat
}

TEST(Texture, SceneSetupReadsAndReplacesTheTargetsTexture)
{
  siftvs::sim::SceneSetup scene(
      siftvs::sim::SceneSpec{"free", "", "", siftvs::sim::RenderOptions{160, 120, false, 2000}});
  scene.model().resetToKeyframe("reference");
  const int tex = scene.target().textureId;
  ASSERT_GE(tex, 0);
  const cv::Mat clean = scene.targetTexture();
  EXPECT_EQ(cv::norm(clean, siftvs::sim::textureImage(*scene.model().model(), tex), cv::NORM_INF), 0.0);
  cv::Mat before;
  scene.renderer().renderBgr(scene.model().data(), scene.cameraId(), before);
  scene.setTargetTexture(cv::Mat(8, 8, CV_8UC3, cv::Scalar(200, 200, 200)));
  EXPECT_EQ(scene.targetTexture().at<cv::Vec3b>(500, 500), cv::Vec3b(200, 200, 200));
  cv::Mat after;
  scene.renderer().renderBgr(scene.model().data(), scene.cameraId(), after); // uploaded: no uploadTexture() here
  cv::Scalar meanBefore, stdBefore, meanAfter, stdAfter;
  cv::meanStdDev(before, meanBefore, stdBefore);
  cv::meanStdDev(after, meanAfter, stdAfter);
  EXPECT_GT(stdBefore[0], 30.0);
  EXPECT_LT(stdAfter[0], kRenderedUniformStd);
  scene.setTargetTexture(clean);
  EXPECT_EQ(cv::norm(scene.targetTexture(), clean, cv::NORM_INF), 0.0); // the texture's size: copied as it is
}

// The default texture is rich at the scales SIFT sees at 320 x 240, and its matches are stable.
TEST(Texture, DefaultTextureGivesHundredsOfSiftKeypointsAndMatches)
{
  Model model(siftvs::sim::scenePath(siftvs::sim::SceneKind::FreeCamera));
  siftvs::sim::FreeCamera camera(model);
  siftvs::sim::RenderOptions options;
  options.width = 320;
  options.height = 240;
  siftvs::sim::Renderer renderer(model.model(), options);
  const vpHomogeneousMatrix wMc_ref = camera.pose();
  cv::Mat ref, moved, grey;
  renderer.renderBgr(model.data(), camera.cameraId(), ref);
  camera.setPose(wMc_ref * siftvs::sim::displacementToPose({15, -10, -30, 5, -5, 20}));
  renderer.renderBgr(model.data(), camera.cameraId(), moved);
  cv::Ptr<cv::SIFT> sift = cv::SIFT::create();
  std::vector<cv::KeyPoint> k1, k2;
  cv::Mat d1, d2;
  cv::cvtColor(ref, grey, cv::COLOR_BGR2GRAY);
  sift->detectAndCompute(grey, cv::noArray(), k1, d1);
  cv::cvtColor(moved, grey, cv::COLOR_BGR2GRAY);
  sift->detectAndCompute(grey, cv::noArray(), k2, d2);
  EXPECT_GE(static_cast<int>(k1.size()), kMinSiftKeypoints);
  EXPECT_GE(static_cast<int>(k2.size()), kMinSiftKeypoints);
  std::vector<std::vector<cv::DMatch>> knn;
  cv::BFMatcher(cv::NORM_L2).knnMatch(d1, d2, knn, 2);
  int good = 0;
  for (const auto &m : knn) {
    if (m.size() == 2 && m[0].distance < kSiftRatio * m[1].distance) {
      ++good;
    }
  }
  EXPECT_GE(good, kMinSiftMatches);
  std::cout << "[ sift ] 320x240 reference view: " << k1.size() << " keypoints, displaced view " << k2.size()
            << ", ratio-test matches " << good << '\n';
}

} // namespace
