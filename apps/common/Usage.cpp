#include "Usage.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>

namespace siftvs::apps
{
namespace
{

// a number as a person writes it: 1, 0.05, 4096, 1e+06
std::string shortNumber(double x)
{
  char text[32];
  std::snprintf(text, sizeof text, "%g", x);
  return text;
}


// the option's text as a finite number, or false
bool readNumber(const std::string &input, double &value)
{
  if (input.empty()) {
    return false;
  }
  char *end = nullptr;
  errno = 0;
  value = std::strtod(input.c_str(), &end);
  return errno == 0 && end == input.c_str() + input.size() && std::isfinite(value);
}


// a validator of numbers: \p accepts says whether a value is in, \p rule how the range reads
CLI::Validator numberValidator(bool (*accepts)(double, double, double), double a, double b, const std::string &rule)
{
  return CLI::Validator(
      [accepts, a, b, rule](std::string &input) -> std::string {
        double value = 0.0;
        if (!readNumber(input, value)) {
          return "must be a number (" + rule + "), got '" + input + "'";
        }
        return accepts(value, a, b) ? std::string() : "must be " + rule + ", got " + input;
      },
      rule);
}

} // namespace


// one line, then where to look
int refuseUsage(const std::string &program, const std::string &what)
{
  std::cerr << program << ": " << what << " (run " << program << " --help for the options)" << std::endl;
  return kExitUsage;
}


// help and version are answers, not errors
int exitOnParseError(const CLI::App &app, const CLI::ParseError &error, const std::string &program)
{
  if (error.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) {
    return app.exit(error); // the help (or version) on stdout
  }
  return refuseUsage(program, readableParseError(error.what()));
}


// CLI11 writes "NAME: MESSAGE" for a failed check; the option reads better as the sentence's subject
std::string readableParseError(const std::string &message)
{
  const std::string separator = ": must be ";
  const std::size_t at = message.find(separator);
  if (at != std::string::npos && message.rfind("-", 0) == 0) {
    return message.substr(0, at) + " must be " + message.substr(at + separator.size());
  }
  return message;
}


CLI::Validator atLeast(double lowest)
{
  return numberValidator([](double x, double a, double) { return x >= a; }, lowest, 0.0,
                         "at least " + shortNumber(lowest));
}


CLI::Validator above(double bound)
{
  return numberValidator([](double x, double a, double) { return x > a; }, bound, 0.0, "above " + shortNumber(bound));
}


CLI::Validator between(double lowest, double highest)
{
  return numberValidator([](double x, double a, double b) { return x >= a && x <= b; }, lowest, highest,
                         "between " + shortNumber(lowest) + " and " + shortNumber(highest));
}


CLI::Validator oneOf(const std::vector<int> &values)
{
  std::vector<std::string> names;
  for (const int v : values) {
    names.push_back(std::to_string(v));
  }
  return oneOfNames(names);
}


CLI::Validator oneOfNames(const std::vector<std::string> &names)
{
  const std::string list = listOfNames(names);
  return CLI::Validator(
      [names, list](std::string &input) -> std::string {
        for (const std::string &n : names) {
          if (input == n) {
            return "";
          }
        }
        return "must be " + list + ", got '" + input + "'";
      },
      list);
}


// "a", "a or b", "a, b or c"
std::string listOfNames(const std::vector<std::string> &names)
{
  std::string list;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) {
      list += i + 1 == names.size() ? " or " : ", ";
    }
    list += names[i];
  }
  return list;
}

} // namespace siftvs::apps
