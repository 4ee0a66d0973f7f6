// VisualMemory and MemoryObserver on synthetic views of one textured plane: the graph links the
// views that overlap and not the others, survives save and load unchanged, refuses what it cannot
// use with a message naming it; depths follow the teach poses and the SIFT scales; the observer
// places an image among the views through one index and matches it against any of them.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include <siftvs/Exception.h>
#include <siftvs/perception/MemoryObserver.h>
#include <siftvs/perception/VisualMemory.h>

#include "SyntheticImages.h"
#include "ViewLocalizer.h"

namespace siftvs::perception
{
namespace
{

const cv::Size kSize(320, 240);

// a ViSP copy of a grey image
vpImage<unsigned char> toVisp(const cv::Mat &gray)
{
  vpImage<unsigned char> I(static_cast<unsigned int>(gray.rows), static_cast<unsigned int>(gray.cols));
  for (int r = 0; r < gray.rows; ++r) {
    std::copy_n(gray.ptr<unsigned char>(r), gray.cols, I[static_cast<unsigned int>(r)]);
  }
  return I;
}


// pixel for pixel (vpImage's operator== is not const in ViSP 3.5)
bool sameImage(const vpImage<unsigned char> &a, const vpImage<unsigned char> &b)
{
  return a.getWidth() == b.getWidth() && a.getHeight() == b.getHeight() &&
         std::equal(a.bitmap, a.bitmap + a.getSize(), b.bitmap);
}


// a key view of an image, Z* = depth
KeyView keyView(const cv::Mat &gray, double depth = 0.5)
{
  KeyView v;
  v.image = toVisp(gray);
  v.desiredDepth = depth;
  return v;
}


// views 0, 1, 2 of one plane, the content shifted by +140, 0 and -140 px (0 and 2 overlap by 40 px
// only), and view 3 of another texture; the goal is view 2
struct Strip
{
  test::WarpedSequence seq =
      test::makeSequence(kSize, {test::translation(140, 0), test::translation(0, 0), test::translation(-140, 0)}, 11);
  cv::Mat other = test::makeSequence(kSize, {test::translation(0, 0)}, 99).frames[0];
  vpCameraParameters cam = test::cameraFor(kSize);

