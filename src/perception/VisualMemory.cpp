#include <siftvs/perception/VisualMemory.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <utility>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <visp3/core/vpImageConvert.h>

#include <siftvs/Exception.h>
#include <siftvs/perception/SiftMatcher.h>

#include "ImageInput.h"
#include "Reference.h"
#include "SiftMatcherInternals.h"

namespace siftvs::perception
{
namespace
{

constexpr const char *kJsonFile = "memory.json";
constexpr const char *kFormat = "siftvs-visual-memory";
constexpr int kVersion = 1;

// an error of one kind with "VisualMemory: " in front
[[noreturn]] void fail(Exception::Code code, const std::string &what)
{
  throw Exception(code, "VisualMemory: " + what);
}


// view_000.png, view_001.png, ...
std::string imageName(std::size_t i)
{
  char name[32];
  std::snprintf(name, sizeof name, "view_%03zu.png", i);
  return name;
}


// the views build() accepts: one size, Z* > 0
void requireViews(const std::vector<KeyView> &views, std::size_t goal)
{
  if (views.empty()) {
    fail(Exception::Code::InvalidArgument, "no key view");
  }
  if (goal >= views.size()) {
    fail(Exception::Code::InvalidArgument,
         "goal view " + std::to_string(goal) + " out of range (" + std::to_string(views.size()) + " views)");
  }
  for (std::size_t i = 0; i < views.size(); ++i) {
    const KeyView &v = views[i];
    if (v.image.getSize() == 0) {
      fail(Exception::Code::InvalidArgument, "view " + std::to_string(i) + " has an empty image");
    }
    if (v.image.getWidth() != views[0].image.getWidth() || v.image.getHeight() != views[0].image.getHeight()) {
      fail(Exception::Code::InvalidArgument, "view " + std::to_string(i) + " is not the size of view 0");
    }
    if (!(std::isfinite(v.desiredDepth) && v.desiredDepth > 0.0)) {
      fail(Exception::Code::InvalidArgument, "view " + std::to_string(i) + ": Z* must be positive and finite");
    }
    for (std::size_t j = 0; j < i && !v.label.empty(); ++j) {
      if (views[j].label == v.label) {
        fail(Exception::Code::InvalidArgument,
             "views " + std::to_string(j) + " and " + std::to_string(i) + " are both labelled '" + v.label + "'");
      }
    }
  }
}


// the settings of the pair matches: full matching only (each pair is matched once)
MatchOptions linkOptions(MatchOptions match)
{
  match.tracking.enabled = false;
  return match;
}


// a whole number in [0, max] (JSON's unsigned or non-negative integer), or IoError naming the field:
// nlohmann's get<unsigned> of a float or a negative number would be a bare cast
std::size_t wholeNumber(const nlohmann::json &v, const char *field, const std::string &where, std::size_t max)
{
  const bool whole = v.is_number_unsigned() || (v.is_number_integer() && v.get<long long>() >= 0);
  if (!whole || v.get<unsigned long long>() > max) {
    fail(Exception::Code::IoError,
         where + ": " + field + " must be a whole number in [0, " + std::to_string(max) + "]");
  }
  return static_cast<std::size_t>(v.get<unsigned long long>());
}


// a finite number, or IoError naming the field
double finiteNumber(const nlohmann::json &v, const char *field, const std::string &where)
{
  if (!v.is_number() || !std::isfinite(v.get<double>())) {
    fail(Exception::Code::IoError, where + ": " + field + " must be a finite number");
  }
  return v.get<double>();
}


// a finite number above zero (a focal length in pixels), or IoError naming the field; ViSP's camera
// parameters would otherwise throw a vpException of their own on a zero one
double positiveNumber(const nlohmann::json &v, const char *field, const std::string &where)
{
  const double x = finiteNumber(v, field, where);
  if (!(x > 0.0)) {
    fail(Exception::Code::IoError, where + ": " + field + " must be above zero");
  }
  return x;
}


// a 4x4 pose as 16 numbers, row-major
nlohmann::json poseJson(const vpHomogeneousMatrix &M)
{
  nlohmann::json a = nlohmann::json::array();
  for (unsigned int r = 0; r < 4; ++r) {
    for (unsigned int c = 0; c < 4; ++c) {
      a.push_back(M[r][c]);
    }
  }
  return a;
}


// 16 numbers, row-major, as a pose (its rotation re-orthonormalized by ViSP)
vpHomogeneousMatrix poseFrom(const nlohmann::json &a, const std::string &where)
{
  if (!a.is_array() || a.size() != 16) {
    fail(Exception::Code::IoError, where + ": a pose is 16 numbers");
  }
  vpHomogeneousMatrix M;
  for (unsigned int r = 0; r < 3; ++r) {
    for (unsigned int c = 0; c < 4; ++c) {
      M[r][c] = finiteNumber(a.at(4 * r + c), "wMc", where);
    }
  }
  return M;
}


// the JSON of memory.json, or IoError naming the file
nlohmann::json readJson(const std::filesystem::path &path)
{
  std::ifstream in(path);
  if (!in) {
    fail(Exception::Code::IoError, "cannot read " + path.string());
  }
  try {
    return nlohmann::json::parse(in);
  }
  catch (const nlohmann::json::exception &e) {
    fail(Exception::Code::IoError, path.string() + ": " + e.what());
  }
}


// one grey image of a view, or IoError naming it
vpImage<unsigned char> readImage(const std::filesystem::path &path)
{
  const cv::Mat gray = cv::imread(path.string(), cv::IMREAD_GRAYSCALE);
  if (gray.empty()) {
    fail(Exception::Code::IoError, "cannot read the image " + path.string());
  }
  vpImage<unsigned char> I;
  vpImageConvert::convert(gray, I);
  return I;
}


// the depth ratio of one link: the median of desired / current scale of its correspondences
double medianScaleRatio(const Correspondences &c)
{
  std::vector<double> ratios;
  ratios.reserve(c.size());
  for (const Correspondence &k : c) {
    if (k.current.scale > 0.0 && k.desired.scale > 0.0) {
      ratios.push_back(k.desired.scale / k.current.scale);
    }
  }
  if (ratios.empty()) {
    return std::numeric_limits<double>::quiet_NaN();
  }
  std::nth_element(ratios.begin(), ratios.begin() + static_cast<long>(ratios.size() / 2), ratios.end());
  return ratios[ratios.size() / 2];
}

} // namespace


// references first (a view with too few keypoints fails before any pair is matched), then every pair
std::shared_ptr<const VisualMemory> VisualMemory::build(std::vector<KeyView> views, std::size_t goal,
                                                        const vpCameraParameters &cam, const SiftOptions &sift,
                                                        const MatchOptions &match)
{
  requireViews(views, goal);
  const MatchOptions pairOptions = linkOptions(match);
  std::shared_ptr<VisualMemory> memory(new VisualMemory());
  memory->m_goal = goal;
  memory->m_cam = cam;
  memory->m_sift = sift;
  memory->m_graph = control::ViewGraph(views.size());
  std::vector<SiftMatcher> matchers;
  matchers.reserve(views.size());
  for (std::size_t i = 0; i < views.size(); ++i) {
    SiftMatcher matcher(cam, sift, pairOptions);
    try {
      matcher.setReference(views[i].image);
    }
    catch (const Exception &e) {
      fail(e.code(), "view " + std::to_string(i) + ": " + e.getStringMessage());
    }
    memory->m_references.push_back(matcher.reference());
    matchers.push_back(std::move(matcher));
  }
  Correspondences scratch;
  for (std::size_t i = 0; i < views.size(); ++i) {
    for (std::size_t j = i + 1; j < views.size(); ++j) {
      try {
        const Reference &other = *memory->m_references[j]; // view j's features, extracted once
        SiftMatcherInternals::matchExtracted(matchers[i], views[j].image,
                                             ExtractedFeatures{other.keypoints(), other.descriptors()}, scratch);
      }
      catch (const Exception &e) {
        if (e.code() == Exception::Code::TooFewCorrespondences) {
          continue; // no link
        }
        throw;
      }
      const MatchStats &s = matchers[i].lastStats();
      const std::size_t verified = scratch.size();
      const double ratio = s.mutualMatches > 0 ? std::min(1.0, double(verified) / double(s.mutualMatches)) : 0.0;
      memory->m_graph.addLink(control::ViewLink{i, j, verified, ratio});
    }
  }
  memory->m_views = std::move(views);
  return memory;
}


// the JSON, the images, then the references
std::shared_ptr<const VisualMemory> VisualMemory::load(const std::string &directory, const SiftOptions &sift)
{
  const std::filesystem::path dir(directory);
  if (!std::filesystem::is_directory(dir)) {
    fail(Exception::Code::IoError, "no directory " + directory);
  }
  const std::filesystem::path jsonPath = dir / kJsonFile;
  const nlohmann::json j = readJson(jsonPath);
  const std::string where = jsonPath.string();
  std::shared_ptr<VisualMemory> memory(new VisualMemory());
  std::vector<KeyView> views;
  unsigned int width = 0, height = 0;
  try {
    if (j.at("format").get<std::string>() != kFormat ||
        wholeNumber(j.at("version"), "version", where, 1000) != static_cast<std::size_t>(kVersion)) {
      fail(Exception::Code::IoError, where + ": not a " + kFormat + " version " + std::to_string(kVersion));
    }
    const nlohmann::json &c = j.at("camera");
    memory->m_cam.initPersProjWithoutDistortion(
        positiveNumber(c.at("px"), "px", where), positiveNumber(c.at("py"), "py", where),
        finiteNumber(c.at("u0"), "u0", where), finiteNumber(c.at("v0"), "v0", where));
    width = static_cast<unsigned int>(wholeNumber(j.at("image_size").at(0), "image_size", where, 16384));
    height = static_cast<unsigned int>(wholeNumber(j.at("image_size").at(1), "image_size", where, 16384));
    for (const nlohmann::json &v : j.at("views")) {
      KeyView view;
      view.image = readImage(dir / v.at("image").get<std::string>());
      view.desiredDepth = finiteNumber(v.at("desired_depth_m"), "desired_depth_m", where);
      if (v.contains("wMc") && !v.at("wMc").is_null()) {
        view.wMc = poseFrom(v.at("wMc"), where);
      }
      if (v.contains("plane") && !v.at("plane").is_null()) {
        const nlohmann::json &a = v.at("plane");
        view.plane = PlaneDepth{finiteNumber(a.at(0), "plane", where), finiteNumber(a.at(1), "plane", where),
                                finiteNumber(a.at(2), "plane", where)};
      }
      if (v.contains("label") && !v.at("label").is_null()) {
        view.label = v.at("label").get<std::string>();
      }
      if (view.image.getWidth() != width || view.image.getHeight() != height) {
        fail(Exception::Code::InvalidArgument, where + ": " + v.at("image").get<std::string>() + " is not " +
                                                   std::to_string(width) + "x" + std::to_string(height));
      }
      views.push_back(std::move(view));
    }
    memory->m_goal = wholeNumber(j.at("goal"), "goal", where, 1000000);
    requireViews(views, memory->m_goal);
    memory->m_graph = control::ViewGraph(views.size());
    for (const nlohmann::json &l : j.at("links")) {
      memory->m_graph.addLink(control::ViewLink{
          wholeNumber(l.at("a"), "a", where, 1000000), wholeNumber(l.at("b"), "b", where, 1000000),
          wholeNumber(l.at("matches"), "matches", where, 1000000000), l.at("inlier_ratio").get<double>()});
    }
  }
  catch (const nlohmann::json::exception &e) {
    fail(Exception::Code::IoError, where + ": " + e.what());
  }
  memory->m_sift = sift;
  for (std::size_t i = 0; i < views.size(); ++i) {
    memory->m_references.push_back(Reference::create(views[i].image, memory->m_cam, sift));
  }
  memory->m_views = std::move(views);
  return memory;
}


// images first, memory.json last (a reader never sees a JSON without its images)
void VisualMemory::save(const std::string &directory) const
{
  const std::filesystem::path dir(directory);
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) {
    fail(Exception::Code::IoError, "cannot create " + directory + ": " + ec.message());
  }
  nlohmann::json views = nlohmann::json::array();
  for (std::size_t i = 0; i < m_views.size(); ++i) {
    const KeyView &v = m_views[i];
    const cv::Mat gray = grayView(v.image);
    const std::filesystem::path path = dir / imageName(i);
    bool written = false;
    try {
      written = cv::imwrite(path.string(), gray);
    }
    catch (const cv::Exception &) {
      written = false;
    }
    if (!written) {
      fail(Exception::Code::IoError, "cannot write " + path.string());
    }
    views.push_back(
        {{"image", imageName(i)},
         {"desired_depth_m", v.desiredDepth},
         {"wMc", v.wMc ? poseJson(*v.wMc) : nlohmann::json(nullptr)},
         {"plane", v.plane ? nlohmann::json::array({v.plane->A, v.plane->B, v.plane->C}) : nlohmann::json(nullptr)},
         {"label", v.label.empty() ? nlohmann::json(nullptr) : nlohmann::json(v.label)}});
  }
  nlohmann::json links = nlohmann::json::array();
  for (const control::ViewLink &l : m_graph.links()) {
    links.push_back({{"a", l.a}, {"b", l.b}, {"matches", l.matches}, {"inlier_ratio", l.inlierRatio}});
  }
  const nlohmann::json j = {
      {"format", kFormat},
      {"version", kVersion},
      {"camera", {{"px", m_cam.get_px()}, {"py", m_cam.get_py()}, {"u0", m_cam.get_u0()}, {"v0", m_cam.get_v0()}}},
      {"image_size", {m_views[0].image.getWidth(), m_views[0].image.getHeight()}},
      {"goal", m_goal},
      {"views", views},
      {"links", links}};
  const std::filesystem::path jsonPath = dir / kJsonFile;
  std::ofstream out(jsonPath);
  out << j.dump(2) << '\n';
  if (!out) {
    fail(Exception::Code::IoError, "cannot write " + jsonPath.string());
  }
}


