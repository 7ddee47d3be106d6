#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "app/config/config_schema.h"

namespace teleopsim::app {

// A user error in a scenario file or a --set argument; the message is meant for the user.
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// One configuration file. Its keys are relative to the table `prefix` ("" = absolute names), so a
// vehicle file read with prefix "vehicle" writes `mass_kg` for "vehicle.mass_kg". A prefixed file
// may not set "<prefix>.file", the key that names such files.
struct ConfigLayer {
  ConfigLayer(std::filesystem::path path, std::string table,
              std::optional<std::string> contents = std::nullopt)
      : file(std::move(path)), prefix(std::move(table)), text(std::move(contents)) {}

  std::filesystem::path file;  // names it in messages; its relative paths resolve against it
  std::string prefix;
  // The file's contents once read; Resolve reads `file` when unset. A layer resolved more than
  // once is read once (Read), so a pipe (`--config <(...)`) or a FIFO works like a file.
  std::optional<std::string> text;

  // Reads `file` whole (at most physics::kMaxInputBytes); throws ConfigError naming the file and
  // the errno text.
  static ConfigLayer Read(const std::filesystem::path& file, std::string prefix);
};

// The effective value of every schema key. Holds its own copy of the schema, so it stays valid
// after the schema it was resolved from is gone.
class Config {
 public:
  // Layers in order: schema defaults, then `file` (if given), then each "key=value" in `sets`.
  // Throws ConfigError with a message naming the source ("FILE: line N:" or
  // "--set key=value:"), the key and the allowed range or choices.
  static Config Resolve(const ConfigSchema& schema,
                        const std::optional<std::filesystem::path>& file,
                        const std::vector<std::string>& sets);
  // Layers in order: schema defaults, each of `layers` (a later file overrides an earlier one),
  // then `sets`. Messages name the full key ("vehicle.mass_kg") also for a prefixed file. Throws
  // std::logic_error on a prefix that is not a table of schema keys.
  static Config Resolve(const ConfigSchema& schema, const std::vector<ConfigLayer>& layers,
                        const std::vector<std::string>& sets);

  // Getters throw std::logic_error on a key not in the schema or of another type: that is a
  // programming error, not a user one.
  bool GetBool(std::string_view key) const;
  std::int64_t GetInt(std::string_view key) const;
  double GetFloat(std::string_view key) const;
  const std::string& GetString(std::string_view key) const;  // kString and kEnum
  // Absolute and lexically normal; empty only when the key is unset (empty default, no override).
  std::filesystem::path GetPath(std::string_view key) const;
  const std::vector<double>& GetFloatList(std::string_view key) const;

  // Every schema key, grouped in TOML tables by dotted prefix in schema order, each line with a
  // trailing "# [unit] help" comment. Resolve() on this text yields an identical Config.
  std::string ToToml() const;
  // One `name = value` line per key in schema order, a path's value replaced by
  // path_value(GetPath(key)) (e.g. a digest of the file's content): what identifies an experiment
  // whatever the paths and comments.
  std::string Canonical(
      const std::function<std::string(const std::filesystem::path&)>& path_value) const;

  bool operator==(const Config& other) const;  // same keys and values

 private:
  explicit Config(const ConfigSchema& schema);
  const ConfigValue& Get(std::string_view key, ConfigType type, ConfigType alt_type) const;
  void Set(const ConfigKey& key, ConfigValue value);

  std::shared_ptr<const ConfigSchema> schema_;
  std::vector<ConfigValue> values_;  // parallel to schema_->keys()
};

// "key=value" for a command's own flag (--speed 20: "run.speed_kmh=20"), checked now as a --set
// of the key is, so a flag accepts exactly the key's values and says so in the key's words:
// "--speed nan: key 'run.speed_kmh' must be in (0, 60] km/h, got nan". Throws ConfigError.
std::string FlagAssignment(const ConfigSchema& schema, std::string_view flag,
                           const std::string& key, std::string_view value);

}  // namespace teleopsim::app
