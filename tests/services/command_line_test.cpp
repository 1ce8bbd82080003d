// The command-line conventions (issue 18 item 6), in one process: values checked against their
// kind and range with a message naming the flag, --help and --version as information, the
// common flags a binary offers and the one robot range.
#include "service/command_line.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "service/options.hpp"

namespace gridgaze::service {
namespace {

// argv of `args` (argv[0] "prog"), kept alive as long as the struct.
struct Argv {
  explicit Argv(std::vector<std::string> args) : strings(std::move(args)) {
    strings.insert(strings.begin(), "prog");
    for (std::string& s : strings) {
      pointers.push_back(s.data());
    }
  }
  int argc() const { return static_cast<int>(pointers.size()); }
  char** argv() { return pointers.data(); }
  std::vector<std::string> strings;
  std::vector<char*> pointers;
};

CommandLineSpec spec() {
  CommandLineSpec s;
  s.program = "prog";
  s.flags = {{"seconds", true, "how long"}, {"fast", false, "hurry"}};
  s.maxPositional = 1;
  return s;
}

std::string usageMessage(std::vector<std::string> args) {
  Argv a(std::move(args));
  try {
    (void)parseCommandLine(a.argc(), a.argv(), spec());
  } catch (const UsageError& e) {
    return e.what();
  }
  return "";
}

TEST(CommandLine, NumbersAreFiniteAndInTheirRange) {
  EXPECT_DOUBLE_EQ(parseNumberArgument("seconds", "2.5", 0.0, 10.0), 2.5);
  EXPECT_DOUBLE_EQ(parseNumberArgument("offset", "+0.2", -1.0, 1.0), 0.2);
  EXPECT_DOUBLE_EQ(parseNumberArgument("offset", "-1e-1", -1.0, 1.0), -0.1);
  for (const std::string bad : {"nan", "inf", "-inf", "1e999", "", "2s", " 2", "0x10", "11"}) {
    EXPECT_THROW((void)parseNumberArgument("seconds", bad, 0.0, 10.0), UsageError) << bad;
  }
  try {
    (void)parseNumberArgument("seconds", "nan", 0.0, 10.0);
  } catch (const UsageError& e) {
    EXPECT_STREQ(e.what(), "--seconds: expected a finite number in [0, 10], got 'nan'");
  }
  try {
    (void)parseNumberArgument("seconds", "-1", 0.0, std::numeric_limits<double>::max());
  } catch (const UsageError& e) {
    EXPECT_STREQ(e.what(), "--seconds: expected a finite number in [0, inf), got '-1'");
  }
}

TEST(CommandLine, IntegersRefuseFractionsExponentsAndTheirRange) {
  EXPECT_EQ(parseIntegerArgument("seed", "42", 0, 100), 42);
  for (const std::string bad : {"1.5", "1e3", "-1", "101", "", "4 ", "x"}) {
    EXPECT_THROW((void)parseIntegerArgument("seed", bad, 0, 100), UsageError) << bad;
  }
  try {
    (void)parseIntegerArgument("robot", "17", 1, 16);
  } catch (const UsageError& e) {
    EXPECT_STREQ(e.what(), "--robot: expected an integer in [1, 16], got '17'");
  }
}

TEST(CommandLine, FlagsSwitchesAndPositionalArguments) {
  Argv a({"--seconds", "3", "--fast", "run"});
  const Arguments parsed = parseCommandLine(a.argc(), a.argv(), spec());
  EXPECT_DOUBLE_EQ(parsed.number("seconds", 0.0, 0.0, 10.0), 3.0);
  EXPECT_TRUE(parsed.has("fast"));
  ASSERT_EQ(parsed.positional().size(), 1U);
  EXPECT_EQ(parsed.positional()[0], "run");
  EXPECT_DOUBLE_EQ(parsed.number("absent", 7.0), 7.0);

  Argv b({"--seconds=4"});
  EXPECT_DOUBLE_EQ(parseCommandLine(b.argc(), b.argv(), spec()).number("seconds", 0.0), 4.0);

  EXPECT_NE(usageMessage({"--nope"}).find("unknown option '--nope'"), std::string::npos);
  EXPECT_NE(usageMessage({"--seconds"}).find("'--seconds' needs a value"), std::string::npos);
  EXPECT_NE(usageMessage({"--fast=1"}).find("takes no value"), std::string::npos);
  EXPECT_NE(usageMessage({"a", "b"}).find("unexpected argument 'b'"), std::string::npos);
}

TEST(CommandLine, HelpAndVersionAreInformationNotErrors) {
  Argv help({"--seconds", "nan", "--help"});
  try {
    (void)parseCommandLine(help.argc(), help.argv(), spec());
    FAIL() << "--help did not stop the parse";
  } catch (const InformationRequested& e) {
    const std::string text = e.what();
    EXPECT_EQ(text.rfind("usage: prog [options]\n", 0), 0U) << text;
    EXPECT_NE(text.find("--seconds VALUE"), std::string::npos) << text;
    EXPECT_NE(text.find("--version"), std::string::npos) << text;
  }
  Argv version({"--version"});
  try {
    (void)parseCommandLine(version.argc(), version.argv(), spec());
    FAIL() << "--version did not stop the parse";
  } catch (const InformationRequested& e) {
    EXPECT_EQ(std::string(e.what()), versionText("prog") + "\n");
    EXPECT_NE(versionText("prog").find("(gridgaze) "), std::string::npos);
  }
}

TEST(CommandLine, ServicesOfferOnlyTheCommonFlagsTheyUse) {
  Argv robot({"--robot", "3", "--team", "7", "--domain", "12"});
  const ServiceOptions parsed = parseServiceOptions(robot.argc(), robot.argv(), "prog", {});
  EXPECT_EQ(parsed.robot, 3);
  EXPECT_EQ(parsed.team, 7);
  EXPECT_EQ(parsed.domain, 12U);

  Argv team({"--robot", "3"});
  EXPECT_THROW(
      (void)parseServiceOptions(team.argc(), team.argv(), "prog", {},
                                {.team = true, .robot = false, .config = false, .domain = true}),
      UsageError);
  for (const std::vector<std::string>& bad :
       std::vector<std::vector<std::string>>{{"--robot", "0"},
                                             {"--robot", "17"},
                                             {"--team", "100"},
                                             {"--domain", "231"},
                                             {"--robot", "2.0"}}) {
    Argv a(bad);
    EXPECT_THROW((void)parseServiceOptions(a.argc(), a.argv(), "prog", {}), UsageError)
        << bad[0] << " " << bad[1];
  }
}

}  // namespace
}  // namespace gridgaze::service
