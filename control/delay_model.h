#pragma once

#include <cstdint>
#include <filesystem>
#include <random>
#include <vector>

namespace teleopsim::control {

// One-way network transit delays (docs/design.md section 5, paper sections II-A and III):
// constant, GEV (the paper's downlink) or replayed from a measured trace, with optional loss:
// independent (Bernoulli), bursty (Gilbert-Elliott) and scripted outages.

enum class DelayKind { kConstant, kGev, kTrace };

// kBernoulli: each message lost with loss_probability. kGilbertElliott: a two-state Markov chain,
// good and bad, with a loss probability in each state (Gilbert 1960, Elliott 1963).
enum class LossModel { kBernoulli, kGilbertElliott };

// Every message sent in [start_s, start_s + duration_s) is lost, whatever the loss model.
struct Outage {
  double start_s = 0.0;     // send time the outage begins, s, >= 0
  double duration_s = 1.0;  // s, > 0
};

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
  LossModel loss_model = LossModel::kBernoulli;
  double loss_probability = 0.0;  // kBernoulli: each message independently dropped, [0, 1] (0 typ)
  // kGilbertElliott, per sent message: the chance of leaving the state after it, [0, 1], and the
  // chance of losing it in each state, [0, 1]. The chain starts good. Stationary loss rate
  // (p_gb l_b + p_bg l_g) / (p_gb + p_bg); a bad spell lasts 1 / p_bg messages on average.
  double ge_p_good_to_bad = 0.0;
  double ge_p_bad_to_good = 1.0;
  double ge_loss_good = 0.0;
  double ge_loss_bad = 1.0;
  std::vector<Outage> outages;  // any order, may overlap; by send time, see InOutage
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
// | rate   | per sent message, from the channel's Send (30 Hz on both links)          |
// | input  | InOutage: the message's send time, s (the channel's; the model has none) |
// | state  | delay RNG, loss RNG (mt19937_64 each), the trace and its position,       |
// |        | the Gilbert-Elliott state (good/bad)                                     |
// | output | Sample(): transit delay, s; Drop(): whether the loss model loses it;     |
// |        | InOutage(t): whether a scripted outage covers send time t                |
// Delays and losses use separate streams, so enabling loss leaves the delay sequence unchanged.
// Drop() is called once per sent message: Bernoulli draws one uniform; Gilbert-Elliott draws two,
// the loss in the current state, then the one transition of the chain for this message (so a
// message sent during an outage still steps the chain).
// Results depend only on the config and seed (mt19937_64's sequence is fixed by the standard;
// std::log and std::pow come from the C library).
class DelayModel {
 public:
  // Throws std::invalid_argument for an unusable config (kTrace with an empty trace included).
  DelayModel(const DelayModelConfig& config, std::uint64_t seed);

  double Sample();
  bool Drop();
  bool InOutage(double t_send) const;

  const DelayModelConfig& config() const { return config_; }

 private:
  double DrawGev();

  DelayModelConfig config_;
  std::mt19937_64 delay_rng_;
  std::mt19937_64 loss_rng_;
  std::size_t trace_next_ = 0;  // index of the next trace delay to replay
  bool ge_bad_ = false;         // Gilbert-Elliott: in the bad state
};

}  // namespace teleopsim::control
