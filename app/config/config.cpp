#include "app/config/config.h"

#include <toml++/toml.h>

#include <algorithm>
#include <utility>

#include "app/config/config_text.h"
#include "physics/input_file.h"

namespace teleopsim::app {
namespace {

namespace fs = std::filesystem;
using config_text::Trim;

// Comments in ToToml() line up at this column unless a line is longer.
constexpr std::size_t kMaxCommentColumn = 40;

struct Assignment {
  const ConfigKey* key;
  ConfigValue value;
};

std::string Quote(std::string_view text) {
  return FormatTomlValue(std::string(text));
}

// What a value of this key must look like, for type errors.
std::string Expectation(const ConfigKey& key) {
  const std::string allowed = FormatAllowed(key);
  auto with_range = [&](std::string what) {
    if (!allowed.empty()) {
      what += " in " + allowed;
    }
    if (!key.unit.empty()) {
      what += (allowed.empty() ? " in " : " ") + key.unit;
    }
    return what;
  };
  switch (key.type) {
    case ConfigType::kBool:
      return "a boolean (true or false)";
    case ConfigType::kInt:
      return with_range("an integer");
    case ConfigType::kFloat:
      return with_range("a number");
    case ConfigType::kString:
      return "a string";
    case ConfigType::kPath:
      return "a path string";
    case ConfigType::kFloatList:
      return with_range("an array of numbers");
    case ConfigType::kEnum:
      return "one of " + allowed;
  }
  return "a value";
}

// Optimal string alignment distance, so a swapped pair of letters counts as one typo.
std::size_t EditDistance(std::string_view a, std::string_view b) {
  std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
  for (std::size_t i = 0; i <= a.size(); ++i) {
    d[i][0] = i;
  }
  for (std::size_t j = 0; j <= b.size(); ++j) {
    d[0][j] = j;
  }
  for (std::size_t i = 1; i <= a.size(); ++i) {
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) {
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
      }
    }
  }
  return d[a.size()][b.size()];
}

// `layer_prefix`: the table the keys of the file being read are relative to ("" if absolute).
std::string UnknownKeyMessage(const ConfigSchema& schema, std::string_view name,
                              std::string_view layer_prefix = {}) {
  std::string message = "unknown key '" + std::string(name) + "'";
  // An absolute name (e.g. copied from a resolved file) in a file whose keys are relative.
  if (!layer_prefix.empty() && name.size() > layer_prefix.size() + 1) {
    const std::string_view relative = name.substr(layer_prefix.size() + 1);
    if (schema.Find(relative) != nullptr) {
      const std::string table(layer_prefix);
      const bool inside = relative.substr(0, table.size() + 1) == table + ".";
      return message + " (keys in this file are relative to '" + table + "'" +
             (inside ? ": write '" + std::string(relative.substr(table.size() + 1)) + "')"
                     : "; set '" + std::string(relative) + "' in the scenario file or with --set)");
    }
  }
  const ConfigKey* best = nullptr;
  std::size_t best_distance = 0;
  for (const auto& key : schema.keys()) {
    const std::size_t distance = EditDistance(name, key.name);
    if (best == nullptr || distance < best_distance) {
      best = &key;
      best_distance = distance;
    }
  }
  // Beyond a few edits the "closest" key is usually unrelated and only confuses.
  const std::size_t max_distance = std::max<std::size_t>(2, name.size() / 6);
  if (best != nullptr && best_distance <= max_distance) {
    message += " (did you mean '" + best->name + "'?)";
  }
  message += "; run 'teleopsim config --list' for all keys";
  return message;
}

// First schema key inside table `name`, or nullptr when `name` is not a table of keys.
const ConfigKey* FirstKeyInTable(const ConfigSchema& schema, std::string_view name) {
  for (const auto& key : schema.keys()) {
    if (key.name.size() > name.size() && key.name.compare(0, name.size(), name) == 0 &&
        key.name[name.size()] == '.') {
      return &key;
    }
  }
  return nullptr;
}

// ---- TOML file layer ----

std::string DescribeNode(const toml::node& node) {
  switch (node.type()) {
    case toml::node_type::string:
      return "string " + Quote(node.as_string()->get());
    case toml::node_type::integer:
      return "integer " + std::to_string(node.as_integer()->get());
    case toml::node_type::floating_point:
      return "float " + FormatNumber(node.as_floating_point()->get());
    case toml::node_type::boolean:
      return node.as_boolean()->get() ? "boolean true" : "boolean false";
    case toml::node_type::array:
      return "array";
    case toml::node_type::table:
      return "table";
    case toml::node_type::date:
      return "date";
    case toml::node_type::time:
      return "time";
    case toml::node_type::date_time:
      return "date-time";
    case toml::node_type::none:
      break;
  }
  return "nothing";
}

