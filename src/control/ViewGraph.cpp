#include <siftvs/control/ViewGraph.h>

#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <string>
#include <utility>

#include <siftvs/Exception.h>

namespace siftvs::control
{
namespace
{

// InvalidArgument with "ViewGraph: " or "planRoute: " in front
[[noreturn]] void invalid(const char *where, const std::string &what)
{
  throw Exception(Exception::Code::InvalidArgument, std::string(where) + ": " + what);
}


// a view index in range, or the error naming it
void requireView(const char *where, const char *what, std::size_t view, std::size_t count)
{
  if (view >= count) {
    invalid(where,
            std::string(what) + " " + std::to_string(view) + " out of range (" + std::to_string(count) + " key views)");
  }
}


// the weights a planner can add up: finite and non-negative
void requireCost(const RouteCost &cost)
{
  if (!(std::isfinite(cost.overlapWeight) && cost.overlapWeight >= 0.0)) {
    invalid("planRoute", "the overlap weight must be finite and >= 0");
  }
  if (!(cost.minInlierRatio >= 0.0 && cost.minInlierRatio <= 1.0)) {
    invalid("planRoute", "the least inlier ratio must be in [0, 1]");
  }
  if (cost.referenceMatches == 0) {
    invalid("planRoute", "the reference matches must be > 0");
  }
  if (cost.fallbackMinMatches == 0 || cost.fallbackMinMatches > cost.minMatches) {
    invalid("planRoute", "the fallback's least matches must be in [1, minMatches]");
  }
}

} // namespace


// no links yet
ViewGraph::ViewGraph(std::size_t viewCount) : m_viewCount(viewCount), m_adjacency(viewCount) {}


// checked, then added or put in place of the same pair's
void ViewGraph::addLink(const ViewLink &link)
{
  requireView("ViewGraph", "view", link.a, m_viewCount);
  requireView("ViewGraph", "view", link.b, m_viewCount);
  if (link.a == link.b) {
    invalid("ViewGraph", "a link joins two different views (both " + std::to_string(link.a) + ")");
  }
  if (!(link.inlierRatio >= 0.0 && link.inlierRatio <= 1.0)) {
    invalid("ViewGraph", "the inlier ratio of a link must be in [0, 1]");
  }
  for (const std::size_t index : m_adjacency[link.a]) {
    if (otherEnd(m_links[index], link.a) == link.b) {
      m_links[index] = link;
      return;
    }
  }
  m_adjacency[link.a].push_back(m_links.size());
  m_adjacency[link.b].push_back(m_links.size());
  m_links.push_back(link);
}


// the adjacency list of one view
const std::vector<std::size_t> &ViewGraph::linksOf(std::size_t view) const
{
  requireView("ViewGraph", "view", view, m_viewCount);
  return m_adjacency[view];
}


// one hop plus the overlap penalty, or infinity
double linkCost(std::size_t matches, double inlierRatio, std::size_t minMatches, const RouteCost &cost)
{
  if (matches == 0 || matches < minMatches || !(inlierRatio >= cost.minInlierRatio)) {
    return std::numeric_limits<double>::infinity();
  }
  return 1.0 + cost.overlapWeight * static_cast<double>(cost.referenceMatches) / static_cast<double>(matches);
}


// Dijkstra from a virtual node (the current image) linked to the candidates, over links of linkMinMatches
Route cheapestRoute(const ViewGraph &graph, const std::vector<ViewCandidate> &candidates, std::size_t goal,
                    const RouteCost &cost, std::size_t linkMinMatches)
{
  const std::size_t n = graph.viewCount();
  constexpr double kInf = std::numeric_limits<double>::infinity();
  constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();
  std::vector<double> distance(n, kInf);
  std::vector<std::size_t> previous(n, kNone); // kNone: reached from the current image (or not at all)
  using Entry = std::pair<double, std::size_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue;
  for (const ViewCandidate &c : candidates) {
    const double d = linkCost(c.matches, c.inlierRatio, cost.minStartMatches, cost);
    if (d < distance[c.view]) {
      distance[c.view] = d;
      queue.emplace(d, c.view);
    }
  }
  while (!queue.empty()) {
    const auto [d, view] = queue.top();
    queue.pop();
    if (d > distance[view] || view == goal) {
      continue;
    }
    for (const std::size_t index : graph.linksOf(view)) {
      const ViewLink &link = graph.links()[index];
      const std::size_t next = ViewGraph::otherEnd(link, view);
      const double candidate = d + linkCost(link.matches, link.inlierRatio, linkMinMatches, cost);
      if (candidate < distance[next]) {
        distance[next] = candidate;
        previous[next] = view;
        queue.emplace(candidate, next);
      }
    }
  }
  Route route;
  if (distance[goal] == kInf) {
    return route;
  }
  route.cost = distance[goal];
  for (std::size_t view = goal; view != kNone; view = previous[view]) {
    route.views.insert(route.views.begin(), view);
  }
  return route;
}


// on the strong links, else on the links a hand-over can still use
Route planRoute(const ViewGraph &graph, const std::vector<ViewCandidate> &candidates, std::size_t goal,
                const RouteCost &cost)
{
  requireCost(cost);
  requireView("planRoute", "goal", goal, graph.viewCount());
  for (const ViewCandidate &c : candidates) {
    requireView("planRoute", "candidate", c.view, graph.viewCount());
  }
  Route route = cheapestRoute(graph, candidates, goal, cost, cost.minMatches);
  if (route.views.empty() && cost.fallbackMinMatches < cost.minMatches) {
    route = cheapestRoute(graph, candidates, goal, cost, cost.fallbackMinMatches);
  }
  return route;
}

} // namespace siftvs::control
