/*!
  \file TwistController.h
  \brief The interface every controller of siftvs::control implements: correspondences in, a
  camera twist out.
*/
#ifndef SIFTVS_CONTROL_TWISTCONTROLLER_H
#define SIFTVS_CONTROL_TWISTCONTROLLER_H

#include <string>
#include <vector>

#include <visp3/core/vpColVector.h>
#include <visp3/core/vpImage.h>

#include <siftvs/Exception.h>
#include <siftvs/SiftPoint.h>

namespace siftvs::control
{

//! Wall-clock time of the last computeControlLaw() call, split in two, ms.
struct ControllerTimings
{
  double features = 0.0; //!< building the features and the interaction matrix, ms
  double control = 0.0;  //!< the control law (pseudo-inverse, limits), ms
};

/*!
  \brief Computes a camera twist from one iteration's correspondences, or (servoesOnImage()) from the
  current image itself.

  The twist is \f$ (v_x, v_y, v_z, \omega_x, \omega_y, \omega_z) \f$ in the current camera frame
  (x right, y down, z forward), m/s and rad/s, zero on the axes a 4DOF controller does not drive,
  finite and within the controller's speed limits. When no sound twist can be computed (too few
  correspondences, a degenerate set, a singular interaction matrix, NaN input) computeControlLaw()
  throws siftvs::Exception and the robot should be stopped.

  makeController() builds one of siftvs' own implementations from a ControllerConfig: the paper's
  features through siftvs::MomentServo, or a ViSP baseline (point IBVS, image moments); it also
  runs a MomentServo set up by hand.
*/
class TwistController
{
public:
  virtual ~TwistController() = default;

  /*!
    \brief The twist for these correspondences.
    \return a 6-vector owned by the controller, valid until the next call.
    \throw siftvs::Exception when it cannot (see the class comment); the last good state is kept.
  */
  virtual const vpColVector &computeControlLaw(const Correspondences &correspondences) = 0;
  /*!
    \brief Whether the controller servoes on the current image (ServoLoop then calls
    Observer::observeImage() and computeImageControlLaw()) instead of correspondences: false unless
    overridden (the photometric method).
  */
  virtual bool servoesOnImage() const { return false; }
  /*!
    \brief The twist for this grey image of the current view, taken with the camera the controller was given.
    \return as computeControlLaw(). \throw siftvs::Exception as computeControlLaw(); InvalidArgument from
    this default (a controller of correspondences).
  */
  virtual const vpColVector &computeImageControlLaw(const vpImage<unsigned char> &image)
  {
    (void)image;
    throw Exception(Exception::Code::InvalidArgument, "this controller servoes on correspondences, not on images");
  }
  //! A new run begins (ServoLoop::run() calls it first): forget what the last run left (an iteration count).
  virtual void startRun() {}
  //! Feature error e = s - s* of the last successful call (its size depends on the controller).
  virtual const vpColVector &error() const = 0;
  //! Names of the rows of error(); empty when it has one pair of rows per point (point IBVS).
  virtual std::vector<std::string> featureNames() const = 0;
  //! Times of the last successful call.
  virtual ControllerTimings lastTimings() const = 0;
  //! Gain \f$ \lambda \f$ of \f$ \mathbf v = -\lambda \widehat{L^{+}} \mathbf e \f$ (1/s).
  virtual double gain() const = 0;
  /*!
    Whether a small twist now means the servo is done, so that ServoLoop may settle: true unless the
    controller's goal is still ahead (RouteFollower at an intermediate key view, which stops the run
    itself when it cannot go on).
  */
  virtual bool maySettle() const { return true; }
};

} // namespace siftvs::control

#endif