// checked access
const KeyView &VisualMemory::view(std::size_t i) const
{
  if (i >= m_views.size()) {
    fail(Exception::Code::InvalidArgument, "view " + std::to_string(i) + " out of range");
  }
  return m_views[i];
}

const std::shared_ptr<const Reference> &VisualMemory::reference(std::size_t i) const
{
  if (i >= m_references.size()) {
    fail(Exception::Code::InvalidArgument, "view " + std::to_string(i) + " out of range");
  }
  return m_references[i];
}


// Dijkstra from the goal over the links' costs, multiplying the scale ratios along the way
std::vector<double> VisualMemory::scaleDepths(const MatchOptions &match) const
{
  const std::size_t n = m_views.size();
  std::vector<double> depth(n, std::numeric_limits<double>::quiet_NaN());
  std::vector<double> cost(n, std::numeric_limits<double>::infinity());
  std::vector<bool> done(n, false);
  depth[m_goal] = m_views[m_goal].desiredDepth;
  cost[m_goal] = 0.0;
  const control::RouteCost routeCost;
  const MatchOptions pairOptions = linkOptions(match);
  Correspondences c;
  for (std::size_t step = 0; step < n; ++step) {
    std::size_t best = n;
    for (std::size_t i = 0; i < n; ++i) {
      if (!done[i] && std::isfinite(cost[i]) && (best == n || cost[i] < cost[best])) {
        best = i;
      }
    }
    if (best == n) {
      break;
    }
    done[best] = true;
    for (const std::size_t index : m_graph.linksOf(best)) {
      const control::ViewLink &l = m_graph.links()[index];
      const std::size_t next = control::ViewGraph::otherEnd(l, best);
      const double d = cost[best] + control::linkCost(l.matches, l.inlierRatio, 1, routeCost);
      if (done[next] || !(d < cost[next])) {
        continue;
      }
      // the reference is view `best`, the current image view `next`: desired scale / current scale = Z_next / Z_best
      SiftMatcher matcher(m_references[best], pairOptions);
      try {
        matcher.match(m_views[next].image, c);
      }
      catch (const Exception &e) {
        if (e.code() == Exception::Code::TooFewCorrespondences) {
          continue;
        }
        throw;
      }
      cost[next] = d;
      depth[next] = depth[best] * medianScaleRatio(c);
    }
  }
  return depth;
}


