#pragma once

#include <initializer_list>
#include <string>

#include "app/config/config.h"
#include "app/config/config_schema.h"

namespace teleopsim::app {

// A float configuration key bound to a member of a settings struct S, so one table both
// registers the keys (defaults from a default-constructed S) and reads them back.
template <class S>
struct FloatKey {
  const char* name;  // after the prefix
  double S::*member;
  const char* unit;
  double min;
  double max;
  bool min_exclusive;
  const char* help;
};

template <class S>
void AddFloatKeys(ConfigSchema& schema, const std::string& prefix, const S& defaults,
                  std::initializer_list<FloatKey<S>> keys) {
  for (const FloatKey<S>& k : keys) {
    schema.Add({.name = prefix + k.name,
                .type = ConfigType::kFloat,
                .default_value = defaults.*k.member,
                .unit = k.unit,
                .min = k.min,
                .max = k.max,
                .min_exclusive = k.min_exclusive,
                .help = k.help});
  }
}

template <class S>
void ReadFloatKeys(const Config& config, const std::string& prefix, S* out,
                   std::initializer_list<FloatKey<S>> keys) {
  for (const FloatKey<S>& k : keys)
    out->*k.member = config.GetFloat(prefix + k.name);
}

}  // namespace teleopsim::app
