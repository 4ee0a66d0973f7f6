// EnumNames: the generic name functions on a table (round trip, unknown names and values refused with
// the choices), and the features library's own tables (distinct names and values, the names the
// programs and logs use).
#include <set>
#include <string>

#include <gtest/gtest.h>

#include <siftvs/EnumNames.h>
#include <siftvs/Exception.h>
#include <siftvs/FeatureMeanScale.h>
#include <siftvs/MomentServo.h>

namespace
{
enum class Colour
{
  Red,
  DarkBlue
};
} // namespace

template <>
struct siftvs::EnumNames<Colour>
{
  static constexpr const char *what = "colour";
  static constexpr std::array<EnumName<Colour>, 2> table = {{{Colour::Red, "red"}, {Colour::DarkBlue, "dark-blue"}}};
};

namespace siftvs
{
namespace
{

// the message of the exception \p f throws, "" when it throws none
template <typename F>
std::string messageOf(F f)
{
  try {
    f();
  }
  catch (const Exception &e) {
    EXPECT_EQ(e.code(), Exception::Code::InvalidArgument);
    return e.what();
  }
  return "";
}

// every entry's name and value appear once
template <typename Enum>
void expectDistinct()
{
  std::set<std::string> names;
  std::set<int> values;
  for (const EnumName<Enum> &entry : EnumNames<Enum>::table) {
    EXPECT_TRUE(names.insert(entry.name).second) << EnumNames<Enum>::what << ": " << entry.name << " twice";
    EXPECT_TRUE(values.insert(static_cast<int>(entry.value)).second) << EnumNames<Enum>::what << ": a value twice";
    EXPECT_EQ(parseName<Enum>(entry.name), entry.value);
    EXPECT_EQ(nameOf(entry.value), entry.name);
  }
}

TEST(EnumNames, GenericFunctionsReadTheTable)
{
  expectDistinct<Colour>();
  EXPECT_EQ(namesOf<Colour>(), (std::vector<std::string>{"red", "dark-blue"}));
  EXPECT_EQ(choicesOf<Colour>(), "red | dark-blue");
  EXPECT_EQ(nameMap<Colour>().at("dark-blue"), Colour::DarkBlue);
  EXPECT_EQ(nameMap<Colour>().size(), 2U);
}

TEST(EnumNames, UnknownNamesAndValuesAreRefused)
{
  const std::string unknown = messageOf([] { parseName<Colour>("Red"); });
  EXPECT_NE(unknown.find("unknown colour 'Red'"), std::string::npos) << "exact names only: " << unknown;
  EXPECT_NE(unknown.find("red | dark-blue"), std::string::npos) << "the choices are named: " << unknown;
  const std::string outside = messageOf([] { nameOf(static_cast<Colour>(7)); });
  EXPECT_NE(outside.find("colour outside its name table (7)"), std::string::npos) << outside;
}

TEST(EnumNames, FeatureTablesAreTheProgramsNames)
{
  expectDistinct<ScaleMode>();
  expectDistinct<DepthMode>();
  EXPECT_EQ(namesOf<ScaleMode>(), (std::vector<std::string>{"scale", "log-scale", "spread"}));
  EXPECT_EQ(namesOf<DepthMode>(), (std::vector<std::string>{"desired", "scale", "plane", "user"}));
}

// the error kinds the Python module gives siftvs.Error: one per Exception::Code, the last one included
TEST(EnumNames, EveryErrorKindHasItsName)
{
  expectDistinct<Exception::Code>();
  EXPECT_EQ(EnumNames<Exception::Code>::table.size(), static_cast<std::size_t>(Exception::Code::EndOfInput) + 1);
  EXPECT_EQ(nameOf(Exception::Code::TooFewCorrespondences), "too few correspondences");
}

} // namespace
} // namespace siftvs
