// IdealObserver: exact keypoints lined up with the simulated scene. At the reference pose every
// current keypoint is its desired one; after a move the current ones follow the camera (a
// translation along the optical axis away from the target shrinks the spread about the centre);
// points outside the image are cut; the wrong matches of the perturbations reach them, drawn again
// alike after reseed.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include <siftvs/Exception.h>
#include <siftvs/experiments/IdealObserver.h>
#include <siftvs/experiments/SimulatedServo.h>

namespace siftvs::experiments
{
namespace
{

constexpr double kExact = 1e-9; // normalized units: the same projection twice

// the free-camera scene at 320x240 with \p p
SimulatedServoSpec freeScene(const Perturbations &p = {})
{
  SimulatedServoSpec spec;
  spec.scene = sim::SceneSpec{"free", "", "", sim::RenderOptions{320, 240, false, 2000}};
  spec.perturbations = p;
  return spec;
}

// mean distance of the current keypoints from their mean
double spread(const Correspondences &c)
{
  double mx = 0.0, my = 0.0;
  for (const Correspondence &k : c) {
    mx += k.current.x;
    my += k.current.y;
  }
  mx /= static_cast<double>(c.size());
  my /= static_cast<double>(c.size());
  double s = 0.0;
  for (const Correspondence &k : c) {
    s += std::hypot(k.current.x - mx, k.current.y - my);
  }
  return s / static_cast<double>(c.size());
}

TEST(IdealObserver, AtTheReferencePoseEveryKeypointIsItsDesiredOne)
{
  SimulatedServo servo(freeScene());
  IdealObserver observer(servo, 200, 3);
  Correspondences c;
  observer.observe(c);
  ASSERT_GE(c.size(), 8u);
  for (const Correspondence &k : c) {
    EXPECT_NEAR(k.current.x, k.desired.x, kExact);
    EXPECT_NEAR(k.current.y, k.desired.y, kExact);
    EXPECT_NEAR(k.current.scale, k.desired.scale, kExact);
    EXPECT_LE(std::abs(k.current.x), 160.0 / servo.scene().cameraParameters().get_px() + kExact); // in view
  }
}

TEST(IdealObserver, TheCurrentKeypointsFollowTheSimulatedCamera)
{
  SimulatedServo servo(freeScene());
  IdealObserver observer(servo, 200, 3);
  Correspondences atReference, backedAway;
  observer.observe(atReference);
  ASSERT_TRUE(servo.moveToStart(sim::Displacement{0, 0, -50, 0, 0, 0})); // 5 cm further from the target
  observer.observe(backedAway);
  ASSERT_GE(backedAway.size(), 8u);
  EXPECT_LT(spread(backedAway), 0.95 * spread(atReference));
}

TEST(IdealObserver, TheWrongMatchesReachTheKeypointsAndReseedRepeatsThem)
{
  Perturbations p;
  p.wrongMatches = 0.3;
  SimulatedServo servo(freeScene(p));
  IdealObserver observer(servo, 200, 3);
  const auto wrongOnes = [&observer](unsigned int seed) {
    observer.reseed(seed);
    Correspondences c;
    observer.observe(c);
    std::vector<std::size_t> wrong;
    for (std::size_t i = 0; i < c.size(); ++i) {
      if (std::abs(c[i].current.x - c[i].desired.x) + std::abs(c[i].current.y - c[i].desired.y) > kExact) {
        wrong.push_back(i);
      }
    }
    return wrong;
  };
  const std::vector<std::size_t> first = wrongOnes(5);
  EXPECT_GT(first.size(), 10u); // about 30 % of those in view, at the reference pose
  EXPECT_EQ(wrongOnes(5), first);
}

TEST(IdealObserver, NoKeypointIsAClearError)
{
  SimulatedServo servo(freeScene());
  EXPECT_THROW(IdealObserver(servo, 0, 3), Exception);
}

} // namespace
} // namespace siftvs::experiments
