// One worker of the benchmark: its own simulated servo (model, renderer, matcher), a controller per
// method, and an ideal-keypoint observer when asked; it prepares starts and runs them.
#ifndef SIFTVS_APPS_BENCHMARK_WORKER_H
#define SIFTVS_APPS_BENCHMARK_WORKER_H

#include <atomic>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <siftvs/control/RouteFollower.h>
#include <siftvs/control/TwistController.h>
#include <siftvs/experiments/IdealObserver.h>
#include <siftvs/experiments/KeyViews.h>
#include <siftvs/experiments/SimulatedServo.h>

#include "BenchmarkConfig.h"
#include "RunRow.h"
#include "StartGenerator.h"

namespace siftvs::benchmark
{

//! Where start i comes from: a generator (uniform or look-at, with redraws) or a file (as given).
class StartSource
{
public:
  //! Starts drawn within \p ranges from \p seed.
  StartSource(const StartRanges &ranges, std::uint64_t seed) : m_generator(StartGenerator(ranges, seed)) {}
  //! Starts drawn by the look-at protocol from \p seed.
  StartSource(const LookAtRanges &ranges, std::uint64_t seed) : m_lookAt(LookAtSampler(ranges, seed)) {}
  //! Starts drawn around the hemisphere from \p seed.
  StartSource(const HemisphereRanges &ranges, std::uint64_t seed) : m_hemisphere(HemisphereSampler(ranges, seed)) {}
  //! Starts read from a file.
  explicit StartSource(std::vector<sim::Displacement> starts) : m_starts(std::move(starts)) {}

  /*!
    Attempt \p attempt of start \p index (a file has one attempt only: nullopt after it); \p cdMo, the
    target in the desired camera frame, is what the look-at protocol aims at.
  */
  std::optional<sim::Displacement> draw(std::size_t index, unsigned int attempt, const vpHomogeneousMatrix &cdMo) const;
  //! Number of starts of a file, or \p requested for a generator.
  std::size_t count(std::size_t requested) const
  {
    return m_generator || m_lookAt || m_hemisphere ? requested : m_starts.size();
  }

private:
  std::optional<StartGenerator> m_generator;
  std::optional<LookAtSampler> m_lookAt;
  std::optional<HemisphereSampler> m_hemisphere;
  std::vector<sim::Displacement> m_starts;
};

//! A start ready to run: the displacement and how many earlier draws the robot refused.
struct PreparedStart
{
  std::size_t index = 0;    //!< which start
  sim::Displacement start;  //!< where
  unsigned int redraws = 0; //!< refused draws before it
  bool reachable = true;    //!< false: no draw was reachable (a file's start, or maxRedraws exhausted)
  std::string why;          //!< the robot's reason when not reachable
};

/*!
  \brief Runs starts of a benchmark: one per call, every method on the same start. Not
  thread-safe: each thread makes its own (each has its own renderer and GL context).
*/
class Worker
{
public:
  /*!
    Builds the simulated servo and the controllers; with config.keyViews, over \p memory when given (shared
    by another worker), else a memory it teaches or loads itself (memory()), and a route follower per method.
    \throw siftvs::Exception as SimulatedServo, experiments::teachRingViews, perception::VisualMemory::load.
  */
  explicit Worker(const BenchmarkConfig &config, std::shared_ptr<const perception::VisualMemory> memory = nullptr);
  ~Worker();

  //! Draws start \p index, redrawing what the robot cannot reach (up to config.maxRedraws).
  PreparedStart prepare(const StartSource &source, std::size_t index);

  //! The reference view's keypoints (to share with the other workers).
  std::shared_ptr<const perception::Reference> reference() const { return m_servo.reference(); }
  //! The visual memory (null without config.keyViews), to share with the other workers.
  std::shared_ptr<const perception::VisualMemory> memory() const { return m_memory; }

  /*!
    \brief Runs method \p method (index into config.methods) from \p start; with \p logDirectory
    non-empty, its log.csv goes there. \return the row, or nullopt when interrupted (not recorded).
  */
  std::optional<RunRow> run(const PreparedStart &start, std::size_t method, const std::atomic<bool> &interrupt,
                            const std::string &logDirectory);

private:
  const BenchmarkConfig &m_config;
  experiments::SimulatedServo m_servo;
  std::vector<std::unique_ptr<control::TwistController>> m_controllers;
  std::unique_ptr<experiments::IdealObserver> m_ideal;           // ObserverKind::Ideal, made on first use
  std::shared_ptr<const perception::VisualMemory> m_memory;      // with config.keyViews
  std::unique_ptr<perception::MemoryObserver> m_views;           // the rendered camera over it
  std::vector<std::unique_ptr<control::RouteFollower>> m_routes; // one per method
};

} // namespace siftvs::benchmark

#endif
