// The ViT-VS texture perturbation: each part's statistics (erase rate, erased fraction and aspect,
// brightness and contrast factors, noise std) as the protocol states them, what each part does to
// the pixels, determinism by seed, the parts alone equal to the parts within the whole, and bad input.
#include <cmath>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include <siftvs/Exception.h>
#include <siftvs/experiments/TexturePerturbation.h>

namespace
{

using siftvs::experiments::perturbTexture;
using siftvs::experiments::TexturePerturbation;
using siftvs::experiments::TexturePerturbationDraw;

constexpr int kDraws = 4000;
constexpr double kRateTolerance = 0.03;  // absolute: 4000 draws estimate a rate of 0.5 to 0.008 (std)
constexpr double kMeanTolerance = 0.02;  // of a factor's mean: 4000 uniform draws over 1.2 estimate it to 0.005
constexpr double kNoiseTolerance = 0.02; // relative: 196k samples estimate a std to 0.2 %

// a uniform grey texture (no saturation for moderate changes)
cv::Mat grey(int width, int height, unsigned char level) { return {height, width, CV_8UC3, cv::Scalar::all(level)}; }

TEST(TexturePerturbation, ErasingAsRandomErasingDraws)
{
  const cv::Mat clean = grey(160, 120, 128);
  cv::Mat out;
  int erased = 0;
  double minFraction = 1.0, maxFraction = 0.0, minAspect = 1e9, maxAspect = 0.0;
  for (int seed = 0; seed < kDraws; ++seed) {
    const TexturePerturbationDraw d = perturbTexture(clean, TexturePerturbation::Erase, seed, out);
    EXPECT_EQ(d.brightness, 1.0);
    EXPECT_EQ(d.noiseSigma, 0.0);
    if (!d.erased) {
      ASSERT_EQ(cv::norm(out, clean, cv::NORM_INF), 0.0) << "nothing erased, nothing changed";
      continue;
    }
    ++erased;
    const cv::Rect r = d.erasedRect;
    ASSERT_TRUE((r & cv::Rect(0, 0, clean.cols, clean.rows)) == r) << "inside the texture";
    // black inside, untouched outside
    ASSERT_EQ(cv::countNonZero(out(r).reshape(1)), 0);
    ASSERT_EQ(cv::sum(out)[0], cv::sum(clean)[0] - 128.0 * r.area());
    minFraction = std::min(minFraction, d.erasedFraction);
    maxFraction = std::max(maxFraction, d.erasedFraction);
    const double aspect = static_cast<double>(r.height) / r.width;
    minAspect = std::min(minAspect, aspect);
    maxAspect = std::max(maxAspect, aspect);
  }
  EXPECT_NEAR(static_cast<double>(erased) / kDraws, 0.5, kRateTolerance);
  // rounding the sides to whole pixels moves a fraction and an aspect a little
  EXPECT_GE(minFraction, 0.018);
  EXPECT_LT(minFraction, 0.025);
  EXPECT_LE(maxFraction, 0.34);
  EXPECT_GT(maxFraction, 0.30);
  EXPECT_GE(minAspect, 0.27);
  EXPECT_LT(minAspect, 0.40);
  EXPECT_LE(maxAspect, 3.6);
  EXPECT_GT(maxAspect, 2.5);
}

TEST(TexturePerturbation, BrightnessThenContrastAboutTheMean)
{
  // a two-level texture: brightness scales both levels, contrast their distance to the mean grey
  cv::Mat clean = grey(100, 100, 60);
  clean(cv::Rect(0, 0, 50, 100)).setTo(cv::Scalar::all(100));
  cv::Mat out;
  double sumB = 0.0, sumC = 0.0, lowB = 9, highB = 0, lowC = 9, highC = 0;
  for (int seed = 0; seed < kDraws; ++seed) {
    const TexturePerturbationDraw d = perturbTexture(clean, TexturePerturbation::BrightnessContrast, seed, out);
    EXPECT_FALSE(d.erased);
    ASSERT_GE(d.brightness, 0.4);
    ASSERT_LT(d.brightness, 1.6);
    ASSERT_GE(d.contrast, 0.6);
    ASSERT_LT(d.contrast, 1.4);
    sumB += d.brightness;
    sumC += d.contrast;
    lowB = std::min(lowB, d.brightness), highB = std::max(highB, d.brightness);
    lowC = std::min(lowC, d.contrast), highC = std::max(highC, d.contrast);
    if (seed < 50) {
      const double bright = 100 * d.brightness, dark = 60 * d.brightness, mean = 0.5 * (bright + dark);
      const double expectBright = mean + d.contrast * (bright - mean), expectDark = mean + d.contrast * (dark - mean);
      EXPECT_NEAR(out.at<cv::Vec3b>(10, 10)[0], std::min(255.0, expectBright), 0.5 + 1e-9) << seed;
      EXPECT_NEAR(out.at<cv::Vec3b>(10, 90)[2], std::min(255.0, expectDark), 0.5 + 1e-9) << seed;
    }
  }
  EXPECT_NEAR(sumB / kDraws, 1.0, kMeanTolerance);
  EXPECT_NEAR(sumC / kDraws, 1.0, kMeanTolerance);
  EXPECT_LT(lowB, 0.41);
  EXPECT_GT(highB, 1.59);
  EXPECT_LT(lowC, 0.61);
  EXPECT_GT(highC, 1.39);
}

TEST(TexturePerturbation, StaticNoiseOfFivePercentOfFullScale)
{
  const cv::Mat clean = grey(256, 256, 128);
  cv::Mat out, diff;
  const TexturePerturbationDraw d = perturbTexture(clean, TexturePerturbation::StaticNoise, 42, out);
  EXPECT_DOUBLE_EQ(d.noiseSigma, 0.05 * 255.0);
  out.convertTo(diff, CV_64F);
  diff -= cv::Scalar::all(128.0);
  cv::Scalar mean, std;
  cv::meanStdDev(diff.reshape(1), mean, std);
  EXPECT_NEAR(mean[0], 0.0, 0.1);
  // rounding to whole grey levels adds 1/12 to the variance
  EXPECT_NEAR(std[0], std::sqrt(d.noiseSigma * d.noiseSigma + 1.0 / 12.0), kNoiseTolerance * d.noiseSigma);
  // clamped at full scale
  const cv::Mat white = grey(64, 64, 250);
  perturbTexture(white, TexturePerturbation::StaticNoise, 1, out);
  double highest = 0.0;
  cv::minMaxLoc(out.reshape(1), nullptr, &highest);
  EXPECT_EQ(highest, 255.0);
}

TEST(TexturePerturbation, DeterministicAndThePartsAreTheWholesParts)
{
  cv::Mat clean(120, 160, CV_8UC3);
  cv::randu(clean, 0, 256);
  cv::Mat a, b, c, part;
  for (std::uint64_t seed : {1u, 2u, 77u}) {
    const TexturePerturbationDraw da = perturbTexture(clean, TexturePerturbation::Vitvs, seed, a);
    const TexturePerturbationDraw db = perturbTexture(clean, TexturePerturbation::Vitvs, seed, b);
    EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0.0) << "the same seed, the same texture";
    perturbTexture(clean, TexturePerturbation::Vitvs, seed + 1000, c);
    EXPECT_GT(cv::norm(a, c, cv::NORM_INF), 0.0) << "another seed, another texture";
    EXPECT_EQ(da.erasedRect, db.erasedRect);
    const TexturePerturbationDraw erase = perturbTexture(clean, TexturePerturbation::Erase, seed, part);
    EXPECT_EQ(erase.erasedRect, da.erasedRect);
    const TexturePerturbationDraw light = perturbTexture(clean, TexturePerturbation::BrightnessContrast, seed, part);
    EXPECT_EQ(light.brightness, da.brightness);
    EXPECT_EQ(light.contrast, da.contrast);
  }
  perturbTexture(clean, TexturePerturbation::None, 5, part);
  EXPECT_EQ(cv::norm(part, clean, cv::NORM_INF), 0.0);
  const cv::Mat grey8(40, 40, CV_8UC1, cv::Scalar(90));
  perturbTexture(grey8, TexturePerturbation::Vitvs, 3, part);
  EXPECT_EQ(part.type(), CV_8UC1);
}

