#pragma once
// Errors a user can act on. A ConfigError names the configuration key, the
// offending value and what is allowed, so a bad input never becomes a silent
// wrong number.
#include <charconv>
#include <limits>
#include <stdexcept>
#include <string>

namespace dustagg {

// A number as an error message shows it: the shortest text that reads back
// as the same double ("1e-07", "-4.7e-12", "nan"), not std::to_string's
// fixed six decimals, which show 1e-7 as "0.000000".
inline std::string number_text(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

class ConfigError : public std::runtime_error {
 public:
  ConfigError(std::string key, std::string value, std::string allowed)
      : std::runtime_error("invalid value for '" + key + "': " + value + " (" + allowed + ")"),
        key_(std::move(key)) {}
  // A problem that is not about one value (e.g. an unknown key).
  explicit ConfigError(const std::string& key, const std::string& message)
      : std::runtime_error("'" + key + "': " + message), key_(key) {}
  const std::string& key() const { return key_; }

 private:
  std::string key_;
};

// Something went wrong while running (a physical situation the code cannot
// handle, e.g. growth that keeps failing to connect).
class RuntimeFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Checks shared by every validate(): throw a ConfigError naming the key.
inline void require_positive(const std::string& key, double v) {
  if (!(v > 0.0) || v == std::numeric_limits<double>::infinity())
    throw ConfigError(key, number_text(v), "must be a finite number > 0");
}
inline void require_non_negative(const std::string& key, double v) {
  if (!(v >= 0.0) || v == std::numeric_limits<double>::infinity())
    throw ConfigError(key, number_text(v), "must be a finite number >= 0");
}

}  // namespace dustagg
