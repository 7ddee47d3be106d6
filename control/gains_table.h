#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace teleopsim::control {

// A driver gain tuned per speed (assets/gains/*.toml, written by `teleopsim tune`), linearly
// interpolated between the tuned speeds and held constant outside them.
class GainsTable {
 public:
  GainsTable(std::string driver, std::string gain, std::vector<double> speeds_kmh,
             std::vector<double> gains);
  // throws std::runtime_error naming the file and key on a bad table
  static GainsTable Load(const std::filesystem::path& file);

  double At(double speed_kmh) const;
  const std::string& driver() const { return driver_; }
  const std::string& gain() const { return gain_; }
  const std::vector<double>& speeds_kmh() const { return speeds_; }
  const std::vector<double>& gains() const { return gains_; }
  // the table as TOML, with a header comment naming how it was made
  std::string ToToml(const std::string& comment) const;

 private:
  std::string driver_;
  std::string gain_;
  std::vector<double> speeds_;
  std::vector<double> gains_;
};

}  // namespace teleopsim::control