// the first (the only) view with that label
std::size_t VisualMemory::viewLabelled(const std::string &label) const
{
  if (label.empty()) {
    fail(Exception::Code::InvalidArgument, "viewLabelled: an empty label names no view");
  }
  for (std::size_t i = 0; i < m_views.size(); ++i) {
    if (m_views[i].label == label) {
      return i;
    }
  }
  const std::vector<std::string> known = labels();
  std::string list;
  for (const std::string &l : known) {
    list += (list.empty() ? "" : ", ") + l;
  }
  fail(Exception::Code::InvalidArgument,
       "no key view is labelled '" + label + "' (" +
           (known.empty() ? std::string("the memory has no labels") : "the labels are: " + list) + ")");
}


// in view order
std::vector<std::string> VisualMemory::labels() const
{
  std::vector<std::string> out;
  for (const KeyView &v : m_views) {
    if (!v.label.empty()) {
      out.push_back(v.label);
    }
  }
  return out;
}


// a copy with another goal: the references shared (they do not depend on the goal), the views and graph copied
std::shared_ptr<const VisualMemory> VisualMemory::withGoal(std::size_t goal) const
{
  if (goal >= m_views.size()) {
    fail(Exception::Code::InvalidArgument,
         "withGoal: view " + std::to_string(goal) + " out of range (" + std::to_string(m_views.size()) + " views)");
  }
  std::shared_ptr<VisualMemory> memory(new VisualMemory(*this));
  memory->m_goal = goal;
  return memory;
}


