/*!
  \file Exception.h
  \brief The one exception type siftvs throws for bad input and degenerate configurations.
*/
#ifndef SIFTVS_EXCEPTION_H
#define SIFTVS_EXCEPTION_H

#include <string>

#include <visp3/core/vpException.h>

namespace siftvs
{

/*!
  \brief Thrown when a feature, servo, controller, robot or simulator cannot go on.

  It is a vpException, so a ViSP application's `catch (const vpException &)` around
  vpServo::computeControlLaw() catches it when a siftvs feature throws from its error() or
  interaction(), and so a std::exception too. code() gives the siftvs reason; getCode() the
  closest vpException::generalExceptionEnum (vpCode()).

  The message says what was wrong (too few correspondences, a degenerate point set, a NaN, a
  non-positive scale or depth, a missing file). After it is thrown, no output of the call that
  threw has been written: features and servo keep their previous state.

  \code
  try {
    task.computeControlLaw();
  }
  catch (const vpException &e) { // ViSP's own and siftvs' errors alike
    robot.setVelocity(vpRobot::CAMERA_FRAME, vpColVector(6, 0.0));
    std::cerr << e.what() << std::endl;
  }
  \endcode
*/
class Exception : public vpException
{
public:
  //! Reason for the failure, for callers that react differently to each.
  enum class Code
  {
    TooFewCorrespondences, //!< fewer correspondences than the feature or scheme needs
    DegeneratePointSet,    //!< coincident, collinear or too concentrated points
    InvalidValue,          //!< NaN, infinity, non-positive scale or depth
    InvalidArgument,       //!< a parameter out of its documented range
    NotInitialized,        //!< a method called before the data it needs was built
    IoError,               //!< a file could not be read or written
    ModelError,            //!< a simulator model could not be loaded or compiled
    RenderError,           //!< the off-screen GL context or rendering failed
    EndOfInput             //!< the image source has no frame left (a recorded video's end): not a failure
  };

  //! Builds an exception with a reason code and a human-readable message.
  Exception(Code reason, const std::string &text) : vpException(vpCode(reason), text), m_code(reason) {}

  //! Reason code.
  Code code() const noexcept { return m_code; }

  //! The vpException::generalExceptionEnum value that getCode() returns for a siftvs code.
  static int vpCode(Code reason) noexcept
  {
    switch (reason) {
    case Code::IoError:
    case Code::EndOfInput:
      return vpException::ioError;
    case Code::NotInitialized:
      return vpException::notInitialized;
    case Code::ModelError:
    case Code::RenderError:
      return vpException::fatalError;
    case Code::TooFewCorrespondences:
    case Code::DegeneratePointSet:
    case Code::InvalidValue:
    case Code::InvalidArgument:
      break;
    }
    return vpException::badValue;
  }

private:
  Code m_code;
};

} // namespace siftvs

#endif
