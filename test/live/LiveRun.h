// What the tests of siftvs_live share: a sequence of ViSP image-simulator views of the poster written as
// PNGs, running the program, and reading its CSV log.
#ifndef SIFTVS_TEST_LIVE_LIVERUN_H
#define SIFTVS_TEST_LIVE_LIVERUN_H

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <visp3/core/vpImageConvert.h>

#include "../perception/ViSPPoster.h"

namespace siftvs::live::test
{

using namespace siftvs::perception::test;
using siftvs::perception::PlaneImageGrabber;

//! The intrinsics on siftvs_live's command line (the poster's camera).
inline std::string intrinsicsArguments() { return "--fx 502.3 --fy 502.3 --u0 319.5 --v0 239.5 --desired-depth 0.6"; }

//! Writes \p I to \p path as PNG.
inline void writePng(const vpImage<unsigned char> &I, const std::filesystem::path &path)
{
  cv::Mat m;
  vpImageConvert::convert(I, m);
  cv::imwrite(path.string(), m);
}

//! Runs siftvs_live with \p arguments, its output into \p output; its exit status.
inline int runLive(const std::string &arguments, const std::filesystem::path &output, const std::string &prefix = "")
{
  const std::string command = prefix + "'" SIFTVS_LIVE_PROGRAM "' " + arguments + " > '" + output.string() + "' 2>&1";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

//! The whole of a text file.
inline std::string readText(const std::filesystem::path &path)
{
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

//! A CSV file as one map column -> value per row (empty cells as NaN).
inline std::vector<std::map<std::string, double>> readCsv(const std::filesystem::path &path)
{
  std::ifstream in(path);
  std::string line;
  std::vector<std::string> header;
  std::vector<std::map<std::string, double>> rows;
  const auto split = [](const std::string &text) {
    std::vector<std::string> cells;
    std::stringstream s(text);
    for (std::string cell; std::getline(s, cell, ',');) {
      cells.push_back(cell);
    }
    if (!text.empty() && text.back() == ',') {
      cells.emplace_back();
    }
    return cells;
  };
  if (std::getline(in, line)) {
    header = split(line);
  }
  while (std::getline(in, line)) {
    const std::vector<std::string> cells = split(line);
    std::map<std::string, double> row;
    for (std::size_t i = 0; i < header.size() && i < cells.size(); ++i) {
      // a word (the path column) reads as NaN, as an empty cell does; rows of words: readCsvWords()
      char *end = nullptr;
      const double value = std::strtod(cells[i].c_str(), &end);
      row[header[i]] = cells[i].empty() || *end != '\0' ? std::nan("") : value;
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

} // namespace siftvs::live::test

#endif
