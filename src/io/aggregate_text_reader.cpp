#include "io/aggregate_text_reader.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string_view>

#include "core/error.hpp"

namespace dustagg::io {

namespace {
std::string location(const std::string& file, std::size_t line) {
  std::string s = file;
  if (line > 0) {
    s += ':';
    s += std::to_string(line);
  }
  return s;
}
}  // namespace

AggregateFileError::AggregateFileError(std::string file, std::size_t line, const std::string& message)
    : std::runtime_error(location(file, line) + ": " + message),
      file_(std::move(file)),
      line_(line) {}

namespace {

bool is_separator(char c) { return c == ' ' || c == '\t' || c == ',' || c == '\r' || c == '\f' || c == '\v'; }

std::vector<std::string_view> split(std::string_view s) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && is_separator(s[i])) ++i;
    const std::size_t b = i;
    while (i < s.size() && !is_separator(s[i])) ++i;
    if (i > b) out.push_back(s.substr(b, i - b));
  }
  return out;
}

std::optional<double> parse_number(std::string_view t) {
  if (!t.empty() && t.front() == '+') t.remove_prefix(1);
  double v = 0.0;
  const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  if (ec != std::errc() || ptr != t.data() + t.size() || t.empty()) return std::nullopt;
  return v;
}

std::string lower(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}

std::string_view trim_left(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  return s;
}

// Index of x, y, z, r among the names, or -1 for each one missing.
std::array<int, 4> find_xyzr(const std::vector<std::string>& names) {
  std::array<int, 4> idx{-1, -1, -1, -1};
  for (std::size_t c = 0; c < names.size(); ++c) {
    const std::string n = lower(names[c]);
    const int k = n == "x" ? 0 : n == "y" ? 1 : n == "z" ? 2 : (n == "r" || n == "radius") ? 3 : -1;
    if (k >= 0 && idx[static_cast<std::size_t>(k)] < 0) idx[static_cast<std::size_t>(k)] = static_cast<int>(c);
  }
  return idx;
}

bool names_all(const std::array<int, 4>& idx) {
  return std::all_of(idx.begin(), idx.end(), [](int i) { return i >= 0; });
}

// dustagg's header: "# x y z r ..." as the first line, names only (letters,
// digits, '_'), x, y, z and r among them. Any other '#' line is a comment,
// even one that mentions x, y, z and r in prose.
bool is_column_header(std::string_view text) {
  std::vector<std::string> names;
  for (auto t : split(text)) {
    if (!std::all_of(t.begin(), t.end(), [](unsigned char c) { return std::isalnum(c) || c == '_'; })) return false;
    names.emplace_back(t);
  }
  return names_all(find_xyzr(names));
}

}  // namespace

