// Loss beyond the independent kind: the Gilbert-Elliott burst model's statistics against its
// closed-form stationary loss rate and burst length, and scripted outages in the channel (by send
// time, per link, without shifting the other draws).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <utility>
#include <vector>

#include "control/delay_channel.h"
#include "control/delay_model.h"
#include "control/messages.h"
#include "tests/control/stamped_messages.h"

namespace teleopsim::control {
namespace {

// Messages per statistical check, as issue 18 asks; 2 x 10^5 loss draws take ~1 ms.
constexpr int kMessages = 100000;
// Issue 18: loss rate and mean burst length within 5 % of theory.
constexpr double kRelTol = 0.05;
// The 5 % band must hold at least this many standard errors of the estimate (computed below
// from the chain's parameters), so that it is a property of the model, not of a lucky seed.
constexpr double kMinSigmas = 4.0;
// Seeds each statistic is checked over (each one alone must meet the 5 %).
constexpr std::uint64_t kSeeds[] = {1, 2, 3, 4, 5};

// A bursty chain: bad 1/5 of the time in spells of 1/0.4 = 2.5 messages on average.
constexpr double kPGoodToBad = 0.1;
constexpr double kPBadToGood = 0.4;

DelayModelConfig GilbertElliott(double p_gb, double p_bg, double loss_good, double loss_bad) {
  DelayModelConfig c = DelayModelConfig::PaperUplink();
  c.loss_model = LossModel::kGilbertElliott;
  c.ge_p_good_to_bad = p_gb;
  c.ge_p_bad_to_good = p_bg;
  c.ge_loss_good = loss_good;
  c.ge_loss_bad = loss_bad;
  return c;
}

std::vector<bool> Losses(DelayModel model, int n) {
  std::vector<bool> lost(n);
  for (int i = 0; i < n; ++i)
    lost[i] = model.Drop();
  return lost;
}

double Fraction(const std::vector<bool>& lost) {
  int count = 0;
  for (const bool l : lost)
    count += l ? 1 : 0;
  return static_cast<double>(count) / static_cast<double>(lost.size());
}

// Mean length of the runs of consecutive losses and how many runs there were.
std::pair<double, int> MeanBurst(const std::vector<bool>& lost) {
  int bursts = 0, in_bursts = 0;
  for (std::size_t i = 0; i < lost.size(); ++i) {
    if (!lost[i])
      continue;
    ++in_bursts;
    if (i == 0 || !lost[i - 1])
      ++bursts;
  }
  return {static_cast<double>(in_bursts) / bursts, bursts};
}

TEST(GilbertElliott, LossRateAndBurstLengthMatchTheoryWithLosslessGoodAndLossyBad) {
  const double p_gb = kPGoodToBad, p_bg = kPBadToGood;
  // l_g = 0, l_b = 1: a loss is the bad state, so the rate is pi_b and a burst is a bad spell
  const double rate = p_gb / (p_gb + p_bg);  // stationary (p_gb l_b + p_bg l_g) / (p_gb + p_bg)
  const double burst = 1.0 / p_bg;           // bad spells are geometric with parameter p_bg
  // Standard errors. The loss indicators are a two-state chain with second eigenvalue
  // lambda = 1 - p_gb - p_bg, so the mean of n has variance pi (1 - pi) / n (1 + lambda) /
  // (1 - lambda). The burst mean averages ~n pi p_bg geometric lengths of sd sqrt(1 - p) / p.
  const double lambda = 1.0 - p_gb - p_bg;
  const double rate_se =
      std::sqrt(rate * (1.0 - rate) / kMessages * (1.0 + lambda) / (1.0 - lambda));
  const double burst_se = std::sqrt(1.0 - p_bg) / p_bg / std::sqrt(kMessages * rate * p_bg);
  ASSERT_GE(kRelTol * rate, kMinSigmas * rate_se) << "5 % is " << kRelTol * rate / rate_se << " sd";
  ASSERT_GE(kRelTol * burst, kMinSigmas * burst_se) << "5 % is " << kRelTol * burst / burst_se;
  for (const std::uint64_t seed : kSeeds) {
    const std::vector<bool> lost =
        Losses(DelayModel(GilbertElliott(p_gb, p_bg, 0.0, 1.0), seed), kMessages);
    EXPECT_NEAR(Fraction(lost), rate, kRelTol * rate) << "seed " << seed;
    const auto [mean_burst, bursts] = MeanBurst(lost);
    EXPECT_NEAR(mean_burst, burst, kRelTol * burst)
        << "seed " << seed << ", " << bursts << " bursts";
  }
}

TEST(GilbertElliott, LossRateMatchesTheStationaryFormulaWithLossInBothStates) {
  const double p_gb = kPGoodToBad, p_bg = kPBadToGood, l_g = 0.02, l_b = 0.6;
  const double pi_b = p_gb / (p_gb + p_bg);
  const double rate = (p_gb * l_b + p_bg * l_g) / (p_gb + p_bg);
  // Variance of one indicator = the within-state binomial part (independent between messages)
  // plus the state part pi_b (1 - pi_b) (l_b - l_g)^2, which is correlated as the chain is.
  const double lambda = 1.0 - p_gb - p_bg;
  const double within = (1.0 - pi_b) * l_g * (1.0 - l_g) + pi_b * l_b * (1.0 - l_b);
  const double between = pi_b * (1.0 - pi_b) * (l_b - l_g) * (l_b - l_g);
  const double rate_se =
      std::sqrt((within + between * (1.0 + lambda) / (1.0 - lambda)) / kMessages);
  ASSERT_GE(kRelTol * rate, kMinSigmas * rate_se) << "5 % is " << kRelTol * rate / rate_se << " sd";
  for (const std::uint64_t seed : kSeeds) {
    const double measured =
        Fraction(Losses(DelayModel(GilbertElliott(p_gb, p_bg, l_g, l_b), seed), kMessages));
    EXPECT_NEAR(measured, rate, kRelTol * rate) << "seed " << seed;
  }
}

TEST(GilbertElliott, StartsGoodAndStaysThereWithoutTransitions) {
  // p_gb = 0: the chain never leaves the good state, so only l_g loses
  EXPECT_EQ(Fraction(Losses(DelayModel(GilbertElliott(0.0, 0.5, 0.0, 1.0), 3), 1000)), 0.0);
  // p_gb = 1, p_bg = 0: the first message is sent in good, every later one in bad
  const std::vector<bool> lost = Losses(DelayModel(GilbertElliott(1.0, 0.0, 0.0, 1.0), 3), 1000);
  EXPECT_FALSE(lost[0]);
  EXPECT_EQ(Fraction(lost), 999.0 / 1000.0);
}

TEST(GilbertElliott, DoesNotChangeTheDelaySequence) {
  DelayModel reference(DelayModelConfig::PaperDownlink(), 9);
  DelayModelConfig bursty = GilbertElliott(kPGoodToBad, kPBadToGood, 0.0, 1.0);
  bursty.kind = DelayKind::kGev;
  DelayModel model(bursty, 9);
  for (int i = 0; i < 1000; ++i) {
    ASSERT_EQ(model.Sample(), reference.Sample()) << "draw " << i;
    model.Drop();
  }
}

TEST(GilbertElliott, BernoulliIgnoresTheChainsKeys) {
  DelayModelConfig plain = DelayModelConfig::PaperUplink();
  plain.loss_probability = 0.2;
  DelayModelConfig with_keys = GilbertElliott(0.3, 0.1, 0.5, 0.9);
  with_keys.loss_model = LossModel::kBernoulli;
  with_keys.loss_probability = 0.2;
  EXPECT_EQ(Losses(DelayModel(with_keys, 4), 10000), Losses(DelayModel(plain, 4), 10000));
}

TEST(LossConfig, RejectsUnusableValues) {
  for (const auto& bad : {GilbertElliott(-0.1, 0.5, 0.0, 1.0), GilbertElliott(0.1, 1.5, 0.0, 1.0),
                          GilbertElliott(0.1, 0.5, NAN, 1.0), GilbertElliott(0.1, 0.5, 0.0, 2.0)}) {
    EXPECT_THROW(DelayModel(bad, 1), std::invalid_argument);
  }
  for (const Outage& o : {Outage{-1.0, 1.0}, Outage{1.0, 0.0}, Outage{1.0, -1.0},
                          Outage{INFINITY, 1.0}, Outage{1.0, NAN}}) {
    DelayModelConfig c = DelayModelConfig::PaperUplink();
    c.outages = {o};
    EXPECT_THROW(DelayModel(c, 1), std::invalid_argument) << o.start_s << " " << o.duration_s;
  }
}

TEST(Outage, CoversItsSendTimesHalfOpen) {
  DelayModelConfig c = DelayModelConfig::PaperUplink();
  c.outages = {{.start_s = 5.0, .duration_s = 2.0},
               {.start_s = 1.0, .duration_s = 0.5},
               {.start_s = 5.5, .duration_s = 2.0}};  // unsorted, the last two overlap
  const DelayModel model(c, 1);
  EXPECT_FALSE(model.InOutage(0.0));
  EXPECT_FALSE(model.InOutage(std::nextafter(1.0, 0.0)));
  EXPECT_TRUE(model.InOutage(1.0));
  EXPECT_TRUE(model.InOutage(std::nextafter(1.5, 0.0)));
  EXPECT_FALSE(model.InOutage(1.5));
  EXPECT_TRUE(model.InOutage(6.9));
  EXPECT_TRUE(model.InOutage(7.4));
  EXPECT_FALSE(model.InOutage(7.5));
  EXPECT_FALSE(DelayModel(DelayModelConfig::PaperUplink(), 1).InOutage(1.0));
}

using test::MakeCommand;
using test::MakeFrame;

// Sends k / 30 s for k < 150 on both links (constant delays) and reports, per message, whether
// it was delivered: the current message right after its arrival has its stamp.
struct Links {
  std::vector<bool> downlink, uplink;
};
Links DeliveredOnBothLinks(const DelayModelConfig& down, const DelayModelConfig& up) {
  DelayChannel<StateFrame> downlink(DelayModel(down, 1));
  DelayChannel<Command> uplink(DelayModel(up, 1));
  Links out;
  for (int k = 0; k < 150; ++k) {
    const double t = k / 30.0;
    downlink.Send(MakeFrame(t), t);
    uplink.Send(MakeCommand(t), t);
    const StateFrame* frame = downlink.Receive(t + down.constant_s);
    const Command* command = uplink.Receive(t + up.constant_s);
    out.downlink.push_back(frame != nullptr && frame->stamp == t);
    out.uplink.push_back(command != nullptr && command->stamp == t);
  }
  return out;
}

TEST(OutageChannel, LosesExactlyTheMessagesSentInTheWindowOnItsOwnLink) {
  DelayModelConfig down = DelayModelConfig::PaperUplink();
  down.constant_s = 0.2;
  down.outages = {{.start_s = 1.0, .duration_s = 0.5}};  // k in [30, 45)
  DelayModelConfig up = DelayModelConfig::PaperUplink();
  up.outages = {{.start_s = 3.0, .duration_s = 1.0}};  // k in [90, 120)
  const Links links = DeliveredOnBothLinks(down, up);
  for (int k = 0; k < 150; ++k) {
    EXPECT_EQ(links.downlink[k], !(k >= 30 && k < 45)) << "downlink message " << k;
    EXPECT_EQ(links.uplink[k], !(k >= 90 && k < 120)) << "uplink message " << k;
  }
}

TEST(OutageChannel, LeavesTheDelayAndLossDrawsOfTheOtherMessagesUnchanged) {
  DelayModelConfig lossy = DelayModelConfig::PaperDownlink();
  lossy.loss_probability = 0.3;
  DelayModelConfig lossy_outage = lossy;
  lossy_outage.outages = {{.start_s = 50.0, .duration_s = 20.0}};
  DelayChannel<StateFrame> reference(DelayModel(lossy, 2));
  DelayChannel<StateFrame> channel(DelayModel(lossy_outage, 2));
  int in_outage = 0;
  // one frame per second, so every frame has arrived half a second later
  for (int k = 1; k <= 200; ++k) {
    const double t = k;
    reference.Send(MakeFrame(t), t);
    channel.Send(MakeFrame(t), t);
    const StateFrame* ref_frame = reference.Receive(t + 0.5);
    const bool ref_delivered = ref_frame != nullptr && ref_frame->stamp == t;
    const StateFrame* frame = channel.Receive(t + 0.5);
    const bool delivered = frame != nullptr && frame->stamp == t;
    if (t >= 50.0 && t < 70.0) {
      EXPECT_FALSE(delivered) << "frame " << k << " is in the outage";
      ++in_outage;
      continue;
    }
    ASSERT_EQ(delivered, ref_delivered) << "frame " << k << ": the loss stream moved";
    if (delivered) {
      EXPECT_EQ(channel.current_transit(), reference.current_transit()) << "frame " << k;
    }
  }
  EXPECT_EQ(in_outage, 20);
}

}  // namespace
}  // namespace teleopsim::control