std::string FilePrefix(const fs::path& file, const toml::node& node) {
  std::string prefix = file.string() + ": ";
  const auto line = node.source().begin.line;
  if (line > 0) {
    prefix += "line " + std::to_string(line) + ": ";
  }
  return prefix;
}

std::optional<double> TomlNumber(const toml::node& node) {
  if (const auto* i = node.as_integer()) {
    return static_cast<double>(i->get());
  }
  if (const auto* f = node.as_floating_point()) {
    return f->get();
  }
  return std::nullopt;
}

// Converts `node` to the key's type. Returns nullopt with `got` set on a type mismatch.
std::optional<ConfigValue> FromToml(const ConfigKey& key, const toml::node& node,
                                    const fs::path& base_dir, std::string& got) {
  got = DescribeNode(node);
  switch (key.type) {
    case ConfigType::kBool:
      if (const auto* b = node.as_boolean()) {
        return b->get();
      }
      break;
    case ConfigType::kInt:
      if (const auto* i = node.as_integer()) {
        return i->get();
      }
      // 1e3 or 2.0 are integral, so accept them for an integer key.
      if (const auto* f = node.as_floating_point()) {
        if (const auto i = config_text::ExactInt64(f->get())) {
          return *i;
        }
      }
      break;
    case ConfigType::kFloat:
      if (const auto v = TomlNumber(node)) {
        return *v;
      }
      break;
    case ConfigType::kString:
    case ConfigType::kEnum:
      if (const auto* s = node.as_string()) {
        return s->get();
      }
      break;
    case ConfigType::kPath:
      if (const auto* s = node.as_string()) {
        return config_text::AbsolutePath(s->get(), base_dir);
      }
      break;
    case ConfigType::kFloatList:
      if (const auto* array = node.as_array()) {
        std::vector<double> list;
        list.reserve(array->size());
        for (std::size_t i = 0; i < array->size(); ++i) {
          const auto v = TomlNumber(*array->get(i));
          if (!v) {
            got = "array with " + DescribeNode(*array->get(i)) + " at index " + std::to_string(i);
            return std::nullopt;
          }
          list.push_back(*v);
        }
        return list;
      }
      break;
  }
  return std::nullopt;
}

struct FileEntry {
  std::string name;
  const toml::node* node;
};

// Table entries in document order, so the first error reported is the first in the file.
std::vector<std::pair<std::string, const toml::node*>> SortedEntries(const toml::table& table) {
  std::vector<std::pair<std::string, const toml::node*>> entries;
  for (auto&& [k, node] : table) {
    entries.emplace_back(std::string(k.str()), &node);
  }
  std::stable_sort(entries.begin(), entries.end(), [](const auto& a, const auto& b) {
    const auto& pa = a.second->source().begin;
    const auto& pb = b.second->source().begin;
    return pa.line != pb.line ? pa.line < pb.line : pa.column < pb.column;
  });
  return entries;
}

// Flattens nested tables and dotted keys into dotted names of schema keys; `prefix` is the name of
// `table`, `layer_prefix` the one of the file's root table.
void CollectEntries(const ConfigSchema& schema, const toml::table& table, const std::string& prefix,
                    const std::string& layer_prefix, const fs::path& file,
                    std::vector<FileEntry>& out) {
  auto unknown = [&](const toml::node& node, std::string_view name) {
    return ConfigError(FilePrefix(file, node) + UnknownKeyMessage(schema, name, layer_prefix));
  };
  for (const auto& [segment, node] : SortedEntries(table)) {
    // A quoted key like "track.file" is one segment, not the dotted schema name.
    if (segment.find('.') != std::string::npos) {
      throw unknown(*node, prefix.empty() ? Quote(segment) : prefix + "." + Quote(segment));
    }
    const std::string name = prefix.empty() ? segment : prefix + "." + segment;
    if (schema.Find(name) != nullptr) {
      out.push_back({name, node});
      continue;
    }
    const ConfigKey* inside = FirstKeyInTable(schema, name);
    if (const auto* sub = node->as_table()) {
      if (inside == nullptr && sub->empty()) {
        throw unknown(*node, name);
      }
      CollectEntries(schema, *sub, name, layer_prefix, file, out);
    } else if (inside != nullptr) {
      throw ConfigError(FilePrefix(file, *node) + "'" + name + "' is a table of keys (e.g. '" +
                        inside->name + "'), got " + DescribeNode(*node));
    } else {
      throw unknown(*node, name);
    }
  }
}

