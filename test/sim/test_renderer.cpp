// Rendered images and depth agree with vpCameraParameters, wMc and the target geometry.
#include <siftvs/Exception.h>
#include <siftvs/sim/FreeCamera.h>
#include <siftvs/sim/KatanaArm.h>
#include <siftvs/sim/Model.h>
#include <siftvs/sim/PoseDisplacement.h>
#include <siftvs/sim/Renderer.h>
#include <siftvs/sim/Scene.h>

#include "CameraModel.h"
#include "ModelPaths.h"
#include "Texture.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>
#include <visp3/core/vpImageConvert.h>
#include <visp3/core/vpMeterPixelConversion.h>

#include <cmath>
#include <iostream>
#include <vector>

namespace
{

constexpr double kProjectionTolerancePx = 1.0;  // issue requirement
constexpr double kDepthToleranceM = 1e-3;       // issue requirement
constexpr double kMinImageStd = 30.0;           // grey-level spread of a non-blank view of the target
constexpr int kMarkerTexels = 48;               // side of each white marker square in the texture
constexpr int kMarkerGrid = 7;                  // markers per row and column, the outer ones at the corners
constexpr int kMinMarkers = 9;                  // markers that must be found in each view
constexpr double kMarkerBackgroundGrey = 120.0; // above the table's grey, so only marker light is weighted
constexpr double kDepthEdgeMargin = 0.005;      // m kept from the target edge when sampling depth

using siftvs::sim::Model;
using siftvs::sim::Renderer;
using siftvs::sim::RenderOptions;
using siftvs::sim::TargetGeometry;

// Markers left out so that the pattern has no symmetry: a flipped or rotated image cannot match.
bool isMarker(int i, int j)
{
  return !((i == 1 && j == 0) || (i == 0 && j == 2) || (i == 4 && j == 1) || (i == 2 && j == 5));
}

// Left texel of marker k along one axis.
int markerStart(int k, int side)
{
  return static_cast<int>(std::lround(k * (side - kMarkerTexels) / double(kMarkerGrid - 1)));
}

// Black texture with kMarkerGrid^2 white squares; the corner squares touch the target's corners.
cv::Mat markerTexture(int side)
{
  cv::Mat img(side, side, CV_8UC3, cv::Scalar(0, 0, 0));
  for (int i = 0; i < kMarkerGrid; ++i) {
    for (int j = 0; j < kMarkerGrid; ++j) {
      if (isMarker(i, j)) {
        img(cv::Rect(markerStart(i, side), markerStart(j, side), kMarkerTexels, kMarkerTexels))
            .setTo(cv::Scalar::all(255));
      }
    }
  }
  return img;
}

// Marker centres in the target frame o (metres), from the texel-to-o mapping of TargetGeometry.
std::vector<vpColVector> markerCentres(const TargetGeometry &target, int side)
{
  std::vector<vpColVector> points;
  for (int i = 0; i < kMarkerGrid; ++i) {
    for (int j = 0; j < kMarkerGrid; ++j) {
      if (!isMarker(i, j)) {
        continue;
      }
      const double u = markerStart(i, side) + 0.5 * kMarkerTexels;
      const double v = markerStart(j, side) + 0.5 * kMarkerTexels;
      vpColVector p(4);
      p[0] = (2.0 * u / side - 1.0) * target.halfWidth;
      p[1] = (2.0 * v / side - 1.0) * target.halfHeight;
      p[2] = 0.0;
      p[3] = 1.0;
      points.push_back(p);
    }
  }
  return points;
}

// Pixel projection of an o-frame point.
cv::Point2d project(const vpCameraParameters &cam, const vpHomogeneousMatrix &cMo, const vpColVector &oP)
{
  const vpColVector cP = cMo * oP;
  double u = 0.0, v = 0.0;
  vpMeterPixelConversion::convertPoint(cam, cP[0] / cP[2], cP[1] / cP[2], u, v);
  return {u, v};
}

// Largest distance between a detected marker centroid and the nearest projected marker centre;
// sets found to the number of markers fully inside the image.
double markerProjectionError(const cv::Mat &bgr, const vpCameraParameters &cam, const vpHomogeneousMatrix &cMo,
                             const std::vector<vpColVector> &centres, int &found)
{
  cv::Mat grey, mask, labels, stats, centroids;
  // Markers are at least 4 px apart in every view used, so the grown boxes see one marker each.
  cv::cvtColor(bgr, grey, cv::COLOR_BGR2GRAY);
  cv::threshold(grey, mask, 128, 255, cv::THRESH_BINARY);
  const int n = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8);
  double worst = 0.0;
  found = 0;
  for (int i = 1; i < n; ++i) {
    const int x = stats.at<int>(i, cv::CC_STAT_LEFT), y = stats.at<int>(i, cv::CC_STAT_TOP);
    const int w = stats.at<int>(i, cv::CC_STAT_WIDTH), h = stats.at<int>(i, cv::CC_STAT_HEIGHT);
    if (x <= 0 || y <= 0 || x + w >= bgr.cols || y + h >= bgr.rows || stats.at<int>(i, cv::CC_STAT_AREA) < 20) {
      continue; // cut by the image border or noise
    }
    // Grey-level weighted centroid over the blob's box grown by 2 px: sub-pixel, unlike the binary one.
    const cv::Rect box = cv::Rect(x - 2, y - 2, w + 4, h + 4) & cv::Rect(0, 0, bgr.cols, bgr.rows);
    double sw = 0.0, su = 0.0, sv = 0.0;
    for (int v = box.y; v < box.y + box.height; ++v) {
      for (int u = box.x; u < box.x + box.width; ++u) {
        const double g = std::max(0.0, grey.at<uchar>(v, u) - kMarkerBackgroundGrey); // ignores the table
        sw += g;
        su += g * u;
        sv += g * v;
      }
    }
    const cv::Point2d c(su / sw, sv / sw);
    double best = 1e9;
    for (const vpColVector &p : centres) {
      best = std::min(best, cv::norm(project(cam, cMo, p) - c));
    }
    worst = std::max(worst, best);
    ++found;
  }
  return worst;
}

