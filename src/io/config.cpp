#include "io/config.hpp"

#include <cmath>
#include <sstream>
#include <vector>

#include "core/error.hpp"

namespace dustagg {
namespace {

std::vector<std::string> split_key(const std::string& key) {
  std::vector<std::string> parts;
  std::string cur;
  for (char ch : key) {
    if (ch == '.') {
      parts.push_back(cur);
      cur.clear();
    } else {
      cur += ch;
    }
  }
  parts.push_back(cur);
  return parts;
}

std::string describe(const toml::node& n) {
  std::ostringstream os;
  if (n.is_string()) os << '"' << n.as_string()->get() << '"';
  else if (n.is_table()) os << "(a table)";
  else if (n.is_floating_point()) os << n.as_floating_point()->get();
  else if (n.is_integer()) os << n.as_integer()->get();
  else if (n.is_boolean()) os << (n.as_boolean()->get() ? "true" : "false");
  else if (n.is_array()) os << "(an array)";
  else os << "(a date or time)";
  return os.str();
}

void collect_leaves(const toml::table& t, const std::string& prefix, std::vector<std::string>& out) {
  for (const auto& [k, v] : t) {
    const std::string path = prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
    if (const auto* sub = v.as_table()) collect_leaves(*sub, path, out);
    else out.push_back(path);
  }
}

}  // namespace

Config Config::from_file(const std::string& path) {
  Config c;
  try {
    c.table_ = toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    std::ostringstream os;
    os << path << ":" << e.source().begin.line << ":" << e.source().begin.column << ": " << e.description();
    throw ConfigError("config", os.str());
  }
  c.source_ = path;
  return c;
}

Config Config::from_string(std::string_view text, const std::string& source) {
  Config c;
  try {
    c.table_ = toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    std::ostringstream os;
    os << source << ":" << e.source().begin.line << ": " << e.description();
    throw ConfigError("config", os.str());
  }
  c.source_ = source;
  return c;
}

void Config::set(const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw ConfigError("--set", "\"" + assignment + "\"", "expected key=value, e.g. contact.mu_s=0.2");
  const std::string key = assignment.substr(0, eq);
  const std::string value = assignment.substr(eq + 1);
  toml::table parsed;
  try {
    parsed = toml::parse("v = " + value);
  } catch (const toml::parse_error&) {
    parsed = toml::table{{"v", value}};  // a bare word: a string
  }
  put(key, std::move(*parsed.get("v")), value);
}

void Config::set_string(const std::string& key, const std::string& value) {
  put(key, toml::value<std::string>(value), value);
}

void Config::put(const std::string& key, toml::node&& v, const std::string& value) {
  overridden_.insert(key);
  const auto parts = split_key(key);
  toml::table* t = &table_;
  for (std::size_t k = 0; k + 1 < parts.size(); ++k) {
    auto* node = t->get(parts[k]);
    if (!node) {
      t->insert(parts[k], toml::table{});
      node = t->get(parts[k]);
    }
    if (!node->is_table()) throw ConfigError(key, "\"" + value + "\"", "'" + parts[k] + "' is not a table");
    t = node->as_table();
  }
  t->insert_or_assign(parts.back(), std::move(v));
}

const toml::node* Config::find(const std::string& key) const {
  const auto parts = split_key(key);
  const toml::table* t = &table_;
  for (std::size_t k = 0; k + 1 < parts.size(); ++k) {
    const auto* node = t->get(parts[k]);
    if (!node || !node->is_table()) return nullptr;
    t = node->as_table();
  }
  return t->get(parts.back());
}

bool Config::has(const std::string& key) const { return find(key) != nullptr; }

void Config::remember(const std::string& key, const toml::node& value) {
  asked_.insert(key);
  const auto parts = split_key(key);
  toml::table* t = &resolved_;
  for (std::size_t k = 0; k + 1 < parts.size(); ++k) {
    if (!t->get(parts[k])) t->insert(parts[k], toml::table{});
    t = t->get(parts[k])->as_table();
  }
  t->insert_or_assign(parts.back(), value);
}

double Config::number(const std::string& key, double fallback) {
  const auto* n = find(key);
  double v = fallback;
  if (n) {
    if (n->is_floating_point()) v = n->as_floating_point()->get();
    else if (n->is_integer()) v = static_cast<double>(n->as_integer()->get());
    else throw ConfigError(key, describe(*n), "must be a number");
    if (!std::isfinite(v)) throw ConfigError(key, describe(*n), "must be a finite number");
  }
  remember(key, toml::value<double>(v));
  return v;
}

std::optional<double> Config::optional_number(const std::string& key) {
  if (!find(key)) {
    asked_.insert(key);
    return std::nullopt;
  }
  return number(key, 0.0);
}

std::int64_t Config::integer(const std::string& key, std::int64_t fallback) {
  const auto* n = find(key);
  std::int64_t v = fallback;
  if (n) {
    if (n->is_integer()) v = n->as_integer()->get();
    else if (n->is_floating_point() && std::floor(n->as_floating_point()->get()) == n->as_floating_point()->get() &&
             std::abs(n->as_floating_point()->get()) < 9e15)
      v = static_cast<std::int64_t>(n->as_floating_point()->get());
    else throw ConfigError(key, describe(*n), "must be a whole number");
  }
  remember(key, toml::value<std::int64_t>(v));
  return v;
}

bool Config::boolean(const std::string& key, bool fallback) {
  const auto* n = find(key);
  bool v = fallback;
  if (n) {
    if (!n->is_boolean()) throw ConfigError(key, describe(*n), "must be true or false");
    v = n->as_boolean()->get();
  }
  remember(key, toml::value<bool>(v));
  return v;
}

std::string Config::string(const std::string& key, const std::string& fallback) {
  const auto* n = find(key);
  std::string v = fallback;
  if (n) {
    if (!n->is_string()) throw ConfigError(key, describe(*n), "must be a \"string\"");
    v = n->as_string()->get();
  }
  remember(key, toml::value<std::string>(v));
  return v;
}

// " in FILE" or " in --set": where `key` came from (a value set on the command
// line may be a table, so a key below a set one came from there too).
std::string Config::where(const std::string& key) const {
  for (const auto& k : overridden_)
    if (key == k || (key.size() > k.size() && key.compare(0, k.size(), k) == 0 && key[k.size()] == '.'))
      return " in --set";
  return source_ == "<defaults>" ? "" : " in " + source_;
}

void Config::reject_unknown() const {
  std::vector<std::string> leaves;
  collect_leaves(table_, "", leaves);
  for (const auto& key : leaves) {
    if (asked_.count(key)) continue;
    // list the known keys of the same table
    const auto dot = key.rfind('.');
    const std::string table = dot == std::string::npos ? "" : key.substr(0, dot + 1);
    std::string known;
    for (const auto& a : asked_) {
      if (a.rfind(table, 0) == 0 && a.find('.', table.size()) == std::string::npos) {
        if (!known.empty()) known += ", ";
        known += a;
      }
    }
    throw ConfigError(key, "unknown key" + where(key) +
                               (known.empty() ? "" : "; known keys here: " + known));
  }
}

}  // namespace dustagg
