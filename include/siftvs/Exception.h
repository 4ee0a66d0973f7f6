/*!
  \file Exception.h
  \brief The one exception type siftvs throws for bad input and degenerate configurations.
*/
#ifndef SIFTVS_EXCEPTION_H
#define SIFTVS_EXCEPTION_H

#include <stdexcept>
#include <string>

namespace siftvs
{

/*!
  \brief Thrown when a feature, servo or simulator cannot go on.

  The message says what was wrong (too few correspondences, a degenerate point set, a NaN, a
  non-positive scale or depth, a missing file). After it is thrown, no output of the call that
  threw has been written: features and servo keep their previous state.
*/
class Exception : public std::runtime_error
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
    RenderError            //!< the off-screen GL context or rendering failed
  };

  //! Builds an exception with a reason code and a human-readable message.
  Exception(Code code, const std::string &message) : std::runtime_error(message), m_code(code) {}

  //! Reason code.
  Code code() const noexcept { return m_code; }

private:
  Code m_code;
};

} // namespace siftvs

#endif
