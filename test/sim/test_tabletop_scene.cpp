// The tabletop scenes (both arrangements): they load and render, no two objects share a texture, the objects stand
// on the table with relief, and the reference view sees the goal and at least three other objects.
#include <siftvs/Exception.h>
#include <siftvs/sim/Model.h>
#include <siftvs/sim/Renderer.h>
#include <siftvs/sim/Scene.h>
#include <siftvs/sim/SceneSetup.h>

#include "ModelPaths.h"

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <visp3/core/vpImage.h>
#include <visp3/core/vpMeterPixelConversion.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <string>
#include <vector>

namespace
{

constexpr int kMinObjects = 8;                    // the 8-12 objects besides the table
constexpr int kMinVisibleOthers = 3;              // objects other than the goal seen from the reference view
constexpr double kVisibleDepthToleranceM = 0.005; // rendered depth at an object's top centre vs its geometry
constexpr double kMaxTextureCorrelation = 0.5;    // |ZNCC| between two textures' grey levels, resampled alike
constexpr double kMinReliefM = 0.02;              // the lowest object top above the table
constexpr double kMaxReliefM = 0.30;              // the highest

using siftvs::sim::Model;

// the geoms that carry a textured material, other than the target: the objects
std::vector<int> objectGeoms(const mjModel *m)
{
  std::vector<int> geoms;
  const int target = mj_name2id(m, mjOBJ_GEOM, siftvs::sim::names::kTarget);
  for (int g = 0; g < m->ngeom; ++g) {
    const int material = m->geom_matid[g];
    if (g != target && material >= 0 && m->mat_texid[material] >= 0 && m->geom_type[g] != mjGEOM_PLANE) {
      geoms.push_back(g);
    }
  }
  return geoms;
}

// a texture's grey levels on a 64 × 64 grid of nearest texels, for comparing textures of any size
std::vector<double> greyThumbnail(const mjModel *m, int texture)
{
  const int w = m->tex_width[texture];
  const int h = m->tex_height[texture];
  const unsigned char *rgb = m->tex_rgb + m->tex_adr[texture];
  std::vector<double> grey;
  for (int i = 0; i < 64; ++i) {
    for (int j = 0; j < 64; ++j) {
      const int u = (2 * j + 1) * w / 128;
      const int v = (2 * i + 1) * h / 128;
      const unsigned char *p = rgb + 3 * (static_cast<std::ptrdiff_t>(v) * w + u);
      grey.push_back(0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2]);
    }
  }
  return grey;
}

// zero-mean normalised cross-correlation of two equally long sequences
double zncc(const std::vector<double> &a, const std::vector<double> &b)
{
  double ma = 0.0, mb = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    ma += a[k];
    mb += b[k];
  }
  ma /= static_cast<double>(a.size());
  mb /= static_cast<double>(b.size());
  double ab = 0.0, aa = 0.0, bb = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    ab += (a[k] - ma) * (b[k] - mb);
    aa += (a[k] - ma) * (a[k] - ma);
    bb += (b[k] - mb) * (b[k] - mb);
  }
  return ab / std::sqrt(aa * bb);
}

// the world position of the centre of a box's or cylinder's top face
vpColVector topCentre(const mjModel *m, const mjData *d, int g)
{
  const double half = m->geom_type[g] == mjGEOM_BOX ? m->geom_size[3 * g + 2] : m->geom_size[3 * g + 1];
  vpColVector p(4, 1.0);
  for (int k = 0; k < 3; ++k) {
    p[k] = d->geom_xpos[3 * g + k] + d->geom_xmat[9 * g + 3 * k + 2] * half; // + half · (the geom's z axis)
  }
  return p;
}

// geoms that are part of another object (a mug's handle)
bool isPart(const mjModel *m, int g)
{
  return std::string(mj_id2name(m, mjOBJ_GEOM, g)).find("_handle") != std::string::npos;
}

