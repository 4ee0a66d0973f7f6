/*!
  \file RouteFollower.h
  \brief Servoing through a visual memory: localize the first image among the key views, plan the
  route to the goal view, servo towards each key view in turn and hand over to the next without
  stopping.
*/
#ifndef SIFTVS_CONTROL_ROUTEFOLLOWER_H
#define SIFTVS_CONTROL_ROUTEFOLLOWER_H

#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <visp3/core/vpColVector.h>

#include <siftvs/SiftPoint.h>
#include <siftvs/control/Observer.h>
#include <siftvs/control/TwistController.h>
#include <siftvs/control/ViewGraph.h>

namespace siftvs::control
{

/*!
  \brief When the follower leaves a key view for the next one of the route, and how.

  The current key view counts as nearly reached when the remaining displacement its controller
  estimates, \f$ \|\mathbf v\|/\lambda \f$ (translation and rotation apart, as the loop's settle rule),
  is below #nearTranslation and #nearRotation. From then on the next key view is matched as well; once it
  gives at least #minMatches verified correspondences, the twist is blended from the current view's to
  the next's over #blendIterations iterations,
  \f$ \mathbf v = (1 - w)\,\mathbf v_k + w\,\mathbf v_{k+1} \f$ with \f$ w = i/n \f$, \f$ i = 1..n \f$,
  so that a switch changes the twist by at most \f$ \|\mathbf v_{k+1} - \mathbf v_k\|/n \f$ per iteration
  (plus the controllers' own change); 0 switches at once. The servo never stops at an intermediate view:
  it hands over while the twist still moves it. A view nearly reached for #maxWaitIterations iterations
  without a hand-over (the next view neither matches there nor gives a twist) ends the run with
  TooFewCorrespondences rather than letting the loop settle short of the goal.
*/
struct HandOverOptions
{
  double nearTranslation = 0.02;                            //!< m
  double nearRotation = 5.0 * 3.14159265358979323846 / 180; //!< rad
  std::size_t minMatches = 30;                              //!< verified correspondences the next view must give
  int blendIterations = 5;                                  //!< n >= 0
  int maxWaitIterations = 10;                               //!< >= 1: 0.4 s at the 40 ms period
};

//! One hand-over of a run: from which key view to which, when it started and ended (iterations of the run).
struct HandOver
{
  std::size_t from = 0; //!< the key view left
  std::size_t to = 0;   //!< the key view taken
  int start = 0;        //!< iteration of the first blended twist
  int end = 0;          //!< iteration from which only the next view's twist is used
};

/*!
  \brief Follows a route through a visual memory with one controller per key view, as an Observer and a
  TwistController for ServoLoop.

  On the first image of a run the follower localizes it (ViewObserver::localize()) and plans the route to
  the goal (planRoute(), with a RouteCost). When no route exists but the goal view itself verified among the
  candidates (as a single reference's first frame must), the route is the goal alone: the memory never starts
  worse than its goal view would alone. No candidate, or no route and no goal, ends the run as too few
  matches. Then every iteration it matches the current key view of the route (and the next one near a
  hand-over, HandOverOptions), and its controller turns those correspondences into the twist. A key view that
  loses its matches while it is nearly reached or during a blend hands over at once to the next one when that
  one gives HandOverOptions::minMatches (the hand-over ends at that iteration); elsewhere the loss ends the run. Every decision comes
  from the images and the controllers' twists, none from ground truth.

  The controller of key view i is made by the factory given to the constructor, once, the first time a
  route passes i; it is kept for later runs. With a perception::VisualMemory, perception::routeControllers()
  is that factory: a PlaneHomographyController on the key view's plane for the intermediate views (the
  paper's features cannot servo to a view far from fronto-parallel), the chosen method for the goal.

  \code
  siftvs::control::ControllerConfig config;
  config.method = siftvs::control::Method::parse("decoupled:full"); // the last leg, to the goal
  config.dof = 6;
  siftvs::control::RouteFollower follower(viewObserver, siftvs::perception::routeControllers(memory, config));
  siftvs::control::ServoLoop loop(follower.observer(), follower.controller(), robot);
  follower.reset(); // before every run
  const siftvs::control::LoopOutcome outcome = loop.run();
  \endcode
*/
class RouteFollower
{
public:
  //! Makes the controller of a key view.
  using ControllerFactory = std::function<std::unique_ptr<TwistController>(std::size_t view)>;

  /*!
    \param views the camera against the key views (must outlive the follower).
    \param factory the controller of each key view.
    \param cost what routes may use and prefer. \param handOver when and how to switch views.
    \throw siftvs::Exception (InvalidArgument) for an empty factory, a memory without views, a goal out of
      range, or bad options (negative or non-finite thresholds, a negative blend).
  */
  RouteFollower(ViewObserver &views, ControllerFactory factory, const RouteCost &cost = RouteCost(),
                const HandOverOptions &handOver = HandOverOptions());
  //! Releases the controllers.
  ~RouteFollower();
  RouteFollower(const RouteFollower &) = delete;
  RouteFollower &operator=(const RouteFollower &) = delete;

  //! Starts a new run: the next image is localized again and a new route planned, and every leg's controller made so
  //! far is told (TwistController::startRun). ServoLoop::run() does this through controller().startRun().
  void reset();

  //! The Observer ServoLoop takes: each call captures an image and matches the route's view(s).
  Observer &observer();
  //! The TwistController ServoLoop takes: the current view's twist, blended at a hand-over.
  TwistController &controller();

  //! The route of this run (empty before its first image, or when none was found).
  const std::vector<std::size_t> &route() const;
  //! The candidates the first image matched, best first.
  const std::vector<ViewCandidate> &candidates() const;
  //! Position in route() of the key view servoed to now.
  std::size_t leg() const;
  //! The key view servoed to now (the goal once reached; meaningless while route() is empty).
  std::size_t currentView() const;
  //! The hand-overs of this run, in order (a blend still running has end = -1).
  const std::vector<HandOver> &handOvers() const;
  //! Weight of the next view's twist in the last twist (0 outside a blend).
  double blendWeight() const;

private:
  class Impl;
  std::unique_ptr<Impl> m_impl; // never null
};

} // namespace siftvs::control

#endif