AggregateText parse_aggregate_text(std::istream& in, const std::string& name) {
  AggregateText out;
  std::array<std::size_t, 4> col{0, 1, 2, 3};  // positions of x y z r
  std::size_t n_columns = 0;           // 0: not yet known
  std::size_t header_line = 0;
  bool seen_data = false;
  bool first_line = true;  // no non-blank line seen yet
  static const char* const kXyzr[4] = {"x", "y", "z", "r"};

  const auto set_header = [&](std::vector<std::string> names, std::size_t line) {
    for (std::size_t a = 0; a < names.size(); ++a)
      for (std::size_t b = a + 1; b < names.size(); ++b)
        if (names[a] == names[b]) throw AggregateFileError(name, line, "header names column '" + names[a] + "' twice");
    const auto idx = find_xyzr(names);
    const bool none = std::all_of(idx.begin(), idx.end(), [](int i) { return i < 0; });
    if (names_all(idx)) {
      for (std::size_t k = 0; k < 4; ++k) col[k] = static_cast<std::size_t>(idx[k]);
    } else if (!none) {
      std::string missing;
      for (int k = 0; k < 4; ++k)
        if (idx[static_cast<std::size_t>(k)] < 0) missing += std::string(missing.empty() ? "" : ", ") + kXyzr[k];
      throw AggregateFileError(name, line, "header has no column named " + missing + " (needs x, y, z, r)");
    } else if (names.size() < 4) {
      throw AggregateFileError(name, line, "header line names " + std::to_string(names.size()) +
                                               " columns; need at least 4 (x y z r)");
    }
    out.columns = std::move(names);
    out.has_header = true;
    n_columns = out.columns.size();
    header_line = line;
  };

  std::string raw;
  std::size_t line_no = 0;
  while (std::getline(in, raw)) {
    ++line_no;
    const std::string_view line = trim_left(raw);
    const auto tokens_all = split(line);
    if (tokens_all.empty()) continue;  // blank
    if (line.front() == '#') {
      if (first_line && is_column_header(line.substr(1))) {
        std::vector<std::string> names;
        for (auto t : split(line.substr(1))) names.emplace_back(t);
        set_header(std::move(names), line_no);
      }
      first_line = false;
      continue;  // comment
    }
    std::vector<double> row;
    row.reserve(tokens_all.size());
    std::optional<std::size_t> bad;
    for (std::size_t c = 0; c < tokens_all.size(); ++c) {
      const auto v = parse_number(tokens_all[c]);
      if (!v) {
        bad = c;
        break;
      }
      row.push_back(*v);
    }
    first_line = false;
    if (bad && !seen_data && !out.has_header) {  // the optional header line of a foreign file
      std::vector<std::string> names;
      for (auto t : tokens_all) names.emplace_back(t);
      set_header(std::move(names), line_no);
      continue;
    }
    if (bad) {
      const std::size_t c = *bad;
      const std::string col_name = c < out.columns.size() ? " ('" + out.columns[c] + "')" : std::string();
      throw AggregateFileError(name, line_no,
                               "column " + std::to_string(c + 1) + col_name + ": '" + std::string(tokens_all[c]) +
                                   "' is not a number");
    }
    if (n_columns == 0) {
      if (row.size() < 4)
        throw AggregateFileError(name, line_no, "found " + std::to_string(row.size()) +
                                                    " columns; need at least 4 (x y z r)");
      n_columns = row.size();
      out.columns = {"x", "y", "z", "r"};
      for (std::size_t c = 4; c < n_columns; ++c) out.columns.push_back("col" + std::to_string(c + 1));
    }
    if (row.size() != n_columns) {
      const std::string where = header_line > 0 ? " (header at line " + std::to_string(header_line) + ")"
                                                 : " (as on the first data line)";
      throw AggregateFileError(name, line_no,
                               std::string(row.size() < n_columns ? "missing columns: " : "extra columns: ") +
                                   "expected " + std::to_string(n_columns) + " values" + where + ", found " +
                                   std::to_string(row.size()));
    }
    if (out.values.empty()) out.values.resize(n_columns);
    const auto column_label = [&](std::size_t c) {
      return "column " + std::to_string(c + 1) + " ('" + out.columns[c] + "')";
    };
    for (std::size_t k = 0; k < 3; ++k) {
      const std::size_t c = col[k];
      if (!std::isfinite(row[c]))
        throw AggregateFileError(name, line_no,
                                 column_label(c) + ": position " + std::string(tokens_all[c]) + " is not finite");
    }
    const double r = row[col[3]];
    if (!(r > 0.0) || !std::isfinite(r))
      throw AggregateFileError(name, line_no,
                               column_label(col[3]) + ": radius " + std::string(tokens_all[col[3]]) +
                                   " must be finite and > 0");
    for (std::size_t c = 0; c < n_columns; ++c) out.values[c].push_back(row[c]);
    out.x.push_back({row[col[0]], row[col[1]], row[col[2]]});
    out.r.push_back(r);
    out.line.push_back(line_no);
    seen_data = true;
  }
  if (in.bad()) throw AggregateFileError(name, line_no, "read error");
  if (out.x.empty())
    throw AggregateFileError(name, 0, line_no == 0 ? "file is empty: no spheres"
                                                   : "no spheres: the file has only comments, blank lines or a header");
  return out;
}

AggregateText read_aggregate_text(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw AggregateFileError(path, 0, "is a directory, not a file");
  std::ifstream in(path);
  if (!in) throw AggregateFileError(path, 0, "cannot open file");
  return parse_aggregate_text(in, path);
}

double finite_value(const AggregateText& t, const std::string& path, const char* name, std::size_t i) {
  const auto c = std::find(t.columns.begin(), t.columns.end(), name);
  if (c == t.columns.end()) throw AggregateFileError(path, 1, std::string("column '") + name + "' missing");
  const double v = t.values[static_cast<std::size_t>(c - t.columns.begin())][i];
  if (!std::isfinite(v))
    throw AggregateFileError(path, t.line[i], std::string("column '") + name + "': " + number_text(v) +
                                                  " is not a finite number");
  return v;
}

}  // namespace dustagg::io
