#include "control/delay_model.h"

#include <charconv>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>

#include "physics/input_file.h"

namespace teleopsim::control {
namespace {

// Below this truncated mass the redraw loop would spin for thousands of draws per sample.
constexpr double kMinTruncatedMass = 1e-3;

constexpr std::uint64_t kGoldenGamma = 0x9E3779B97F4A7C15ULL;

// SplitMix64 finaliser: turns one seed into decorrelated stream seeds. Seeding the two streams
// with seed and seed + 1 instead would make one run's loss stream another run's delay stream.
std::uint64_t SplitMix64(std::uint64_t x) {
  x += kGoldenGamma;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

[[noreturn]] void Invalid(const std::string& message) {
  throw std::invalid_argument("DelayModelConfig: " + message);
}

void ValidateCommon(const DelayModelConfig& c) {
  if (!(c.scale > 0.0) || !std::isfinite(c.scale)) {
    Invalid("scale must be finite and > 0, got " + std::to_string(c.scale));
  }
  if (!(c.loss_probability >= 0.0 && c.loss_probability <= 1.0)) {
    Invalid("loss_probability must be in [0, 1], got " + std::to_string(c.loss_probability));
  }
  for (const auto& [name, p] :
       {std::pair{"ge_p_good_to_bad", c.ge_p_good_to_bad},
        std::pair{"ge_p_bad_to_good", c.ge_p_bad_to_good},
        std::pair{"ge_loss_good", c.ge_loss_good}, std::pair{"ge_loss_bad", c.ge_loss_bad}}) {
    if (!(p >= 0.0 && p <= 1.0)) {
      Invalid(std::string(name) + " must be in [0, 1], got " + std::to_string(p));
    }
  }
  for (const Outage& o : c.outages) {
    if (!(o.start_s >= 0.0) || !std::isfinite(o.start_s)) {
      Invalid("outage start_s must be finite and >= 0, got " + std::to_string(o.start_s));
    }
    if (!(o.duration_s > 0.0) || !std::isfinite(o.duration_s)) {
      Invalid("outage duration_s must be finite and > 0, got " + std::to_string(o.duration_s));
    }
  }
}

// GEV CDF of the unscaled variable, F(y) = exp(-t^(-1/xi)) with t = 1 + xi (y - mu) / sigma.
double UnscaledGevCdf(const DelayModelConfig& c, double y) {
  const double t = 1.0 + c.xi * (y - c.mu_s) / c.sigma_s;
  if (t <= 0.0) {
    return 0.0;
  }
  return std::exp(-std::pow(t, -1.0 / c.xi));
}

void ValidateGev(const DelayModelConfig& c) {
  ValidateCommon(c);
  if (!(c.sigma_s > 0.0) || !std::isfinite(c.sigma_s)) {
    Invalid("sigma_s must be finite and > 0, got " + std::to_string(c.sigma_s));
  }
  // xi <= 0 has an unbounded lower tail, i.e. negative delays.
  if (!(c.xi > 0.0) || !std::isfinite(c.xi)) {
    Invalid("xi must be finite and > 0, got " + std::to_string(c.xi));
  }
  const double lower = c.mu_s - c.sigma_s / c.xi;
  if (!std::isfinite(c.mu_s) || lower < 0.0) {
    Invalid("the GEV lower bound mu_s - sigma_s / xi must be >= 0 s, got " + std::to_string(lower));
  }
  if (std::isnan(c.truncate_s) || UnscaledGevCdf(c, c.truncate_s) < kMinTruncatedMass) {
    Invalid("truncate_s " + std::to_string(c.truncate_s) +
            " s keeps less than 0.1 % of the GEV mass (lower bound " + std::to_string(lower) +
            " s)");
  }
}

std::string_view Trim(std::string_view s) {
  constexpr std::string_view kSpace = " \t\r\n";
  const std::size_t begin = s.find_first_not_of(kSpace);
  if (begin == std::string_view::npos) {
    return {};
  }
  return s.substr(begin, s.find_last_not_of(kSpace) - begin + 1);
}

}  // namespace

DelayModelConfig DelayModelConfig::PaperDownlink() {
  DelayModelConfig c;
  c.kind = DelayKind::kGev;
  return c;
}

DelayModelConfig DelayModelConfig::PaperUplink() {
  DelayModelConfig c;
  c.kind = DelayKind::kConstant;
  return c;
}

double OpenUnitUniform(std::uint64_t bits) {
  return (static_cast<double>(bits >> 11) + 0.5) * 0x1.0p-53;
}

double GevCdf(const DelayModelConfig& config, double x) {
  ValidateGev(config);
  return UnscaledGevCdf(config, x / config.scale);
}

double TruncatedGevCdf(const DelayModelConfig& config, double x) {
  ValidateGev(config);
  const double y = x / config.scale;
  if (y >= config.truncate_s) {
    return 1.0;
  }
  return UnscaledGevCdf(config, y) / UnscaledGevCdf(config, config.truncate_s);
}

double GevDensity(const DelayModelConfig& config, double x) {
  ValidateGev(config);
  const double y = x / config.scale;
  const double t = 1.0 + config.xi * (y - config.mu_s) / config.sigma_s;
  if (t <= 0.0 || y > config.truncate_s) {
    return 0.0;
  }
  // f(y) = t^(-1/xi - 1) exp(-t^(-1/xi)) / sigma; dividing by scale maps it to x = scale * y
  const double s = std::pow(t, -1.0 / config.xi);
  const double f = s / t * std::exp(-s) / config.sigma_s;
  return f / (config.scale * UnscaledGevCdf(config, config.truncate_s));
}

std::vector<double> LoadDelayTrace(const std::filesystem::path& file) {
  std::istringstream in(physics::ReadInputFile(file, "delay trace"));
  std::vector<double> delays;
  std::string line;
  for (int line_number = 1; std::getline(in, line); ++line_number) {
    std::string_view text = line;
    text = Trim(text.substr(0, text.find('#')));
    if (text.empty() || (delays.empty() && text == "delay_s")) {
      continue;
    }
    const std::string where =
        physics::Printable(file.string(), 200) + ":" + std::to_string(line_number) + ": ";
    double delay = 0.0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), delay);
    if (error != std::errc() || end != text.data() + text.size()) {
      throw std::runtime_error(where + "not a delay in seconds: '" + physics::Printable(text) +
                               "'");
    }
    if (!std::isfinite(delay) || delay < 0.0) {
      throw std::runtime_error(where + "delay must be finite and >= 0 s, got " +
                               physics::Printable(text));
    }
    delays.push_back(delay);
  }
  if (delays.empty()) {
    throw std::runtime_error(physics::Printable(file.string(), 200) +
                             ": delay trace has no delays");
  }
  return delays;
}