class TabletopScene : public ::testing::TestWithParam<siftvs::sim::SceneKind>
{};

TEST_P(TabletopScene, HasEnoughObjectsEachWithItsOwnTexture)
{
  const Model model(siftvs::sim::scenePath(GetParam()));
  const mjModel *m = model.model();
  const std::vector<int> geoms = objectGeoms(m);
  std::set<std::string> bodies;
  std::set<int> textures;
  for (const int g : geoms) {
    const int body = m->geom_bodyid[g];
    bodies.insert(body == 0 ? mj_id2name(m, mjOBJ_GEOM, g)
                            : mj_id2name(m, mjOBJ_BODY, body)); // a mug and its handle are one
    textures.insert(m->mat_texid[m->geom_matid[g]]);
  }
  EXPECT_GE(static_cast<int>(bodies.size()), kMinObjects);
  EXPECT_EQ(textures.size(), bodies.size()) << "two objects share a texture";
  textures.insert(m->mat_texid[m->geom_matid[mj_name2id(m, mjOBJ_GEOM, siftvs::sim::names::kTarget)]]);
  const std::vector<int> all(textures.begin(), textures.end());
  for (std::size_t a = 0; a < all.size(); ++a) {
    for (std::size_t b = a + 1; b < all.size(); ++b) {
      const double r = zncc(greyThumbnail(m, all[a]), greyThumbnail(m, all[b]));
      EXPECT_LT(std::abs(r), kMaxTextureCorrelation)
          << mj_id2name(m, mjOBJ_TEXTURE, all[a]) << " and " << mj_id2name(m, mjOBJ_TEXTURE, all[b]);
    }
  }
}

TEST_P(TabletopScene, ObjectsStandOnTheTableWithRelief)
{
  Model model(siftvs::sim::scenePath(GetParam()));
  model.resetToKeyframe(siftvs::sim::names::kReferenceKey);
  const mjModel *m = model.model();
  double lowest = 1.0, highest = 0.0;
  for (const int g : objectGeoms(m)) {
    if (isPart(m, g)) {
      continue; // hangs off the mug
    }
    const double half = m->geom_type[g] == mjGEOM_BOX ? m->geom_size[3 * g + 2] : m->geom_size[3 * g + 1];
    EXPECT_NEAR(model.data()->geom_xpos[3 * g + 2] - half, 0.0, 1e-9) << mj_id2name(m, mjOBJ_GEOM, g);
    const double top = topCentre(m, model.data(), g)[2];
    lowest = std::min(lowest, top);
    highest = std::max(highest, top);
  }
  EXPECT_GE(lowest, kMinReliefM);
  EXPECT_LE(highest, kMaxReliefM);
}