// Largest |rendered - analytic| depth over a grid of pixels that see the target.
double depthError(const vpImage<float> &Z, const vpCameraParameters &cam, const vpHomogeneousMatrix &cMo,
                  const TargetGeometry &target, int &samples)
{
  // Target plane in c: n . X = n . t, with n the o z axis.
  const vpColVector n = cMo.getRotationMatrix().getCol(2);
  const vpTranslationVector t = cMo.getTranslationVector();
  const double d = n[0] * t[0] + n[1] * t[1] + n[2] * t[2];
  const vpHomogeneousMatrix oMc = cMo.inverse();
  double worst = 0.0;
  samples = 0;
  for (unsigned int v = 0; v < Z.getHeight(); v += 7) {
    for (unsigned int u = 0; u < Z.getWidth(); u += 7) {
      const double x = (u - cam.get_u0()) / cam.get_px(), y = (v - cam.get_v0()) / cam.get_py();
      const double z = d / (n[0] * x + n[1] * y + n[2]);
      vpColVector cP(4);
      cP[0] = x * z;
      cP[1] = y * z;
      cP[2] = z;
      cP[3] = 1.0;
      const vpColVector oP = oMc * cP;
      if (std::fabs(oP[0]) > target.halfWidth - kDepthEdgeMargin ||
          std::fabs(oP[1]) > target.halfHeight - kDepthEdgeMargin) {
        continue;
      }
      worst = std::max(worst, std::fabs(Z[v][u] - z));
      ++samples;
    }
  }
  return worst;
}

// Free-camera scene with the marker texture and a renderer.
struct FreeScene
{
  // Loads the scene at its reference keyframe with the marker texture.
  explicit FreeScene(const RenderOptions &options)
    : model(siftvs::sim::scenePath(siftvs::sim::SceneKind::FreeCamera)), target(siftvs::sim::targetGeometry(model))
  {
    model.resetToKeyframe("reference");
    side = model.model()->tex_width[target.textureId];
    siftvs::sim::replaceTexture(*model.model(), target.textureId, markerTexture(side));
    camera = std::make_unique<siftvs::sim::FreeCamera>(model);
    wMc_ref = camera->pose();
    renderer = std::make_unique<Renderer>(model.model(), options);
  }
  Model model;
  TargetGeometry target;
  int side = 0;
  std::unique_ptr<siftvs::sim::FreeCamera> camera;
  vpHomogeneousMatrix wMc_ref;
  std::unique_ptr<Renderer> renderer;
};

// Displacements exercising every axis (mm, deg), all keeping most of the target in view.
const std::vector<siftvs::sim::Displacement> kViews = {{0, 0, 0, 0, 0, 0},         {30, -20, 40, 0, 0, 0},
                                                       {0, 0, -120, 0, 0, 35},     {-20, 15, 10, 12, -8, 5},
                                                       {10, 40, -60, -20, 0, -60}, {-40, 0, 50, 0, 18, 170}};

