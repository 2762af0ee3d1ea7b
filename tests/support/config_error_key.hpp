#pragma once
// The key a call's ConfigError names, for tests of error messages: "" when
// the call throws none (any other exception propagates and fails the test).
#include <string>

#include "core/error.hpp"

namespace dustagg::test {

template <class F>
std::string config_error_key(F&& call) {
  try {
    call();
  } catch (const ConfigError& e) {
    return e.key();
  }
  return "";
}

}  // namespace dustagg::test
