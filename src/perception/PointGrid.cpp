#include "PointGrid.h"

#include <cmath>
#include <string>

#include <siftvs/Exception.h>

#include "Numeric.h"

namespace siftvs::perception
{

// counting sort of the points by cell; every buffer keeps its capacity between builds
void PointGrid::build(const std::vector<cv::Point2f> &points, const cv::Size &area, float cellPx)
{
  if (area.width <= 0 || area.height <= 0 || !detail::isPositiveFinite(cellPx)) {
    throw Exception(Exception::Code::InvalidArgument,
                    "PointGrid::build: need a non-empty area and a cell > 0 px, got " + std::to_string(cellPx) + " px");
  }
  m_cell = cellPx;
  m_cols = static_cast<int>(std::ceil(static_cast<float>(area.width) / cellPx));
  m_rows = static_cast<int>(std::ceil(static_cast<float>(area.height) / cellPx));
  const std::size_t cells = static_cast<std::size_t>(m_cols) * static_cast<std::size_t>(m_rows);
  m_cellStart.assign(cells + 1, 0);
  m_cellOfPoint.resize(points.size());
  const auto w = static_cast<float>(area.width);
  const auto h = static_cast<float>(area.height);
  for (std::size_t k = 0; k < points.size(); ++k) {
    const cv::Point2f &p = points[k];
    // the comparisons are false for NaN, so non-finite points are left out too
    if (!(p.x >= 0.0f && p.x < w && p.y >= 0.0f && p.y < h)) {
      m_cellOfPoint[k] = -1;
      continue;
    }
    const int cell = clampRow(p.y / m_cell) * m_cols + clampCol(p.x / m_cell);
    m_cellOfPoint[k] = cell;
    ++m_cellStart[static_cast<std::size_t>(cell) + 1];
  }
  for (std::size_t c = 1; c <= cells; ++c) {
    m_cellStart[c] += m_cellStart[c - 1];
  }
  const auto stored = static_cast<std::size_t>(m_cellStart[cells]);
  m_indices.resize(stored);
  m_points.resize(stored);
  m_fill.assign(m_cellStart.begin(), m_cellStart.end() - 1);
  for (std::size_t k = 0; k < points.size(); ++k) {
    const int cell = m_cellOfPoint[k];
    if (cell < 0) {
      continue;
    }
    const auto slot = static_cast<std::size_t>(m_fill[static_cast<std::size_t>(cell)]++);
    m_indices[slot] = static_cast<int>(k);
    m_points[slot] = points[k];
  }
}

} // namespace siftvs::perception