TEST(Renderer, ImageIsNotBlank)
{
  Model model(siftvs::sim::scenePath(siftvs::sim::SceneKind::Katana));
  model.resetToKeyframe("reference");
  for (bool quality : {false, true}) {
    RenderOptions options;
    options.width = 320;
    options.height = 240;
    options.quality = quality;
    Renderer renderer(model.model(), options);
    vpImage<unsigned char> I;
    renderer.renderGray(model.data(), siftvs::sim::servoCameraId(model), I);
    ASSERT_EQ(I.getWidth(), 320u);
    ASSERT_EQ(I.getHeight(), 240u);
    double sum = 0.0, sum2 = 0.0;
    for (unsigned int i = 0; i < I.getSize(); ++i) {
      sum += I.bitmap[i];
      sum2 += double(I.bitmap[i]) * I.bitmap[i];
    }
    const double mean = sum / I.getSize();
    EXPECT_GT(std::sqrt(sum2 / I.getSize() - mean * mean), kMinImageStd) << "quality " << quality;
  }
}

TEST(Renderer, MarkersProjectWhereCameraParametersAndPoseSay)
{
  for (bool quality : {false, true}) {
    RenderOptions options;
    options.quality = quality;
    FreeScene scene(options);
    const vpCameraParameters cam = scene.renderer->cameraParameters(scene.camera->cameraId());
    const std::vector<vpColVector> centres = markerCentres(scene.target, scene.side);
    cv::Mat bgr;
    double worst = 0.0;
    for (const auto &view : kViews) {
      scene.camera->setPose(scene.wMc_ref * siftvs::sim::displacementToPose(view));
      scene.renderer->renderBgr(scene.model.data(), scene.camera->cameraId(), bgr);
      const vpHomogeneousMatrix cMo = scene.camera->pose().inverse() * scene.target.wMo;
      int found = 0;
      const double error = markerProjectionError(bgr, cam, cMo, centres, found);
      EXPECT_GE(found, kMinMarkers) << "view dz " << view.dz_mm << " rz " << view.rz_deg;
      EXPECT_LT(error, kProjectionTolerancePx)
          << "quality " << quality << " view dz " << view.dz_mm << " rz " << view.rz_deg;
      worst = std::max(worst, error);
    }
    std::cout << "[ projection ] free camera, " << (quality ? "quality" : "fast") << ": worst marker error " << worst
              << " px over " << kViews.size() << " views\n";
  }
}

TEST(Renderer, TargetCornersProjectWithinOnePixel)
{
  // Uniform white target seen whole from 0.6 m with cMo of identity rotation: its image is an
  // axis-aligned rectangle whose extreme pixel centres lie within 1 px of the projected corners.
  RenderOptions options;
  FreeScene scene(options);
  siftvs::sim::replaceTexture(*scene.model.model(), scene.target.textureId,
                              cv::Mat(4, 4, CV_8UC3, cv::Scalar::all(255)));
  scene.renderer->uploadTexture(scene.target.textureId);
  scene.camera->setPose(scene.wMc_ref * siftvs::sim::displacementToPose({7, -4, -350, 0, 0, 0}));
  cv::Mat bgr, grey, mask;
  scene.renderer->renderBgr(scene.model.data(), scene.camera->cameraId(), bgr);
  cv::cvtColor(bgr, grey, cv::COLOR_BGR2GRAY);
  cv::threshold(grey, mask, 160, 255, cv::THRESH_BINARY);
  const cv::Rect box = cv::boundingRect(mask);
  const vpCameraParameters cam = scene.renderer->cameraParameters(scene.camera->cameraId());
  const vpHomogeneousMatrix cMo = scene.camera->pose().inverse() * scene.target.wMo;
  double uMin = 1e9, uMax = -1e9, vMin = 1e9, vMax = -1e9;
  for (int sx : {-1, 1}) {
    for (int sy : {-1, 1}) {
      vpColVector corner(4);
      corner[0] = sx * scene.target.halfWidth;
      corner[1] = sy * scene.target.halfHeight;
      corner[3] = 1.0;
      const cv::Point2d p = project(cam, cMo, corner);
      uMin = std::min(uMin, p.x);
      uMax = std::max(uMax, p.x);
      vMin = std::min(vMin, p.y);
      vMax = std::max(vMax, p.y);
    }
  }
  std::cout << "[ projection ] target corners: errors " << box.x - uMin << ", " << box.x + box.width - 1 - uMax << ", "
            << box.y - vMin << ", " << box.y + box.height - 1 - vMax << " px\n";
  EXPECT_LT(std::fabs(box.x - uMin), kProjectionTolerancePx);
  EXPECT_LT(std::fabs(box.x + box.width - 1 - uMax), kProjectionTolerancePx);
  EXPECT_LT(std::fabs(box.y - vMin), kProjectionTolerancePx);
  EXPECT_LT(std::fabs(box.y + box.height - 1 - vMax), kProjectionTolerancePx);
}