// a copy with new depths (references shared: they do not depend on Z*)
std::shared_ptr<const VisualMemory> VisualMemory::withDesiredDepths(const std::vector<double> &depths) const
{
  if (depths.size() != m_views.size()) {
    fail(Exception::Code::InvalidArgument, "withDesiredDepths: " + std::to_string(depths.size()) + " depths for " +
                                               std::to_string(m_views.size()) + " views");
  }
  std::shared_ptr<VisualMemory> memory(new VisualMemory(*this));
  for (std::size_t i = 0; i < depths.size(); ++i) {
    memory->m_views[i].desiredDepth = depths[i];
  }
  requireViews(memory->m_views, m_goal);
  return memory;
}


// the goal's plane z = Z*_g in the key view's frame
PlaneDepth desiredPlaneFromPoses(const vpHomogeneousMatrix &wMgoal, double goalDepth, const vpHomogeneousMatrix &wMview)
{
  const vpHomogeneousMatrix gMk = wMgoal.inverse() * wMview;
  const double d = goalDepth - gMk[2][3];
  const PlaneDepth plane{gMk[2][0] / d, gMk[2][1] / d, gMk[2][2] / d}; // n_k = R^T e_z: the third row of R
  if (!(std::isfinite(plane.C) && plane.C > 0.0 && d > 0.0)) {
    throw Exception(Exception::Code::InvalidValue,
                    "desiredPlaneFromPoses: the key view's optical axis does not meet the goal's plane in front of it");
  }
  return plane;
}

} // namespace siftvs::perception
