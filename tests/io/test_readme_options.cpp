// The README's command-line sections against the executable: every option
// that `dustagg <command> --help` lists is named in that command's section
// (### `dustagg <command>`), so that an option added without its
// documentation fails here.
#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>

#include "support/file_bytes.hpp"
#include "support/run_command.hpp"

namespace dustagg {
namespace {

std::string readme_section(const std::string& command) {
  const std::string text = testing::read_bytes(std::string(DUSTAGG_SOURCE_DIR) + "/README.md");
  const std::string head = "### `dustagg " + command + "`";
  const auto begin = text.find(head);
  if (begin == std::string::npos) return {};
  auto end = std::min(text.find("\n### ", begin + 1), text.find("\n## ", begin + 1));
  return text.substr(begin, end == std::string::npos ? std::string::npos : end - begin);
}

std::set<std::string> help_options(const std::string& command) {
  const auto r = testing::run_dustagg(command + " --help");
  EXPECT_EQ(r.rc, 0) << r.out;
  std::set<std::string> options;
  const std::regex option_re(R"(^\s+(?:-\w,)?(--[a-z][a-z-]*))");
  std::istringstream lines(r.out);
  for (std::string line; std::getline(lines, line);) {
    std::smatch m;
    if (std::regex_search(line, m, option_re) && m[1] != "--help") options.insert(m[1]);
  }
  return options;
}

class ReadmeOptions : public ::testing::TestWithParam<const char*> {};

TEST_P(ReadmeOptions, EveryOptionOfTheHelpIsInTheCommandsSection) {
  const std::string command = GetParam();
  const std::string section = readme_section(command);
  ASSERT_FALSE(section.empty()) << "README.md has no section ### `dustagg " << command << "`";
  const auto options = help_options(command);
  EXPECT_GE(options.size(), 3u) << "too few options read from the help: the pattern no longer matches it";
  for (const std::string& o : options) {
    const std::regex named(std::regex_replace(o, std::regex("-"), "\\-") + "(?![a-z-])");
    EXPECT_TRUE(std::regex_search(section, named)) << o << " is not in README.md's section of dustagg " << command;
  }
}

INSTANTIATE_TEST_SUITE_P(Commands, ReadmeOptions, ::testing::Values("grow", "library", "metrics", "pair"));

}  // namespace
}  // namespace dustagg
