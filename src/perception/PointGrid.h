/*!
  \file PointGrid.h
  \brief Uniform grid of 2-D points for radius queries (guided matching looks up predicted positions in it).

  Internal to siftvs::perception (src/perception/, not installed; tests reach it through siftvs_perception_internal).
*/
#ifndef SIFTVS_PERCEPTION_POINTGRID_H
#define SIFTVS_PERCEPTION_POINTGRID_H

#include <cstddef>
#include <vector>

#include <opencv2/core/types.hpp>

namespace siftvs::perception
{

/*!
  \brief Square cells over a rectangle [0, width) × [0, height), each listing the points inside it.

  Stored cell by cell (compressed rows), so building is one counting sort and a query reads contiguous
  memory. build() keeps the allocations of the previous build. Queries are const: one grid can be read
  by several threads at once, but not while it is rebuilt.
*/
class PointGrid
{
public:
  /*!
    \brief Replaces the content by \p points (pixels); points outside the rectangle are left out.

    \param points positions; a point's index in this vector is what queries report.
    \param area the rectangle's size in pixels (non-empty).
    \param cellPx cell side in pixels, > 0; a query of radius r visits about (2r/cellPx + 1)² cells.
    \throw siftvs::Exception (InvalidArgument) for an empty area or a non-positive cell.
  */
  void build(const std::vector<cv::Point2f> &points, const cv::Size &area, float cellPx);

  //! Calls visit(index, point) for every stored point within \p radius (pixels, inclusive) of \p centre.
  template <class Visit>
  void forEachWithin(const cv::Point2f &centre, float radius, Visit &&visit) const
  {
    if (m_cols == 0 || !(radius >= 0.0f)) {
      return;
    }
    const int cx0 = clampCol((centre.x - radius) / m_cell);
    const int cx1 = clampCol((centre.x + radius) / m_cell);
    const int cy0 = clampRow((centre.y - radius) / m_cell);
    const int cy1 = clampRow((centre.y + radius) / m_cell);
    const float r2 = radius * radius;
    for (int cy = cy0; cy <= cy1; ++cy) {
      const std::size_t row = static_cast<std::size_t>(cy) * static_cast<std::size_t>(m_cols);
      const int begin = m_cellStart[row + static_cast<std::size_t>(cx0)];
      const int end = m_cellStart[row + static_cast<std::size_t>(cx1) + 1];
      for (int k = begin; k < end; ++k) {
        const cv::Point2f &p = m_points[static_cast<std::size_t>(k)];
        const float dx = p.x - centre.x;
        const float dy = p.y - centre.y;
        if (dx * dx + dy * dy <= r2) {
          visit(m_indices[static_cast<std::size_t>(k)], p);
        }
      }
    }
  }

  //! Number of stored points (inside the rectangle).
  std::size_t size() const { return m_indices.size(); }

private:
  //! Column of an x/cell value, clamped to the grid (NaN goes to 0).
  int clampCol(float c) const { return clampIndex(c, m_cols); }
  //! Row of a y/cell value, clamped to the grid.
  int clampRow(float c) const { return clampIndex(c, m_rows); }
  //! floor(c) clamped to [0, n − 1].
  static int clampIndex(float c, int n)
  {
    if (!(c > 0.0f)) {
      return 0;
    }
    return c >= static_cast<float>(n) ? n - 1 : static_cast<int>(c);
  }

  float m_cell = 1.0f;
  int m_cols = 0;
  int m_rows = 0;
  std::vector<int> m_cellStart;      //!< cols·rows + 1 offsets into m_indices / m_points, row-major cells
  std::vector<int> m_indices;        //!< caller's point indices, cell by cell
  std::vector<cv::Point2f> m_points; //!< the same points' positions, cell by cell
  std::vector<int> m_cellOfPoint;    //!< scratch: cell of each input point, −1 outside
  std::vector<int> m_fill;           //!< scratch: next free slot per cell
};

} // namespace siftvs::perception

#endif