DelayModel::DelayModel(const DelayModelConfig& config, std::uint64_t seed)
    : config_(config), delay_rng_(SplitMix64(seed)), loss_rng_(SplitMix64(seed + kGoldenGamma)) {
  switch (config_.kind) {
    case DelayKind::kConstant:
      ValidateCommon(config_);
      if (!(config_.constant_s >= 0.0) || !std::isfinite(config_.constant_s)) {
        Invalid("constant_s must be finite and >= 0, got " + std::to_string(config_.constant_s));
      }
      break;
    case DelayKind::kGev:
      ValidateGev(config_);
      break;
    case DelayKind::kTrace:
      ValidateCommon(config_);
      if (config_.trace.empty())
        Invalid("kind trace needs the delays of its trace (LoadDelayTrace)");
      // the seed picks where replay starts so that runs differ while each stays reproducible
      trace_next_ = static_cast<std::size_t>(delay_rng_() % config_.trace.size());
      break;
  }
}

double DelayModel::Sample() {
  double delay = 0.0;
  switch (config_.kind) {
    case DelayKind::kConstant:
      delay = config_.constant_s;
      break;
    case DelayKind::kGev:
      delay = DrawGev();
      break;
    case DelayKind::kTrace:
      delay = config_.trace[trace_next_];
      trace_next_ = (trace_next_ + 1) % config_.trace.size();
      break;
  }
  return config_.scale * delay;
}

bool DelayModel::Drop() {
  if (config_.loss_model == LossModel::kBernoulli) {
    // always draw, so the loss stream's position does not depend on the probability
    return OpenUnitUniform(loss_rng_()) < config_.loss_probability;
  }
  // Gilbert-Elliott: lose in the current state, then one transition; both always drawn
  const bool lost =
      OpenUnitUniform(loss_rng_()) < (ge_bad_ ? config_.ge_loss_bad : config_.ge_loss_good);
  const double leave = ge_bad_ ? config_.ge_p_bad_to_good : config_.ge_p_good_to_bad;
  if (OpenUnitUniform(loss_rng_()) < leave) {
    ge_bad_ = !ge_bad_;
  }
  return lost;
}

bool DelayModel::InOutage(double t_send) const {
  for (const Outage& o : config_.outages) {
    if (t_send >= o.start_s && t_send < o.start_s + o.duration_s) {
      return true;
    }
  }
  return false;
}

double DelayModel::DrawGev() {
  // inverse CDF, redrawing above the truncation (~0.69 % of draws for the paper's downlink)
  for (;;) {
    const double u = OpenUnitUniform(delay_rng_());
    const double x =
        config_.mu_s + config_.sigma_s * (std::pow(-std::log(u), -config_.xi) - 1.0) / config_.xi;
    if (x <= config_.truncate_s) {
      return x;
    }
  }
}

}  // namespace teleopsim::control
