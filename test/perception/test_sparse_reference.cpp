// Sparse references (SiftOptions::sparseKeypoints): a small textured object on a plain background gives a
// downscaled detector few keypoints, so the reference is detected again at full resolution and the current
// images with it; a dense reference keeps the downscale. Checked here: more keypoints and more verified matches
// on a moved view than the same matcher without adaptation, and the detection scale the matcher reports. The
// size of the gain is measured on the rendered sparse scene (scripts/run_sparse.sh, docs/results/sparse; the
// closed loops of test/servo: servo_cli.sparse_scene_*); this smooth synthetic texture gains less (68 to 113).
#include <memory>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include <siftvs/Exception.h>
#include <siftvs/perception/SiftMatcher.h>

#include "Reference.h"

#include "SyntheticImages.h"

namespace
{

using siftvs::Correspondences;
using siftvs::Exception;
using namespace siftvs::perception;
using namespace siftvs::perception::test;

const cv::Size kImage(640, 480);
const cv::Size kObject(150, 110); // 5 % of the image, as the sparse scene's package

// a plain grey desk with one small textured object at its centre
cv::Mat sparseScene()
{
  cv::Mat desk(kImage, CV_8UC1, cv::Scalar(140));
  makeTexture(kObject, 5)
      .copyTo(desk(cv::Rect((kImage.width - kObject.width) / 2, (kImage.height - kObject.height) / 2, kObject.width,
                            kObject.height)));
  return desk;
}

// the options without the adaptation: today's detection at the default downscale
SiftOptions withoutAdaptation()
{
  SiftOptions o;
  o.sparseKeypoints = 0;
  return o;
}

// verified matches of \p matcher on the sparse scene moved by 6 px and turned by 4 degrees
std::size_t verifiedOnMovedView(SiftMatcher &matcher)
{
  cv::Mat moved;
  const cv::Matx33d H = translation(6.0, -4.0) * rotationZoom(kImage, 4.0, 1.03);
  cv::warpPerspective(sparseScene(), moved, cv::Mat(H), kImage, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
  Correspondences c;
  matcher.match(moved, c);
  return c.size();
}

TEST(SparseReference, IsDetectedAtFullResolution)
{
  const vpCameraParameters cam = cameraFor(kImage);
  const auto adapted = Reference::create(sparseScene(), cam);
  const auto plain = Reference::create(sparseScene(), cam, withoutAdaptation());
  ASSERT_LT(plain->size(), static_cast<std::size_t>(SiftOptions().sparseKeypoints)) << "the scene must be sparse";
  EXPECT_DOUBLE_EQ(plain->detectionOptions().downscale, SiftOptions().downscale);
  EXPECT_DOUBLE_EQ(adapted->detectionOptions().downscale, 1.0);
  EXPECT_EQ(adapted->siftOptions(), SiftOptions()) << "what was asked stays what the reference says it was made with";
  EXPECT_GT(adapted->size(), plain->size()) << adapted->size() << " against " << plain->size();
}

TEST(SparseReference, ADenseReferenceKeepsTheDownscale)
{
  const auto dense = Reference::create(makeTexture(kImage, 7), cameraFor(kImage));
  ASSERT_GE(dense->size(), static_cast<std::size_t>(SiftOptions().sparseKeypoints));
  EXPECT_EQ(dense->detectionOptions(), SiftOptions());
}

TEST(SparseReference, TheMatcherDetectsAtTheReferencesScaleAndVerifiesTwiceAsMany)
{
  const vpCameraParameters cam = cameraFor(kImage);
  SiftMatcher adaptive(cam);
  SiftMatcher plain(cam, withoutAdaptation());
  adaptive.setReference(sparseScene());
  plain.setReference(sparseScene());
  EXPECT_DOUBLE_EQ(adaptive.detectionOptions().downscale, 1.0);
  EXPECT_EQ(adaptive.siftOptions(), SiftOptions());
  const std::size_t many = verifiedOnMovedView(adaptive);
  EXPECT_DOUBLE_EQ(adaptive.lastStats().detectionScale, 1.0) << "the stats say which scale was used";
  const std::size_t few = verifiedOnMovedView(plain);
  EXPECT_DOUBLE_EQ(plain.lastStats().detectionScale, SiftOptions().downscale);
  EXPECT_GT(many, few) << many << " against " << few;

  // a dense reference afterwards puts the matcher back at the options' downscale
  adaptive.setReference(makeTexture(kImage, 7));
  EXPECT_EQ(adaptive.detectionOptions(), SiftOptions());
}

TEST(SparseReference, AReferenceAskedWithOtherOptionsIsStillRefused)
{
  const vpCameraParameters cam = cameraFor(kImage);
  SiftMatcher matcher(cam);
  EXPECT_THROW(matcher.setReference(Reference::create(sparseScene(), cam, withoutAdaptation())), Exception);
  SiftOptions negative;
  negative.sparseKeypoints = -1;
  EXPECT_THROW(SiftMatcher(cam, negative), Exception);
}

} // namespace
