/*!
  \file EnumNames.h
  \brief One name table per enum: toString, parsing, the command line's choices and the JSON values all
  read it, so a value a log writes is the value its option accepts.
*/
#ifndef SIFTVS_ENUMNAMES_H
#define SIFTVS_ENUMNAMES_H

#include <array>
#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include <siftvs/Exception.h>

namespace siftvs
{

//! \brief One entry of a name table: an enumerator and its name (lower case, words joined by '-').
template <typename Enum>
struct EnumName
{
  Enum value;       //!< the enumerator
  const char *name; //!< its only name in logs, JSON and on the command line
};

/*!
  \brief The name table of \p Enum, specialised next to each enum that is logged or parsed:
  `static constexpr const char *what` (what the value is, for error messages, e.g. "depth feature") and
  `static constexpr std::array<EnumName<Enum>, N> table`, one entry per enumerator, in declaration order.
*/
template <typename Enum>
struct EnumNames;

/*!
  \brief The name of \p value from its table.
  \throw siftvs::Exception (InvalidArgument) for a value outside the table (a cast integer).
*/
template <typename Enum>
std::string nameOf(Enum value)
{
  for (const EnumName<Enum> &entry : EnumNames<Enum>::table) {
    if (entry.value == value) {
      return entry.name;
    }
  }
  throw Exception(Exception::Code::InvalidArgument, std::string("nameOf: a ") + EnumNames<Enum>::what +
                                                        " outside its name table (" +
                                                        std::to_string(static_cast<long long>(value)) + ")");
}

//! Every name of \p Enum's table, in its order.
template <typename Enum>
std::vector<std::string> namesOf()
{
  std::vector<std::string> names;
  for (const EnumName<Enum> &entry : EnumNames<Enum>::table) {
    names.emplace_back(entry.name);
  }
  return names;
}

//! "a | b | c": the choices of \p Enum, for help texts and error messages.
template <typename Enum>
std::string choicesOf()
{
  std::string text;
  for (const EnumName<Enum> &entry : EnumNames<Enum>::table) {
    text += (text.empty() ? "" : " | ") + std::string(entry.name);
  }
  return text;
}

/*!
  \brief The enumerator named \p text (exactly, case included).
  \throw siftvs::Exception (InvalidArgument) naming what was expected and the choices.
*/
template <typename Enum>
Enum parseName(const std::string &text)
{
  for (const EnumName<Enum> &entry : EnumNames<Enum>::table) {
    if (text == entry.name) {
      return entry.value;
    }
  }
  throw Exception(Exception::Code::InvalidArgument, std::string("unknown ") + EnumNames<Enum>::what + " '" + text +
                                                        "' (choose " + choicesOf<Enum>() + ")");
}

//! name → enumerator for every entry, e.g. for CLI11's CheckedTransformer.
template <typename Enum>
std::map<std::string, Enum> nameMap()
{
  std::map<std::string, Enum> map;
  for (const EnumName<Enum> &entry : EnumNames<Enum>::table) {
    map.emplace(entry.name, entry.value);
  }
  return map;
}

//! The names of Exception::Code, as the Python module's siftvs.Error.kind gives them.
template <>
struct EnumNames<Exception::Code>
{
  using E = Exception::Code;                        //!< the enum named
  static constexpr const char *what = "error kind"; //!< for error messages
  //! one name each
  static constexpr std::array<EnumName<E>, 9> table = {{{E::TooFewCorrespondences, "too few correspondences"},
                                                        {E::DegeneratePointSet, "degenerate point set"},
                                                        {E::InvalidValue, "invalid value"},
                                                        {E::InvalidArgument, "invalid argument"},
                                                        {E::NotInitialized, "not initialized"},
                                                        {E::IoError, "io error"},
                                                        {E::ModelError, "model error"},
                                                        {E::RenderError, "render error"},
                                                        {E::EndOfInput, "end of input"}}};
};

} // namespace siftvs

#endif
