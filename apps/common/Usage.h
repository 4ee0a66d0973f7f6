// How every program refuses what it is given: one line saying what is wrong and what is accepted,
// then where the options are listed; no help dump. And the option checks, with ranges written as a
// person reads them ("--starts must be at least 1, got 0"), not CLI11's numeric limits.
#ifndef SIFTVS_APPS_COMMON_USAGE_H
#define SIFTVS_APPS_COMMON_USAGE_H

#include <map>
#include <string>
#include <type_traits>
#include <vector>

#include <CLI/CLI.hpp>

namespace siftvs::apps
{

//! Exit status of a refused command line (and of any input refused before the program acts).
constexpr int kExitUsage = 2;

//! Writes "PROGRAM: WHAT (run PROGRAM --help for the options)" as one line on stderr.
//! \return kExitUsage.
int refuseUsage(const std::string &program, const std::string &what);

//! What a parse error means for \p program: --help and --version print to stdout and give 0; any other
//! error is refused in one line (refuseUsage) with CLI11's wording made readable.
int exitOnParseError(const CLI::App &app, const CLI::ParseError &error, const std::string &program);

//! CLI11's message for a refused option, in a person's words ("--x: must be ..." as "--x must be ...").
std::string readableParseError(const std::string &message);

//! A number ≥ \p lowest ("must be at least L, got V").
CLI::Validator atLeast(double lowest);
//! A number > \p bound ("must be above B, got V").
CLI::Validator above(double bound);
//! A number in [\p lowest, \p highest] ("must be between L and H, got V").
CLI::Validator between(double lowest, double highest);
//! One of \p values ("must be 4 or 6, got 5").
CLI::Validator oneOf(const std::vector<int> &values);

//! One of \p names, spelled exactly ("must be full or one-to-one, got 'x'").
CLI::Validator oneOfNames(const std::vector<std::string> &names);

//! The names of a name table as a person reads them: "a, b or c".
std::string listOfNames(const std::vector<std::string> &names);

//! The choices of an enum option from \p names (a name table's map): a name sets its value; anything else is
//! refused with the names accepted ("must be one of a, b or c, got d").
template <typename Enum>
CLI::Validator namedChoice(const std::map<std::string, Enum> &names)
{
  std::vector<std::string> accepted;
  for (const auto &entry : names) {
    accepted.push_back(entry.first);
  }
  const std::string list = listOfNames(accepted);
  CLI::Validator v(
      [names, list](std::string &input) -> std::string {
        const auto it = names.find(input);
        if (it == names.end()) {
          return "must be " + list + ", got " + (input.empty() ? "nothing" : "'" + input + "'");
        }
        // CLI11 reads an enum from its underlying integer
        input = std::to_string(static_cast<std::underlying_type_t<Enum>>(it->second));
        return "";
      },
      list);
  return v;
}

} // namespace siftvs::apps

#endif
