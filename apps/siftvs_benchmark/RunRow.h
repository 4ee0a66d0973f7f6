// One row of runs.csv: one start servoed by one method, and how it went.
#ifndef SIFTVS_APPS_BENCHMARK_RUNROW_H
#define SIFTVS_APPS_BENCHMARK_RUNROW_H

#include <cstddef>
#include <iosfwd>
#include <string>
#include <vector>

#include <siftvs/control/RunScore.h>
#include <siftvs/sim/PoseDisplacement.h>

namespace siftvs::benchmark
{

//! One start x method (units of the file: mm, deg, ms).
struct RunRow
{
  std::size_t startIndex = 0;        //!< which start
  std::string method;                //!< as in --methods, canonical ("decoupled:full", ...)
  sim::Displacement start;           //!< the start, mm and deg in the reference camera frame
  bool strictSuccess = false;        //!< final pose within 0.5 mm and 0.5 deg
  bool cnsSuccess = false;           //!< final pose within 10 % of the initial distance and 10 deg
  bool vitvsSuccess = false;         //!< final errors below 10 % of the initial ones, or below 1 cm and 1 deg
  std::string stopReason;            //!< control::toString of the loop's stop reason
  std::string stopMessage;           //!< its details (which joint, which limit, what was asked, ...)
  int iterations = 0;                //!< twists applied
  double finalTranslationMm = 0.0;   //!< |t| at the end
  double finalRotationDeg = 0.0;     //!< |theta u| at the end
  double pathRatio = 0.0;            //!< path length / initial distance
  int iterationsToConverge = -1;     //!< first iteration from which the strict criterion holds to the end
  double initialTranslationMm = 0.0; //!< |t| at the start
  double initialRotationDeg = 0.0;   //!< |theta u| at the start
  double maxDeviationMm = 0.0;       //!< largest distance from the straight start-goal segment
  double maxDistanceMm = 0.0;        //!< largest distance from the goal
  double meanMatches = 0.0;          //!< mean verified correspondences per iteration
  unsigned int redraws = 0;          //!< draws of this start refused by the robot before this one
  control::StageTimes medianTimes;   //!< median ms per stage
  std::string route;     //!< with a visual memory: the key views servoed to, "12>4>0" (the goal last); else empty
  std::string handOvers; //!< ... the iterations of each hand-over's blend, "start-end" joined by ';'; else empty

  //! The row of a scored run.
  static RunRow fromScore(std::size_t index, const std::string &method, const sim::Displacement &start,
                          unsigned int redraws, const control::RunScore &score);
};

//! The header of runs.csv (no newline).
std::string runsHeader();
/*!
  Writes one row (newline included), every number to full precision so a re-read row is identical; the
  stop message, last, in double quotes (inner quotes doubled, line breaks as blanks), as CSV readers expect.
*/
void writeRow(std::ostream &out, const RunRow &row);
//! Parses one line of runs.csv. \throw siftvs::Exception InvalidArgument naming what is wrong.
RunRow parseRow(const std::string &line);
/*!
  \brief Reads DIR/runs.csv (empty when the file does not exist, or holds nothing but the header).
  A last line without its newline is a row cut short by a killed run: with \p dropCutLastRow it is
  left out (the run is done again), otherwise it is refused like any bad row.
  \throw siftvs::Exception IoError / InvalidArgument (a bad header or row, with its line number).
*/
std::vector<RunRow> readRuns(const std::string &path, bool dropCutLastRow = false);
//! Orders rows by start, then by the position of their method in \p methods.
void sortRows(std::vector<RunRow> &rows, const std::vector<std::string> &methods);

} // namespace siftvs::benchmark

#endif
