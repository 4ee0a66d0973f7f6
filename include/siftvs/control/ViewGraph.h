/*!
  \file ViewGraph.h
  \brief Which key views of a visual memory see enough of each other to servo from one to the other:
  an undirected graph weighted by verified matches, and the route across it.
*/
#ifndef SIFTVS_CONTROL_VIEWGRAPH_H
#define SIFTVS_CONTROL_VIEWGRAPH_H

#include <cstddef>
#include <vector>

namespace siftvs::control
{

/*!
  \brief Two key views that match: how many correspondences survived geometric verification between
  their images, and what fraction of the ratio-test matches that is.
*/
struct ViewLink
{
  std::size_t a = 0;        //!< one key view (index into the memory)
  std::size_t b = 0;        //!< the other (a != b)
  std::size_t matches = 0;  //!< verified correspondences between the two images
  double inlierRatio = 0.0; //!< verified / candidate matches, in [0, 1]
};

/*!
  \brief The key views (nodes 0 .. viewCount()-1) and their links. A link is undirected: the same
  correspondences serve both ways. Built once from the memory's images (perception::VisualMemory)
  and saved with them; planning reads it (planRoute()).
*/
class ViewGraph
{
public:
  //! A graph of \p viewCount key views and no links.
  explicit ViewGraph(std::size_t viewCount = 0);

  /*!
    \brief Adds a link, or replaces the one between the same two views.
    \throw siftvs::Exception (InvalidArgument) for a view out of range, a == b, or an inlier ratio
      outside [0, 1] or NaN.
  */
  void addLink(const ViewLink &link);

  //! Number of key views.
  std::size_t viewCount() const { return m_viewCount; }
  //! Every link, in the order added (a replaced link keeps its place).
  const std::vector<ViewLink> &links() const { return m_links; }
  //! Indices into links() of the links of \p view. \throw siftvs::Exception (InvalidArgument) out of range.
  const std::vector<std::size_t> &linksOf(std::size_t view) const;
  //! The view at the other end of \p link from \p view (one of its two ends).
  static std::size_t otherEnd(const ViewLink &link, std::size_t view) { return link.a == view ? link.b : link.a; }

private:
  std::size_t m_viewCount;
  std::vector<ViewLink> m_links;
  std::vector<std::vector<std::size_t>> m_adjacency; //!< per view: indices into m_links
};

/*!
  \brief What a route may use and what it prefers.

  A link between key views is usable when it has at least #minMatches verified correspondences and an
  inlier ratio of at least #minInlierRatio: the servo hands over near a key view, where the next one
  must still match well. The first link, from the current image to a candidate, needs #minStartMatches
  only (as many as servoing to a single reference needs). A link's cost is one hop plus a penalty for
  weak overlap,
  \f[ c = 1 + \kappa \, \frac{m_0}{m} , \f]
  with \f$ m \f$ its verified matches, \f$ m_0 \f$ = #referenceMatches and \f$ \kappa \f$ = #overlapWeight.
  With the defaults a usable link costs at most 1.5, so a route with fewer hops always wins, and among
  routes of as many hops the one whose views overlap most (the matches each hand-over will have).
  When no route exists on such links, links down to #fallbackMinMatches are usable too: the hand-over
  itself needs that many of the next view (HandOverOptions::minMatches), and far off the normal some
  clusters of key views link to the rest by 50-odd matches only (docs/large-views.md).
*/
struct RouteCost
{
  std::size_t minMatches = 60;         //!< fewest verified correspondences of a usable link between key views
  std::size_t fallbackMinMatches = 30; //!< in [1, #minMatches]: fewest of a link when no route exists without it
  std::size_t minStartMatches = 20;    //!< fewest of a usable link from the current image to a candidate
  double minInlierRatio = 0.25;        //!< lowest inlier ratio of a usable link
  std::size_t referenceMatches = 60;   //!< \f$ m_0 \f$ > 0: the matches of a link that costs 1 + #overlapWeight
  double overlapWeight = 0.5;          //!< \f$ \kappa \f$ >= 0: 0 counts hops only
};

/*!
  \brief The cost of \p link under \p cost: infinite when it has fewer than \p minMatches verified
  correspondences (RouteCost::minMatches, or RouteCost::minStartMatches for a start link) or too low an
  inlier ratio.
*/
double linkCost(std::size_t matches, double inlierRatio, std::size_t minMatches, const RouteCost &cost);

/*!
  \brief Where the current image stands: a key view it matched, with the same measures as a link (the
  current image is the route's first node, linked to each candidate).
*/
struct ViewCandidate
{
  std::size_t view = 0;     //!< the key view
  std::size_t matches = 0;  //!< verified correspondences between the current image and it
  double inlierRatio = 0.0; //!< verified / candidate matches
};

//! A route: the key views to servo to, in order, the last one the goal; and its cost.
struct Route
{
  std::vector<std::size_t> views; //!< empty when no route exists
  double cost = 0.0;              //!< sum of the link costs, the first link from the current image included
};

/*!
  \brief The cheapest route from the current image to \p goal (Dijkstra): the current image is a node
  linked to each usable candidate, the key views are linked as in \p graph.
  \return the route (its first view one of the candidates, its last \p goal), empty when none exists.
  \throw siftvs::Exception (InvalidArgument) for a goal or candidate view out of range, or a cost with a
    negative or non-finite weight or a zero RouteCost::referenceMatches.
*/
Route planRoute(const ViewGraph &graph, const std::vector<ViewCandidate> &candidates, std::size_t goal,
                const RouteCost &cost = RouteCost());

} // namespace siftvs::control

#endif