std::vector<Assignment> ReadFileLayer(const ConfigSchema& schema, const ConfigLayer& layer) {
  if (!layer.prefix.empty() && FirstKeyInTable(schema, layer.prefix) == nullptr) {
    throw std::logic_error("Config: layer prefix '" + layer.prefix +
                           "' is not a table of schema keys");
  }
  const fs::path& file = layer.file;
  std::optional<std::string> read;
  if (!layer.text)
    read = ConfigLayer::Read(file, layer.prefix).text;
  const std::string& text = layer.text ? *layer.text : *read;
  toml::table root;
  try {
    root = toml::parse(text, file.string());
  } catch (const toml::parse_error& e) {
    const auto& pos = e.source().begin;
    throw ConfigError(physics::Printable(file.string(), 200) + ": line " +
                      std::to_string(pos.line) + ", column " + std::to_string(pos.column) +
                      ": TOML syntax error: " + physics::Printable(e.description(), 200));
  }
  std::vector<FileEntry> entries;
  CollectEntries(schema, root, layer.prefix, layer.prefix, file, entries);

  const fs::path base_dir = fs::absolute(file).parent_path();
  std::vector<Assignment> assignments;
  for (const auto& entry : entries) {
    const ConfigKey& key = *schema.Find(entry.name);
    const std::string where = FilePrefix(file, *entry.node) + "key '" + key.name + "' ";
    // The file was found through this key, so setting it here could only contradict that.
    if (!layer.prefix.empty() && key.name == layer.prefix + ".file") {
      throw ConfigError(where + "cannot be set in the file it selects; set it in the scenario " +
                        "file or with --set");
    }
    std::string got;
    auto value = FromToml(key, *entry.node, base_dir, got);
    if (!value) {
      throw ConfigError(where + "expects " + Expectation(key) + ", got " + got);
    }
    if (const auto problem = CheckAllowed(key, *value)) {
      throw ConfigError(where + *problem);
    }
    assignments.push_back({&key, std::move(*value)});
  }
  return assignments;
}

// ---- --set layer ----

// `text` as the value of key `name`; `where` starts every message ("--set k=v: ").
Assignment ParseAssignment(const ConfigSchema& schema, const std::string& name,
                           std::string_view text, const std::string& where) {
  const ConfigKey* key = schema.Find(name);
  if (key == nullptr) {
    if (const ConfigKey* inside = FirstKeyInTable(schema, name)) {
      throw ConfigError(where + "'" + name + "' is a table of keys; set one of them, e.g. '" +
                        inside->name + "'");
    }
    throw ConfigError(where + UnknownKeyMessage(schema, name));
  }
  auto value = config_text::ParseValue(*key, text);
  if (!value) {
    throw ConfigError(where + "key '" + name + "' expects " + Expectation(*key) + ", got " +
                      Quote(text));
  }
  if (const auto problem = CheckAllowed(*key, *value)) {
    throw ConfigError(where + "key '" + name + "' " + *problem);
  }
  return {key, std::move(*value)};
}

Assignment ParseSet(const ConfigSchema& schema, const std::string& arg) {
  const std::string where = "--set " + physics::Printable(arg) + ": ";
  const auto eq = arg.find('=');
  if (eq == std::string::npos) {
    throw ConfigError(where + "expected key=value");
  }
  const std::string name(Trim(std::string_view(arg).substr(0, eq)));
  if (name.empty()) {
    throw ConfigError(where + "empty key, expected key=value");
  }
  return ParseAssignment(schema, name, std::string_view(arg).substr(eq + 1), where);
}

}  // namespace

std::string FlagAssignment(const ConfigSchema& schema, std::string_view flag,
                           const std::string& key, std::string_view value) {
  ParseAssignment(schema, key, value, std::string(flag) + " " + physics::Printable(value) + ": ");
  return key + "=" + std::string(value);
}

ConfigLayer ConfigLayer::Read(const fs::path& file, std::string prefix) {
  try {
    const std::string what = prefix.empty() ? "config file" : prefix + " file";
    return {file, std::move(prefix), physics::ReadInputFile(file, what)};
  } catch (const physics::InputFileError& e) {
    throw ConfigError(e.what());
  }
}

Config::Config(const ConfigSchema& schema) : schema_(std::make_shared<const ConfigSchema>(schema)) {
  values_.reserve(schema_->keys().size());
  for (const auto& key : schema_->keys()) {
    values_.push_back(key.default_value);
  }
}

Config Config::Resolve(const ConfigSchema& schema, const std::optional<fs::path>& file,
                       const std::vector<std::string>& sets) {
  std::vector<ConfigLayer> layers;
  if (file) {
    layers.push_back({*file, ""});
  }
  return Resolve(schema, layers, sets);
}

Config Config::Resolve(const ConfigSchema& schema, const std::vector<ConfigLayer>& layers,
                       const std::vector<std::string>& sets) {
  Config config(schema);
  // Parse against the copy so assignment key pointers index into config.schema_.
  const ConfigSchema& own = *config.schema_;
  for (const auto& layer : layers) {
    for (auto& assignment : ReadFileLayer(own, layer)) {
      config.Set(*assignment.key, std::move(assignment.value));
    }
  }
  for (const auto& arg : sets) {
    auto assignment = ParseSet(own, arg);
    config.Set(*assignment.key, std::move(assignment.value));
  }
  return config;
}

