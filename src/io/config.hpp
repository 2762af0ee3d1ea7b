#pragma once
// Configuration from TOML files plus command-line overrides (`--set key=value`,
// dotted keys such as contact.mu_s). Every key that a reader asks for is
// remembered; reject_unknown() then names any key in the input that nobody
// asked for, with the keys that are known in its table, so that a typo never
// silently falls back to a default.
#include <cstdint>
#include <optional>
#include <set>
#include <string>
#include <string_view>

#include <toml++/toml.h>

namespace dustagg {

class Config {
 public:
  Config() = default;
  static Config from_file(const std::string& path);
  static Config from_string(std::string_view text, const std::string& source = "<string>");

  // "a.b.c=value": value is parsed as a TOML value (numbers, true/false,
  // "quoted strings", [arrays]); a bare word is taken as a string.
  void set(const std::string& assignment);
  // key = value as a string, taken as it is (a path with quotes or backslashes).
  void set_string(const std::string& key, const std::string& value);

  double number(const std::string& key, double fallback);
  std::int64_t integer(const std::string& key, std::int64_t fallback);
  bool boolean(const std::string& key, bool fallback);
  std::string string(const std::string& key, const std::string& fallback);
  std::optional<double> optional_number(const std::string& key);
  bool has(const std::string& key) const;

  // Throws ConfigError for the first key present in the input that was never asked for.
  void reject_unknown() const;

  // The full resolved configuration: everything asked for, with the value
  // used (given or default), as a TOML table. Written into metadata.
  const toml::table& resolved() const { return resolved_; }
  // Every key asked for so far, given or not (the keys a reader knows).
  const std::set<std::string, std::less<>>& asked() const { return asked_; }

 private:
  void put(const std::string& key, toml::node&& v, const std::string& value);  // value: as shown in errors
  const toml::node* find(const std::string& key) const;
  void remember(const std::string& key, const toml::node& value);
  std::string where(const std::string& key) const;

  toml::table table_;
  toml::table resolved_;
  std::set<std::string, std::less<>> asked_;
  std::set<std::string, std::less<>> overridden_;  // keys given by set() or set_string()
  std::string source_ = "<defaults>";
};

}  // namespace dustagg