TEST_P(TabletopScene, ReferenceViewSeesTheGoalAndOtherObjects)
{
  Model model(siftvs::sim::scenePath(GetParam()));
  model.resetToKeyframe(siftvs::sim::names::kReferenceKey);
  const mjModel *m = model.model();
  const int cam = siftvs::sim::servoCameraId(model);
  ASSERT_GE(cam, 0);
  siftvs::sim::Renderer renderer(m, siftvs::sim::RenderOptions{640, 480, false, 2000});
  vpImage<float> Z;
  renderer.renderDepth(model.data(), cam, Z);
  const vpCameraParameters camera = renderer.cameraParameters(cam);
  const vpHomogeneousMatrix cMw = siftvs::sim::referenceCameraPose(model, cam).inverse();

  std::set<std::string> seen;
  for (const int g : objectGeoms(m)) {
    const vpColVector cP = cMw * topCentre(m, model.data(), g);
    double u = 0.0, v = 0.0;
    vpMeterPixelConversion::convertPoint(camera, cP[0] / cP[2], cP[1] / cP[2], u, v);
    const int iu = static_cast<int>(std::lround(u));
    const int iv = static_cast<int>(std::lround(v));
    if (cP[2] > 0.0 && iu >= 0 && iv >= 0 && iu < 640 && iv < 480 &&
        std::abs(Z[static_cast<unsigned>(iv)][static_cast<unsigned>(iu)] - cP[2]) < kVisibleDepthToleranceM) {
      seen.insert(mj_id2name(m, mjOBJ_GEOM, g));
    }
  }
  for (auto it = seen.begin(); it != seen.end();) {
    it = it->find("goal_box") != std::string::npos ? seen.erase(it) : std::next(it); // its top is the target card's
  }
  EXPECT_GE(static_cast<int>(seen.size()), kMinVisibleOthers) << seen.size() << " other objects seen";

  // the target: its centre at the principal point, 0.50 m away, its face a third of the image wide
  const siftvs::sim::TargetGeometry target = siftvs::sim::targetGeometry(model);
  const vpHomogeneousMatrix cMo = cMw * target.wMo;
  EXPECT_NEAR(cMo[2][3], 0.50, 1e-6);
  EXPECT_NEAR(cMo[0][3], 0.0, 1e-6);
  EXPECT_NEAR(cMo[1][3], 0.0, 1e-6);
  const double widthFraction = 2.0 * target.halfWidth / cMo[2][3] * camera.get_px() / 640.0;
  EXPECT_GT(widthFraction, 0.3);
  EXPECT_LT(widthFraction, 0.45);
}

} // namespace

namespace
{

using siftvs::sim::SceneSetup;
using siftvs::sim::SceneSpec;

INSTANTIATE_TEST_SUITE_P(BothArrangements, TabletopScene,
                         ::testing::Values(siftvs::sim::SceneKind::Tabletop, siftvs::sim::SceneKind::TabletopB));

TEST(TabletopSceneSetup, EveryObjectsTextureCanBeReplaced)
{
  SceneSetup tabletop(SceneSpec{"tabletop", "", "", siftvs::sim::RenderOptions{160, 120, false, 2000}});
  const std::vector<int> ids = tabletop.objectTextureIds();
  ASSERT_EQ(ids.size(), 10U); // the target's and nine objects' (the mug's handle shares the mug's)
  EXPECT_EQ(ids.front(), tabletop.target().textureId);
  EXPECT_EQ(std::set<int>(ids.begin(), ids.end()).size(), ids.size());

  // a cube texture replaced by black: the rendered reference view darkens
  const int tallBox = tabletop.model().id(mjOBJ_TEXTURE, "tall_box");
  ASSERT_NE(std::find(ids.begin(), ids.end(), tallBox), ids.end());
  vpImage<unsigned char> before, after;
  tabletop.model().resetToKeyframe(siftvs::sim::names::kReferenceKey);
  tabletop.renderer().renderGray(tabletop.model().data(), tabletop.cameraId(), before);
  const cv::Mat clean = tabletop.texture(tallBox);
  EXPECT_EQ(clean.rows, 6 * clean.cols); // a cube's faces, stacked
  tabletop.setTexture(tallBox, cv::Mat(clean.size(), clean.type(), cv::Scalar::all(0)));
  tabletop.renderer().renderGray(tabletop.model().data(), tabletop.cameraId(), after);
  double sumBefore = 0.0, sumAfter = 0.0;
  for (unsigned k = 0; k < before.getSize(); ++k) {
    sumBefore += before.bitmap[k];
    sumAfter += after.bitmap[k];
  }
  EXPECT_LT(sumAfter, sumBefore);
  EXPECT_THROW(tabletop.texture(-1), siftvs::Exception);
  EXPECT_THROW(tabletop.setTexture(1000, clean), siftvs::Exception);

  SceneSetup poster(SceneSpec{"poster", "", "", siftvs::sim::RenderOptions{160, 120, false, 2000}});
  EXPECT_EQ(poster.objectTextureIds(), std::vector<int>{poster.target().textureId}); // its floor is a plane
}

} // namespace
