#include "control/gains_table.h"

#include <toml++/toml.h>

#include <algorithm>
#include <cstdio>
#include <stdexcept>

#include "physics/input_file.h"

namespace teleopsim::control {
namespace {

std::vector<double> Numbers(const toml::table& root, const char* key, const std::string& where) {
  const toml::array* array = root[key].as_array();
  if (array == nullptr || array->empty()) {
    throw std::runtime_error(where + ": key '" + key + "' must be a non-empty array of numbers");
  }
  std::vector<double> out;
  for (const toml::node& n : *array) {
    const auto v = n.value<double>();
    if (!v || !n.is_number()) {
      throw std::runtime_error(where + ": key '" + key + "' must hold numbers only");
    }
    out.push_back(*v);
  }
  return out;
}

}  // namespace

GainsTable::GainsTable(std::string driver, std::string gain, std::vector<double> speeds_kmh,
                       std::vector<double> gains)
    : driver_(std::move(driver)),
      gain_(std::move(gain)),
      speeds_(std::move(speeds_kmh)),
      gains_(std::move(gains)) {
  if (speeds_.empty() || speeds_.size() != gains_.size()) {
    throw std::runtime_error("gains table: 'speeds_kmh' and 'gains' must have the same length");
  }
  for (std::size_t i = 0; i < speeds_.size(); ++i) {
    if (i > 0 && !(speeds_[i] > speeds_[i - 1])) {
      throw std::runtime_error("gains table: 'speeds_kmh' must increase");
    }
    if (!(gains_[i] > 0.0))
      throw std::runtime_error("gains table: every gain must be > 0");
  }
}

GainsTable GainsTable::Load(const std::filesystem::path& file) {
  const std::string where = physics::Printable(file.string(), 200);
  const std::string text = physics::ReadInputFile(file, "gains file");
  toml::table root;
  try {
    root = toml::parse(text, file.string());
  } catch (const toml::parse_error& e) {
    throw std::runtime_error(where + ": line " + std::to_string(e.source().begin.line) + ": " +
                             physics::Printable(e.description(), 200));
  }
  for (const auto& [key, value] : root) {
    const std::string k(key.str());
    if (k != "driver" && k != "gain" && k != "speeds_kmh" && k != "gains") {
      throw std::runtime_error(where + ": unknown key '" + physics::Printable(k) + "'");
    }
  }
  const auto driver = root["driver"].value<std::string>();
  const auto gain = root["gain"].value<std::string>();
  if (!driver || !gain)
    throw std::runtime_error(where + ": keys 'driver' and 'gain' are required");
  try {
    return GainsTable(*driver, *gain, Numbers(root, "speeds_kmh", where),
                      Numbers(root, "gains", where));
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(where + ": " + e.what());
  }
}

double GainsTable::At(double speed_kmh) const {
  if (speed_kmh <= speeds_.front())
    return gains_.front();
  if (speed_kmh >= speeds_.back())
    return gains_.back();
  const auto i = static_cast<std::size_t>(
      std::upper_bound(speeds_.begin(), speeds_.end(), speed_kmh) - speeds_.begin());
  const double t = (speed_kmh - speeds_[i - 1]) / (speeds_[i] - speeds_[i - 1]);
  return gains_[i - 1] + t * (gains_[i] - gains_[i - 1]);
}

std::string GainsTable::ToToml(const std::string& comment) const {
  std::string out = "# " + comment + "\n";
  out += "driver = \"" + driver_ + "\"\ngain = \"" + gain_ + "\"\n";
  auto list = [](const std::vector<double>& values) {
    std::string s = "[";
    char buffer[32];
    for (std::size_t i = 0; i < values.size(); ++i) {
      std::snprintf(buffer, sizeof buffer, "%s%.6g", i ? ", " : "", values[i]);
      s += buffer;
    }
    return s + "]";
  };
  out += "speeds_kmh = " + list(speeds_) + "\n";
  out += "gains = " + list(gains_) + "\n";
  return out;
}

}  // namespace teleopsim::control
