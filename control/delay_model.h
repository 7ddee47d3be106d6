#pragma once

#include <cstdint>
#include <filesystem>
#include <random>
#include <vector>

namespace teleopsim::control {

// One-way network transit delays (docs/design.md section 5, paper sections II-A and III):
// constant, GEV (the paper's downlink) or replayed from a measured trace, with optional
// independent loss.

enum class DelayKind { kConstant, kGev, kTrace };

struct DelayModelConfig {
  DelayKind kind = DelayKind::kConstant;
  double constant_s = 0.060;  // kConstant: the delay, s (paper uplink tau1 = 0.060)
  double xi = 0.29;           // kGev: shape, > 0 so the support is bounded below (paper 0.29)
  double mu_s = 0.200;        // kGev: location, s (paper 0.200)
  double sigma_s = 0.009;     // kGev: scale, s (paper 0.009)
  double truncate_s = 0.300;  // kGev: draws above are redrawn, s (paper range ends at 0.300)
  // kTrace: the delays, s, replayed in order; read once (LoadDelayTrace) by whoever builds the
  // config, so a model made twice (validation, then the run) never reads its file twice
  std::vector<double> trace;
  double loss_probability = 0.0;  // each message independently dropped, [0, 1] (0 typ)
  double scale = 1.0;  // multiplies every delay, truncation included, > 0 (1 typ; 0.5-2 in sweeps)

  static DelayModelConfig PaperDownlink();  // GEV(0.29, 0.200 s, 0.009 s) truncated at 0.300 s
  static DelayModelConfig PaperUplink();    // constant 0.060 s
};

// Maps 64 random bits to a uniform strictly inside (0, 1): ((bits >> 11) + 0.5) * 2^-53. Written
// out instead of std::uniform_real_distribution, whose algorithm the standard leaves open.
double OpenUnitUniform(std::uint64_t bits);

// Distribution of DelayModel::Sample() for a GEV config, scale included (x in s). GevCdf is the
// untruncated F(x); TruncatedGevCdf is F(x) / F(truncate); GevDensity is the truncated density,
// 1/s. Throw std::invalid_argument for the configs DelayModel rejects.
double GevCdf(const DelayModelConfig& config, double x);
double TruncatedGevCdf(const DelayModelConfig& config, double x);
double GevDensity(const DelayModelConfig& config, double x);

// Reads a delay trace: one delay in s per line; blank lines, '#' comments and one `delay_s` header
// before the first delay are skipped. Throws std::runtime_error "<file>:<line>: ..." for a
// non-numeric, non-finite or negative delay, and "<file>: ..." if it cannot be read (with the
// errno text), is larger than physics::kMaxInputBytes or is empty.
std::vector<double> LoadDelayTrace(const std::filesystem::path& file);

// Draws per-message delays and losses; holds no time of its own.
// | rate   | per sent message, from the channel's Send (30 Hz on both links)   |
// | input  | none                                                              |
// | state  | delay RNG, loss RNG (mt19937_64 each), the trace and its position |
// | output | Sample(): transit delay, s; Drop(): whether the message is lost   |
// Delays and losses use separate streams, so enabling loss leaves the delay sequence unchanged.
// Results depend only on the config and seed (mt19937_64's sequence is fixed by the standard;
// std::log and std::pow come from the C library).
class DelayModel {
 public:
  // Throws std::invalid_argument for an unusable config (kTrace with an empty trace included).
  DelayModel(const DelayModelConfig& config, std::uint64_t seed);

  double Sample();
  bool Drop();

  const DelayModelConfig& config() const { return config_; }

 private:
  double DrawGev();

  DelayModelConfig config_;
  std::mt19937_64 delay_rng_;
  std::mt19937_64 loss_rng_;
  std::size_t trace_next_ = 0;  // index of the next trace delay to replay
};

}  // namespace teleopsim::control