TEST(TexturePerturbation, NamesAndBadInput)
{
  for (TexturePerturbation k : {TexturePerturbation::None, TexturePerturbation::Vitvs, TexturePerturbation::Erase,
                                TexturePerturbation::BrightnessContrast, TexturePerturbation::StaticNoise}) {
    EXPECT_EQ(siftvs::parseName<TexturePerturbation>(siftvs::experiments::toString(k)), k);
  }
  try {
    siftvs::parseName<TexturePerturbation>("fog");
    FAIL() << "an unknown name must be refused";
  }
  catch (const siftvs::Exception &e) {
    EXPECT_NE(std::string(e.what()).find("static-noise"), std::string::npos) << "it names the accepted ones";
  }
  cv::Mat out;
  EXPECT_THROW(perturbTexture(cv::Mat(), TexturePerturbation::Vitvs, 1, out), siftvs::Exception);
  EXPECT_THROW(perturbTexture(cv::Mat(8, 8, CV_16UC1), TexturePerturbation::Vitvs, 1, out), siftvs::Exception);
  siftvs::experiments::TexturePerturbationRanges bad;
  bad.eraseMaxArea = 1.5;
  EXPECT_THROW(perturbTexture(grey(8, 8, 1), TexturePerturbation::Vitvs, 1, out, bad), siftvs::Exception);
  EXPECT_TRUE(out.empty()) << "nothing written before the refusal";
}

} // namespace
