/*!
  \file SiftFeature.h
  \brief Common base of the siftvs visual features: the current/desired pairing, the desired
  feature's own interaction matrix, and select handling.
*/
#ifndef SIFTVS_SIFTFEATURE_H
#define SIFTVS_SIFTFEATURE_H

#include <array>
#include <cstdint>
#include <initializer_list>
#include <string>

#include <visp3/core/vpColVector.h>
#include <visp3/core/vpMatrix.h>
#include <visp3/visual_features/vpBasicFeature.h>

#include <siftvs/AlignedCorrespondences.h>
#include <siftvs/PlaneDepth.h>
#include <siftvs/Types.h>

namespace siftvs
{

/*!
  \brief Base of FeatureMeanOrientation, FeatureMeanScale, FeatureWeightedCentroid and
  FeatureLineDistortion.

  The current feature s and the desired feature s* are built together by the derived class's
  buildFrom(..., desired), because s* depends on the current image (dynamic weights). Then:
  - on the current feature, interaction() returns the exact interaction matrix of the *error*
    \f$ \dot{\mathbf e} = L\,\mathbf v \f$, \f$ \mathbf e = \mathbf s - \mathbf s^* \f$, with de-rotation
    and dynamic weights included (for the decoupled centroid s itself is constant, so L of s alone
    would be zero: the role reversal of the paper);
  - on the desired feature, interaction() returns the matrix at the desired pose (current := desired
    keypoints, depth setDesiredDepth()), for vpServo's DESIRED and MEAN modes. Prefer CURRENT: at
    the desired pose the de-rotation angle is 0, so that matrix lacks the rotation R(-Delta) of the
    translation block (docs/features.md, "De-rotation"); on the paper's 4DOF start DESIRED gave 2.6 mm of y excursion
    against 0.5 mm with CURRENT;
  - error(s_star, select) is \f$ s - s^* \f$ row by row, angles wrapped.
  Features must be added to vpServo as a pair, `task.addFeature(s, s_star)`: error() throws
  InvalidArgument when s_star is not the desired feature of the same buildFrom() (for instance
  the zero s* that `addFeature(s)` creates, meaningless here: the decoupled centroid is 0 by
  construction).
*/
class SiftFeature : public vpBasicFeature
{
public:
  /*!
    \brief Depth plane the desired feature uses for its own interaction matrix (camera frame at the
    desired pose). Until set, buildFrom() gives it the current view's plane.
  */
  void setDesiredDepth(const PlaneDepth &depth);

  //! True for a feature filled as the desired side of a buildFrom().
  bool isDesired() const { return m_isDesired; }
  //! True once buildFrom() has filled this feature (as current or desired).
  bool isBuilt() const { return m_isBuilt; }

  /*!
    \brief The error \f$ s - s^* \f$ of the selected rows, angles wrapped into (-pi, pi].
    \param s_star the desired feature of the same buildFrom() (the call throws InvalidArgument otherwise).
    \param select vpBasicFeature row selection.
  */
  vpColVector error(const vpBasicFeature &s_star, unsigned int select = FEATURE_ALL) override;

  //! Row \p i (< dimension) of the current side's error interaction matrix, without allocation.
  const Row6 &errorInteractionRow(unsigned int i) const { return m_errorRows[i]; }

protected:
  //! Sets dim_s, resizes s to zeros; no vpBasicFeature flags are used.
  void initDimension(unsigned int dimension);
  //! Marks this feature as the current side and \p desired as its desired side, copying the
  //! desired keypoints into \p desired for its lazily computed interaction matrix.
  void pairWith(const AlignedCorrespondences &current, SiftFeature &desired);
  //! The desired keypoints aligned as if they were current (recomputed only after a new pairing).
  const AlignedCorrespondences &desiredView();
  //! Prepares correspondences in this feature's own buffer (reused: no allocation once warm), for
  //! the convenience buildFrom() overloads. Several features built from the same correspondences
  //! should share one AlignedCorrespondences instead.
  const AlignedCorrespondences &prepare(const Correspondences &correspondences, const PlaneDepth &depth);
  //! Prints "name: label0 = s[0] label1 = s[1]" for the selected rows, one line.
  void printValues(const char *name, std::initializer_list<const char *> labels, unsigned int select) const;
  //! Rows of \p rows kept by \p select, as a (number selected x 6) vpMatrix.
  vpMatrix selectRows(const Row6 *rows, unsigned int select) const;
  //! Stores row \p i of the current side's error interaction matrix.
  void setErrorRow(unsigned int i, const Row6 &row) { m_errorRows[i] = row; }
  //! Throws NotInitialized unless built.
  void checkBuilt(const char *who) const;
  //! Bit i set when row i is an angle (its error is wrapped into (-pi, pi]).
  virtual unsigned int angularRows() const { return 0u; }

private:
  std::array<Row6, 2> m_errorRows{Row6::Zero(), Row6::Zero()};
  std::uint64_t m_pairId = 0;        // shared by the two sides of one buildFrom()
  AlignedCorrespondences m_prepared; // for prepare()
  Correspondences m_desiredSide;
  AlignedCorrespondences m_desiredView;
  PlaneDepth m_desiredDepth;
  bool m_desiredDepthSet = false;
  bool m_desiredViewValid = false;
  bool m_isDesired = false;
  bool m_isBuilt = false;
};

} // namespace siftvs

#endif