TEST(Renderer, EyeInHandMarkersProjectWithinOnePixel)
{
  Model model(siftvs::sim::scenePath(siftvs::sim::SceneKind::Katana));
  siftvs::sim::KatanaArm arm(model);
  arm.reset("reference");
  const TargetGeometry target = siftvs::sim::targetGeometry(model);
  const int side = model.model()->tex_width[target.textureId];
  siftvs::sim::replaceTexture(*model.model(), target.textureId, markerTexture(side));
  RenderOptions options;
  options.width = 320;
  options.height = 240;
  Renderer renderer(model.model(), options);
  const vpCameraParameters cam = renderer.cameraParameters(arm.cameraId());
  const vpHomogeneousMatrix wMc_ref = arm.wMc();
  cv::Mat bgr;
  for (const auto &view : std::vector<siftvs::sim::Displacement>{{0, 0, 0, 0, 0, 0}, {20, -15, 30, 0, 0, 25}}) {
    arm.moveCameraTo(wMc_ref * siftvs::sim::displacementToPose(view));
    renderer.renderBgr(model.data(), arm.cameraId(), bgr);
    int found = 0;
    const double error =
        markerProjectionError(bgr, cam, arm.wMc().inverse() * target.wMo, markerCentres(target, side), found);
    EXPECT_GE(found, kMinMarkers);
    EXPECT_LT(error, kProjectionTolerancePx);
    std::cout << "[ projection ] eye-in-hand, view dz " << view.dz_mm << ": worst marker error " << error << " px ("
              << found << " markers)\n";
  }
}

TEST(Renderer, DepthIsMetricZAlongTheOpticalAxis)
{
  RenderOptions options;
  FreeScene scene(options);
  const vpCameraParameters cam = scene.renderer->cameraParameters(scene.camera->cameraId());
  vpImage<float> Z;
  double worst = 0.0;
  for (const auto &view : kViews) {
    scene.camera->setPose(scene.wMc_ref * siftvs::sim::displacementToPose(view));
    scene.renderer->renderDepth(scene.model.data(), scene.camera->cameraId(), Z);
    int samples = 0;
    const double error = depthError(Z, cam, scene.camera->pose().inverse() * scene.target.wMo, scene.target, samples);
    EXPECT_GT(samples, 1000);
    EXPECT_LT(error, kDepthToleranceM) << "view dz " << view.dz_mm << " rz " << view.rz_deg;
    worst = std::max(worst, error);
  }
  std::cout << "[ depth ] worst depth error " << worst * 1e3 << " mm over " << kViews.size() << " views\n";
}

TEST(Renderer, EmptyPixelsReadTheFarPlane)
{
  RenderOptions options;
  options.width = 64;
  options.height = 48;
  FreeScene scene(options);
  // Looking up at the sky (skybox off in fast mode).
  scene.camera->setPose(scene.wMc_ref * siftvs::sim::displacementToPose({0, 0, 0, 180, 0, 0}));
  vpImage<float> Z;
  scene.renderer->renderDepth(scene.model.data(), scene.camera->cameraId(), Z);
  EXPECT_NEAR(Z[24][32], scene.renderer->zFar(), 1e-3 * scene.renderer->zFar());
  EXPECT_TRUE(scene.renderer->isNoHit(Z[24][32]));
  EXPECT_NEAR(scene.renderer->zNear(), 0.01, 1e-8); // vis.map.znear is a float
}