void Config::Set(const ConfigKey& key, ConfigValue value) {
  values_[static_cast<std::size_t>(&key - schema_->keys().data())] = std::move(value);
}

const ConfigValue& Config::Get(std::string_view key, ConfigType type, ConfigType alt_type) const {
  const ConfigKey* entry = schema_->Find(key);
  if (entry == nullptr) {
    throw std::logic_error("Config: key '" + std::string(key) + "' is not in the schema");
  }
  if (entry->type != type && entry->type != alt_type) {
    throw std::logic_error("Config: key '" + std::string(key) + "' is " +
                           std::string(ConfigTypeName(entry->type)) + ", not " +
                           std::string(ConfigTypeName(type)));
  }
  return values_[static_cast<std::size_t>(entry - schema_->keys().data())];
}

bool Config::GetBool(std::string_view key) const {
  return std::get<bool>(Get(key, ConfigType::kBool, ConfigType::kBool));
}

std::int64_t Config::GetInt(std::string_view key) const {
  return std::get<std::int64_t>(Get(key, ConfigType::kInt, ConfigType::kInt));
}

double Config::GetFloat(std::string_view key) const {
  return std::get<double>(Get(key, ConfigType::kFloat, ConfigType::kFloat));
}

const std::string& Config::GetString(std::string_view key) const {
  return std::get<std::string>(Get(key, ConfigType::kString, ConfigType::kEnum));
}

fs::path Config::GetPath(std::string_view key) const {
  return fs::path(std::get<std::string>(Get(key, ConfigType::kPath, ConfigType::kPath)));
}

const std::vector<double>& Config::GetFloatList(std::string_view key) const {
  return std::get<std::vector<double>>(Get(key, ConfigType::kFloatList, ConfigType::kFloatList));
}

std::string Config::ToToml() const {
  const auto& keys = schema_->keys();
  // Root keys must precede every table header; tables keep the order their first key appears.
  std::vector<std::pair<std::string, std::vector<std::size_t>>> groups{{"", {}}};
  for (std::size_t i = 0; i < keys.size(); ++i) {
    const auto dot = keys[i].name.rfind('.');
    const std::string table = dot == std::string::npos ? "" : keys[i].name.substr(0, dot);
    auto group =
        std::find_if(groups.begin(), groups.end(), [&](const auto& g) { return g.first == table; });
    if (group == groups.end()) {
      group = groups.emplace(groups.end(), table, std::vector<std::size_t>{});
    }
    group->second.push_back(i);
  }

  std::string out =
      "# teleopsim resolved configuration: the effective value of every key for this run.\n"
      "# Repeat the run by passing this file back with --config.\n";
  for (const auto& [table, members] : groups) {
    if (members.empty()) {
      continue;
    }
    std::vector<std::string> lines;
    std::size_t column = 0;
    for (const std::size_t i : members) {
      const auto dot = keys[i].name.rfind('.');
      const std::string leaf =
          dot == std::string::npos ? keys[i].name : keys[i].name.substr(dot + 1);
      lines.push_back(leaf + " = " + FormatTomlValue(values_[i]));
      column = std::max(column, std::min(lines.back().size(), kMaxCommentColumn));
    }
    out += '\n';
    if (!table.empty()) {
      out += "[" + table + "]\n";
    }
    for (std::size_t m = 0; m < members.size(); ++m) {
      const ConfigKey& key = keys[members[m]];
      std::string comment = key.unit.empty() ? key.help : "[" + key.unit + "] " + key.help;
      out += lines[m];
      if (!Trim(comment).empty()) {
        out.append(column > lines[m].size() ? column - lines[m].size() : 0, ' ');
        out += "  # " + std::string(Trim(comment));
      }
      out += '\n';
    }
  }
  return out;
}

std::string Config::Canonical(const std::function<std::string(const fs::path&)>& path_value) const {
  const auto& keys = schema_->keys();
  std::string out;
  for (std::size_t i = 0; i < keys.size(); ++i) {
    out += keys[i].name + " = ";
    out += keys[i].type == ConfigType::kPath ? path_value(GetPath(keys[i].name))
                                             : FormatTomlValue(values_[i]);
    out += '\n';
  }
  return out;
}

bool Config::operator==(const Config& other) const {
  const auto& a = schema_->keys();
  const auto& b = other.schema_->keys();
  if (a.size() != b.size()) {
    return false;
  }
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i].name != b[i].name || a[i].type != b[i].type) {
      return false;
    }
  }
  return values_ == other.values_;
}

}  // namespace teleopsim::app