  std::vector<KeyView> views() const
  {
    return {keyView(seq.frames[0]), keyView(seq.frames[1]), keyView(seq.frames[2]), keyView(other)};
  }
};


// the link between two views, or nullptr
const control::ViewLink *linkBetween(const control::ViewGraph &g, std::size_t a, std::size_t b)
{
  for (const control::ViewLink &l : g.links()) {
    if ((l.a == a && l.b == b) || (l.a == b && l.b == a)) {
      return &l;
    }
  }
  return nullptr;
}


// a fresh directory under the test's temporary directory
std::filesystem::path freshDirectory(const std::string &name)
{
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("siftvs_memory_" + name);
  std::filesystem::remove_all(dir);
  return dir;
}


TEST(VisualMemory, LinksTheViewsThatOverlap)
{
  const Strip s;
  const auto memory = VisualMemory::build(s.views(), 2, s.cam);
  ASSERT_EQ(memory->size(), 4u);
  EXPECT_EQ(memory->goal(), 2u);
  const control::ViewGraph &g = memory->graph();
  const control::ViewLink *l01 = linkBetween(g, 0, 1);
  const control::ViewLink *l12 = linkBetween(g, 1, 2);
  ASSERT_NE(l01, nullptr);
  ASSERT_NE(l12, nullptr);
  EXPECT_GE(l01->matches, 60u);
  EXPECT_GE(l12->matches, 60u);
  EXPECT_GT(l01->inlierRatio, 0.5);
  // the other texture matches nothing; views 0 and 2 (40 px in common) at most weakly
  EXPECT_EQ(linkBetween(g, 0, 3), nullptr);
  EXPECT_EQ(linkBetween(g, 1, 3), nullptr);
  EXPECT_EQ(linkBetween(g, 2, 3), nullptr);
  const control::ViewLink *l02 = linkBetween(g, 0, 2);
  EXPECT_TRUE(l02 == nullptr || l02->matches < l01->matches / 3);
  // the route from view 0 goes through view 1
  const control::Route r = control::planRoute(g, {{0, 200, 0.9}}, memory->goal());
  EXPECT_EQ(r.views, (std::vector<std::size_t>{0, 1, 2}));
}


TEST(VisualMemory, SavesAndLoadsUnchanged)
{
  const Strip s;
  std::vector<KeyView> views = s.views();
  vpHomogeneousMatrix pose(0.1, -0.2, 0.3, 0.01, 0.02, -0.03);
  views[1].wMc = pose;
  views[1].plane = PlaneDepth{0.5, -0.25, 1.0 / 0.7};
  views[1].desiredDepth = 0.7;
  const auto memory = VisualMemory::build(views, 2, s.cam);
  const std::filesystem::path dir = freshDirectory("roundtrip");
  memory->save(dir.string());
  EXPECT_TRUE(std::filesystem::exists(dir / "memory.json"));
  EXPECT_TRUE(std::filesystem::exists(dir / "view_003.png"));
  const auto loaded = VisualMemory::load(dir.string());
  ASSERT_EQ(loaded->size(), memory->size());
  EXPECT_EQ(loaded->goal(), 2u);
  EXPECT_DOUBLE_EQ(loaded->camera().get_px(), s.cam.get_px());
  EXPECT_DOUBLE_EQ(loaded->camera().get_v0(), s.cam.get_v0());
  for (std::size_t i = 0; i < memory->size(); ++i) {
    EXPECT_TRUE(sameImage(loaded->view(i).image, memory->view(i).image)) << i; // PNG is lossless
    EXPECT_DOUBLE_EQ(loaded->view(i).desiredDepth, memory->view(i).desiredDepth);
    EXPECT_EQ(loaded->view(i).wMc.has_value(), i == 1);
    EXPECT_EQ(loaded->view(i).plane.has_value(), i == 1);
    EXPECT_EQ(loaded->reference(i)->size(), memory->reference(i)->size()); // SIFT is deterministic
  }
  for (unsigned int r = 0; r < 4; ++r) {
    for (unsigned int c = 0; c < 4; ++c) {
      EXPECT_NEAR((*loaded->view(1).wMc)[r][c], pose[r][c], 1e-12);
    }
  }
  EXPECT_DOUBLE_EQ(loaded->view(1).plane->A, 0.5);
  EXPECT_DOUBLE_EQ(loaded->view(1).plane->B, -0.25);
  EXPECT_DOUBLE_EQ(loaded->view(1).plane->C, 1.0 / 0.7);
  ASSERT_EQ(loaded->graph().links().size(), memory->graph().links().size());
  for (std::size_t k = 0; k < memory->graph().links().size(); ++k) {
    const control::ViewLink &a = memory->graph().links()[k];
    const control::ViewLink &b = loaded->graph().links()[k];
    EXPECT_EQ(a.a, b.a);
    EXPECT_EQ(a.b, b.b);
    EXPECT_EQ(a.matches, b.matches);
    EXPECT_DOUBLE_EQ(a.inlierRatio, b.inlierRatio);
  }
}


// the message of what load() throws, and its code
std::pair<Exception::Code, std::string> loadError(const std::filesystem::path &dir)
{
  try {
    VisualMemory::load(dir.string());
  }
  catch (const Exception &e) {
    return {e.code(), e.getStringMessage()};
  }
  ADD_FAILURE() << "load() accepted " << dir;
  return {Exception::Code::InvalidArgument, ""};
}


// memory.json with one text replaced
void editJson(const std::filesystem::path &dir, const std::string &from, const std::string &to)
{
  std::ifstream in(dir / "memory.json");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t at = text.find(from);
  ASSERT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
  std::ofstream(dir / "memory.json") << text;
}


TEST(VisualMemory, LoadNamesWhatIsWrong)
{
  const Strip s;
  const auto memory = VisualMemory::build(s.views(), 2, s.cam);
  const std::filesystem::path dir = freshDirectory("errors");

  auto [code, message] = loadError(dir);
  EXPECT_EQ(code, Exception::Code::IoError);
  EXPECT_NE(message.find("no directory"), std::string::npos) << message;

  std::filesystem::create_directories(dir);
  std::tie(code, message) = loadError(dir);
  EXPECT_EQ(code, Exception::Code::IoError);
  EXPECT_NE(message.find("memory.json"), std::string::npos) << message;

  memory->save(dir.string());
  std::ofstream(dir / "memory.json") << "{ not json";
  std::tie(code, message) = loadError(dir);
  EXPECT_EQ(code, Exception::Code::IoError);
  EXPECT_NE(message.find("memory.json"), std::string::npos) << message;

  memory->save(dir.string());
  std::filesystem::remove(dir / "view_001.png");
  std::tie(code, message) = loadError(dir);
  EXPECT_EQ(code, Exception::Code::IoError);
  EXPECT_NE(message.find("view_001.png"), std::string::npos) << message;

  memory->save(dir.string());
  editJson(dir, "\"version\": 1", "\"version\": 7");
  std::tie(code, message) = loadError(dir);
  EXPECT_EQ(code, Exception::Code::IoError);

  memory->save(dir.string());
  cv::imwrite((dir / "view_002.png").string(), cv::Mat(100, 100, CV_8UC1, cv::Scalar(128)));
  std::tie(code, message) = loadError(dir);
  EXPECT_EQ(code, Exception::Code::InvalidArgument);
  EXPECT_NE(message.find("view_002.png"), std::string::npos) << message;

  memory->save(dir.string());
  editJson(dir, "\"goal\": 2", "\"goal\": 9");
  std::tie(code, message) = loadError(dir);
  EXPECT_EQ(code, Exception::Code::InvalidArgument);
  EXPECT_NE(message.find("goal"), std::string::npos) << message;

  for (const char *goal : {"\"goal\": -1", "\"goal\": 2.5", "\"goal\": \"2\""}) {
    memory->save(dir.string());
    editJson(dir, "\"goal\": 2", goal);
    std::tie(code, message) = loadError(dir);
    EXPECT_EQ(code, Exception::Code::IoError) << goal;
    EXPECT_NE(message.find("goal"), std::string::npos) << message;
  }

  // a focal length of zero or below: named, not ViSP's own exception
  for (const auto &[from, to] :
       {std::pair<const char *, const char *>{"\"px\": ", "\"px\": -"}, {"\"py\": ", "\"py\": 0, \"py_was\": "}}) {
    memory->save(dir.string());
    editJson(dir, from, to);
    std::tie(code, message) = loadError(dir);
    EXPECT_EQ(code, Exception::Code::IoError) << to;
    EXPECT_NE(message.find(std::string(from).substr(1, 2)), std::string::npos) << message;
  }

  memory->save(dir.string());
  editJson(dir, "\"a\": 0", "\"a\": 12");
  std::tie(code, message) = loadError(dir);
  EXPECT_EQ(code, Exception::Code::InvalidArgument);
}


TEST(VisualMemory, BuildRefusesWhatItCannotUse)
{
  const Strip s;
  EXPECT_THROW(VisualMemory::build({}, 0, s.cam), Exception);
  EXPECT_THROW(VisualMemory::build(s.views(), 4, s.cam), Exception);
  std::vector<KeyView> views = s.views();
  views[1].desiredDepth = std::nan("");
  EXPECT_THROW(VisualMemory::build(views, 0, s.cam), Exception);
  views = s.views();
  views[2].desiredDepth = 0.0;
  EXPECT_THROW(VisualMemory::build(views, 0, s.cam), Exception);
  views = s.views();
  views[1] = keyView(cv::Mat(100, 100, CV_8UC1, cv::Scalar(9)));
  EXPECT_THROW(VisualMemory::build(views, 0, s.cam), Exception);
  views = s.views();
  views[3] = keyView(cv::Mat(kSize, CV_8UC1, cv::Scalar(128))); // blank: no keypoint
  try {
    VisualMemory::build(views, 0, s.cam);
    ADD_FAILURE() << "a blank view was accepted";
  }
  catch (const Exception &e) {
    EXPECT_EQ(e.code(), Exception::Code::TooFewCorrespondences);
    EXPECT_NE(e.getStringMessage().find("view 3"), std::string::npos) << e.getStringMessage();
  }
}


TEST(VisualMemory, SeveralGoalsByLabel)
{
  const Strip s;
  std::vector<KeyView> views = s.views();
  views[0].label = "pick";
  views[2].label = "place";
  const auto memory = VisualMemory::build(views, 2, s.cam);
  EXPECT_EQ(memory->labels(), (std::vector<std::string>{"pick", "place"}));
  EXPECT_EQ(memory->viewLabelled("pick"), 0u);
  EXPECT_EQ(memory->viewLabelled("place"), 2u);

  // another goal, the rest shared
  const auto toPick = memory->withGoal(memory->viewLabelled("pick"));
  EXPECT_EQ(toPick->goal(), 0u);
  EXPECT_EQ(memory->goal(), 2u) << "the memory itself keeps its goal";
  EXPECT_EQ(toPick->reference(1).get(), memory->reference(1).get());
  EXPECT_EQ(toPick->graph().links().size(), memory->graph().links().size());
  EXPECT_THROW(memory->withGoal(4), Exception);

  // a label no view has: the error names the ones there are
  try {
    memory->viewLabelled("mug");
    ADD_FAILURE() << "an unknown label was accepted";
  }
  catch (const Exception &e) {
    EXPECT_EQ(e.code(), Exception::Code::InvalidArgument);
    EXPECT_NE(e.getStringMessage().find("no key view is labelled 'mug' (the labels are: pick, place)"),
              std::string::npos)
        << e.getStringMessage();
  }
  EXPECT_THROW(memory->viewLabelled(""), Exception);
  const auto unlabelled = VisualMemory::build(s.views(), 0, s.cam);
  EXPECT_TRUE(unlabelled->labels().empty());
  try {
    unlabelled->viewLabelled("pick");
    ADD_FAILURE() << "a memory without labels found one";
  }
  catch (const Exception &e) {
    EXPECT_NE(e.getStringMessage().find("the memory has no labels"), std::string::npos) << e.getStringMessage();
  }

  // saved and loaded with their labels; two views of one label refused
  const std::filesystem::path dir = freshDirectory("labels");
  memory->save(dir.string());
  const auto loaded = VisualMemory::load(dir.string());
  EXPECT_EQ(loaded->labels(), memory->labels());
  EXPECT_EQ(loaded->view(1).label, "");
  views[1].label = "pick";
  EXPECT_THROW(VisualMemory::build(views, 2, s.cam), Exception);
}


TEST(DesiredPlaneFromPoses, TheGoalsPlaneInTheKeyViewsFrame)
{
  const vpHomogeneousMatrix wMgoal(0.2, 0.1, 0.0, 0.0, 0.0, 0.0);
  const double Z = 0.6;
  for (const double degrees : {0.0, 30.0, 60.0, 75.0}) {
    const double b = vpMath::rad(degrees);
    // the goal's camera orbited about its y axis around the point Z ahead: looks at that point from Z
    const vpHomogeneousMatrix gMk(-Z * std::sin(b), 0.0, Z - Z * std::cos(b), 0.0, b, 0.0);
    const PlaneDepth plane = desiredPlaneFromPoses(wMgoal, Z, wMgoal * gMk);
    EXPECT_NEAR(1.0 / plane.C, Z, 1e-12) << degrees;
    // the plane's distance: Z cos(orbit), its normal's tilt from the axis the orbit
    const double norm = std::sqrt(plane.A * plane.A + plane.B * plane.B + plane.C * plane.C);
    EXPECT_NEAR(1.0 / norm, Z * std::cos(b), 1e-12) << degrees;
    EXPECT_NEAR(plane.C / norm, std::cos(b), 1e-12) << degrees;
  }
  // moved 0.1 m back along its own axis: 0.1 m deeper
  EXPECT_NEAR(1.0 / desiredPlaneFromPoses(wMgoal, Z, wMgoal * vpHomogeneousMatrix(0, 0, -0.1, 0, 0, 0)).C, 0.7, 1e-12);
  // turned away from the plane
  EXPECT_THROW(desiredPlaneFromPoses(wMgoal, Z, wMgoal * vpHomogeneousMatrix(0, 0, 0, 0, vpMath::rad(100.0), 0)),
               Exception);
}


TEST(VisualMemory, ScaleDepthsFollowTheZoom)
{
  // the goal (view 0), then the plane seen 1.5 and 2.2 times closer: depths Z*/1.5 and Z*/2.2
  const test::WarpedSequence seq = test::makeSequence(
      kSize,
      {test::rotationZoom(kSize, 0.0, 1.0), test::rotationZoom(kSize, 10.0, 1.5), test::rotationZoom(kSize, 0.0, 2.2)},
      5);
  const vpCameraParameters cam = test::cameraFor(kSize);
  const auto memory = VisualMemory::build(
      {keyView(seq.frames[0], 0.6), keyView(seq.frames[1], 1.0), keyView(seq.frames[2], 1.0)}, 0, cam);
  const std::vector<double> z = memory->scaleDepths();
  ASSERT_EQ(z.size(), 3u);
  EXPECT_DOUBLE_EQ(z[0], 0.6);
  EXPECT_NEAR(z[1], 0.6 / 1.5, 0.6 / 1.5 * 0.05);
  EXPECT_NEAR(z[2], 0.6 / 2.2, 0.6 / 2.2 * 0.05);
}


TEST(ViewLocalizer, VotesForTheViewsAnImageShows)
{
  const Strip s;
  const auto memory = VisualMemory::build(s.views(), 2, s.cam);
  ViewLocalizer localizer({memory->reference(0), memory->reference(1), memory->reference(2), memory->reference(3)});
  EXPECT_EQ(localizer.size(), static_cast<int>(memory->reference(0)->size() + memory->reference(1)->size() +
                                               memory->reference(2)->size() + memory->reference(3)->size()));
  std::vector<std::size_t> votes;
  localizer.vote(memory->reference(3)->descriptors(), LocalizeOptions(), votes);
  ASSERT_EQ(votes.size(), 4u);
  EXPECT_EQ(ViewLocalizer::best(votes, 1), (std::vector<std::size_t>{3}));
  EXPECT_GT(votes[3], 10 * (votes[0] + votes[1] + votes[2]) / 3);
  EXPECT_EQ(ViewLocalizer::best({0, 5, 5, 2}, 2), (std::vector<std::size_t>{1, 2}));
  EXPECT_EQ(ViewLocalizer::best({0, 0, 3}, 3), (std::vector<std::size_t>{2}));
}


TEST(MemoryObserver, PlacesAnImageAndMatchesItAgainstAnyView)
{
  const Strip s;
  const auto memory = VisualMemory::build(s.views(), 2, s.cam);
  // the camera sees view 0's part of the plane, a little rotated
  const test::WarpedSequence seen =
      test::makeSequence(kSize, {test::translation(140, 0) * test::rotationZoom(kSize, 5, 1.05)}, 11);
  const vpImage<unsigned char> frame = toVisp(seen.frames[0]);
  int grabs = 0;
  MemoryObserver views(memory, [&](vpImage<unsigned char> &I) {
    ++grabs;
    I = frame;
  });
  EXPECT_EQ(views.viewCount(), 4u);
  EXPECT_EQ(views.goal(), 2u);
  Correspondences c;
  EXPECT_THROW(views.observe(0, c), Exception); // nothing captured yet
  views.capture();
  EXPECT_EQ(grabs, 1);
  const std::vector<control::ViewCandidate> candidates = views.localize();
  ASSERT_FALSE(candidates.empty());
  EXPECT_EQ(candidates.front().view, 0u);
  EXPECT_GE(candidates.front().matches, 60u);
  for (const control::ViewCandidate &k : candidates) {
    EXPECT_NE(k.view, 3u); // the other texture never verifies
  }
  views.observe(0, c);
  EXPECT_GE(c.size(), 60u);
  EXPECT_EQ(views.lastStats().inliers, c.size());
  views.observe(1, c); // the half of view 1 it shows
  EXPECT_GE(c.size(), 20u);
  EXPECT_THROW(views.observe(3, c), Exception);
  EXPECT_THROW(views.observe(4, c), Exception);
}


// as one reference is: after the first image (localized, matched against its shared extraction) the camera's
// next images are followed against the view they are matched with, without SIFT detection
TEST(MemoryObserver, FollowsAViewAfterTheFirstImage)
{
  const Strip s;
  const auto memory = VisualMemory::build(s.views(), 2, s.cam);
  std::vector<cv::Matx33d> warps;
  for (int k = 0; k < 4; ++k) {
    warps.push_back(test::translation(-2.0 * k, 1.0 * k) * test::rotationZoom(kSize, 0.5 * k, 1.0 + 0.005 * k));
  }
  const test::WarpedSequence seen = test::makeSequence(kSize, warps, 11); // view 1's part of the plane
  int frame = 0;
  MemoryObserver views(memory, [&](vpImage<unsigned char> &I) { I = toVisp(seen.frames[std::size_t(frame++)]); });
  Correspondences c;
  views.capture();
  ASSERT_FALSE(views.localize().empty());
  views.observe(1, c);
  EXPECT_STRNE(views.lastStats().path, "followed"); // the first image: detected once, matched against its features
  for (int k = 1; k < 4; ++k) {
    views.capture();
    views.observe(1, c);
    EXPECT_STREQ(views.lastStats().path, "followed") << "frame " << k;
    EXPECT_GE(c.size(), 60u);
  }
  views.reset(); // a new run: nothing to follow from
  frame = 0;
  views.capture();
  views.observe(1, c);
  EXPECT_STRNE(views.lastStats().path, "followed");
}


TEST(MemoryObserver, RefusesAnImageOfAnotherSize)
{
  const Strip s;
  const auto memory = VisualMemory::build(s.views(), 2, s.cam);
  MemoryObserver views(memory, [](vpImage<unsigned char> &I) { I.resize(10, 10, 0); });
  EXPECT_THROW(views.capture(), Exception);
  Correspondences c;
  EXPECT_THROW(views.observe(0, c), Exception);
  EXPECT_THROW(MemoryObserver(nullptr, [](vpImage<unsigned char> &) {}), Exception);
  EXPECT_THROW(MemoryObserver(memory, nullptr), Exception);
  LocalizeOptions bad;
  bad.candidates = 0;
  EXPECT_THROW(MemoryObserver(
                   memory, [](vpImage<unsigned char> &) {}, MatchOptions(), bad),
               Exception);
}

} // namespace
} // namespace siftvs::perception