TEST(Renderer, NoHitIsTheFarPlaneAndTheSkyboxNotTheTarget)
{
  RenderOptions options;
  options.width = 64;
  options.height = 48;
  FreeScene scene(options);
  vpImage<float> Z;
  scene.renderer->renderDepth(scene.model.data(), scene.camera->cameraId(), Z);
  EXPECT_FALSE(scene.renderer->isNoHit(Z[24][32])); // the target, 0.25 m ahead
  const auto zFar = static_cast<float>(scene.renderer->zFar());
  EXPECT_TRUE(scene.renderer->isNoHit(zFar));
  EXPECT_TRUE(scene.renderer->isNoHit(0.7f * zFar)); // where MuJoCo draws the skybox
  EXPECT_FALSE(scene.renderer->isNoHit(0.6f * zFar));
}

TEST(Renderer, AllOutputFormatsAgree)
{
  RenderOptions options;
  options.width = 96;
  options.height = 72;
  FreeScene scene(options);
  const int cam = scene.camera->cameraId();
  std::vector<unsigned char> rgb(3 * 96 * 72);
  std::vector<float> depth(96 * 72);
  scene.renderer->render(scene.model.data(), cam, rgb.data(), depth.data());
  vpImage<vpRGBa> I;
  vpImage<float> Z;
  scene.renderer->renderRgbDepth(scene.model.data(), cam, I, Z);
  vpImage<vpRGBa> I2;
  scene.renderer->renderRgb(scene.model.data(), cam, I2);
  vpImage<unsigned char> G;
  scene.renderer->renderGray(scene.model.data(), cam, G);
  vpImage<unsigned char> G2;
  vpImageConvert::convert(I, G2);
  cv::Mat bgr, cvDepth;
  scene.renderer->renderBgr(scene.model.data(), cam, bgr);
  scene.renderer->renderDepth(scene.model.data(), cam, cvDepth);
  for (int i = 0; i < 96 * 72; ++i) {
    ASSERT_EQ(I.bitmap[i].R, rgb[3 * i]);
    ASSERT_EQ(I.bitmap[i].G, rgb[3 * i + 1]);
    ASSERT_EQ(I.bitmap[i].B, rgb[3 * i + 2]);
    ASSERT_TRUE(I2.bitmap[i].R == I.bitmap[i].R && I2.bitmap[i].G == I.bitmap[i].G && I2.bitmap[i].B == I.bitmap[i].B);
    ASSERT_NEAR(G.bitmap[i], G2.bitmap[i], 1);
    ASSERT_EQ(bgr.data[3 * i], rgb[3 * i + 2]);
    ASSERT_EQ(Z.bitmap[i], depth[i]);
    ASSERT_EQ(cvDepth.ptr<float>()[i], depth[i]);
  }
}

TEST(Renderer, SeveralRenderersCoexist)
{
  Model model(siftvs::sim::scenePath(siftvs::sim::SceneKind::FreeCamera));
  model.resetToKeyframe("reference");
  RenderOptions small;
  small.width = 80;
  small.height = 60;
  RenderOptions large;
  large.width = 160;
  large.height = 120;
  Renderer a(model.model(), small);
  Renderer b(model.model(), large);
  cv::Mat ia, ib, ia2;
  a.renderBgr(model.data(), 0, ia);
  b.renderBgr(model.data(), 0, ib);
  a.renderBgr(model.data(), 0, ia2);
  EXPECT_EQ(ib.cols, 160);
  EXPECT_EQ(cv::norm(ia, ia2, cv::NORM_INF), 0.0);
  cv::Mat ibSmall;
  cv::resize(ib, ibSmall, ia.size(), 0, 0, cv::INTER_AREA);
  EXPECT_LT(cv::norm(ia, ibSmall, cv::NORM_L1) / (static_cast<double>(ia.total()) * 3.0),
            25.0); // same view at two sizes
}

TEST(Renderer, BadArgumentsThrow)
{
  Model model(siftvs::sim::scenePath(siftvs::sim::SceneKind::FreeCamera));
  RenderOptions options;
  options.width = 0;
  EXPECT_THROW(Renderer(model.model(), options), siftvs::Exception);
  options.width = 32;
  options.height = 100000;
  EXPECT_THROW(Renderer(model.model(), options), siftvs::Exception);
  options.height = 24;
  Renderer renderer(model.model(), options);
  vpImage<vpRGBa> I;
  try {
    renderer.renderRgb(model.data(), 7, I);
    FAIL();
  }
  catch (const siftvs::Exception &e) {
    EXPECT_EQ(e.code(), siftvs::Exception::Code::InvalidArgument);
  }
  EXPECT_THROW(renderer.uploadTexture(99), siftvs::Exception);
}

} // namespace
