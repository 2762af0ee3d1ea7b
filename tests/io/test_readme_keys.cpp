// The README's table of configuration keys against the readers: every key a
// growth run asks for is in the table, every key in the table is asked for,
// and where the table gives a literal default (a number, true/false, a
// "string") it is the value the readers use. The README is what users read;
// this keeps it true when a key or a default changes.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "io/config.hpp"
#include "io/read_growth_config.hpp"

namespace dustagg {
namespace {

struct Row {
  std::vector<std::string> keys;
  std::string default_text;
};

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(' ');
  const auto e = s.find_last_not_of(' ');
  return b == std::string::npos ? "" : s.substr(b, e - b + 1);
}

// Cells of a markdown table row; "\|" inside a cell is not a separator.
std::vector<std::string> cells(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  for (std::size_t i = 1; i < line.size(); ++i) {  // line[0] is the leading '|'
    if (line[i] == '\\' && i + 1 < line.size() && line[i + 1] == '|') {
      cur += '|';
      ++i;
    } else if (line[i] == '|') {
      out.push_back(trim(cur));
      cur.clear();
    } else {
      cur += line[i];
    }
  }
  return out;
}

std::vector<Row> readme_key_table() {
  std::ifstream in(std::string(DUSTAGG_SOURCE_DIR) + "/README.md");
  EXPECT_TRUE(in.good());
  std::string line;
  while (std::getline(in, line) && line != "| key | unit | default | meaning |") {
  }
  std::getline(in, line);  // |---|...
  std::vector<Row> rows;
  const std::regex key_re("`([A-Za-z_]+\\.[A-Za-z_0-9]+)`");
  while (std::getline(in, line) && !line.empty() && line[0] == '|') {
    const auto c = cells(line);
    if (c.size() < 4) continue;
    Row r;
    for (std::sregex_iterator it(c[0].begin(), c[0].end(), key_re), end; it != end; ++it) r.keys.push_back((*it)[1]);
    r.default_text = c[2];
    rows.push_back(r);
  }
  return rows;
}

// Splits "30, 1, -" over three keys; one text for all keys otherwise.
std::vector<std::string> defaults_per_key(const Row& r) {
  std::vector<std::string> parts;
  std::stringstream ss(r.default_text);
  for (std::string p; std::getline(ss, p, ',');) parts.push_back(trim(p));
  if (parts.size() == r.keys.size()) return parts;
  return std::vector<std::string>(r.keys.size(), r.default_text);
}

TEST(ReadmeKeys, TheKeyTableMatchesTheReaders) {
  Config cfg;
  io::read_growth_config(cfg);
  const auto& asked = cfg.asked();
  const auto rows = readme_key_table();
  ASSERT_GT(rows.size(), 20u) << "the README's key table was not found";
  std::map<std::string, std::string> documented;
  for (const Row& r : rows) {
    const auto d = defaults_per_key(r);
    for (std::size_t k = 0; k < r.keys.size(); ++k) documented[r.keys[k]] = d[k];
  }
  for (const auto& key : asked) EXPECT_TRUE(documented.count(key)) << key << " is read but not in the README's table";
  for (const auto& [key, text] : documented) {
    EXPECT_TRUE(asked.count(key)) << key << " is in the README's table but no reader asks for it";
    const toml::node* n = cfg.resolved().at_path(key).node();
    if (!n) continue;  // a key without a default value (optional)
    if (text == "true" || text == "false") {
      ASSERT_TRUE(n->is_boolean()) << key;
      EXPECT_EQ(n->as_boolean()->get(), text == "true") << key;
    } else if (text.size() >= 2 && text.front() == '"' && text.back() == '"') {
      ASSERT_TRUE(n->is_string()) << key;
      EXPECT_EQ(n->as_string()->get(), text.substr(1, text.size() - 2)) << key;
    } else {
      char* end = nullptr;
      const double v = std::strtod(text.c_str(), &end);
      if (text.empty() || *end != '\0') continue;  // words ("smallest radius", "(rule)", "-")
      ASSERT_TRUE(n->is_number()) << key;
      const double used = n->is_integer() ? static_cast<double>(n->as_integer()->get()) : n->as_floating_point()->get();
      EXPECT_NEAR(used, v, 1e-12 * std::abs(v)) << key << ": README says " << text;
    }
  }
}

}  // namespace
}  // namespace dustagg
