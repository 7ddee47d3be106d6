// Delay models (GEV against its truncated CDF, determinism, loss, traces) and the delay channel
// (arrival times, reordering, ties, prime and flush).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "control/delay_channel.h"
#include "control/delay_model.h"
#include "control/messages.h"
#include "tests/control/stamped_messages.h"
#include "tests/temp_dir_test.h"

namespace teleopsim::control {
namespace {

const std::filesystem::path kData = TELEOPSIM_TEST_DATA_DIR;

// Draws per statistical test; 10^5 takes a few ms.
constexpr int kDraws = 100000;
// Kolmogorov-Smirnov 1 % critical value is kKsCoefficient / sqrt(n) (asymptotic, n large).
// Measured D = 0.0016 for seed 7 against the bound 0.0052.
constexpr double kKsCoefficient = 1.63;
// Paper's GEV: lower bound mu - sigma / xi and F(0.300) (computed to 10 digits: 0.9930585520).
constexpr double kPaperLowerBound = 0.200 - 0.009 / 0.29;
constexpr double kPaperNormaliser = 0.9931;
constexpr double kNormaliserTolerance = 1e-4;  // the 4-digit rounding of kPaperNormaliser
// Binomial fractions over kDraws are checked to 4 standard deviations (a fixed seed passes or
// fails for good; 4 sd leaves room for an unlucky seed after a change to the sampler). Measured:
// tail 0.00669 vs 0.00694 (1 sd), loss 0.10005 vs 0.1 (0.05 sd).
constexpr double kBinomialSigmas = 4.0;
// Pinned samples survive libm differences of a few ulp in log/pow.
constexpr double kPinnedTolerance = 1e-12;
// Transit times are differences of send and arrival times of order 1-10 s: a few ulp.
constexpr double kTimeTolerance = 1e-12;
// The density's trapezoid integral over 10^5 steps and its CDF central difference (h = 1e-7 s)
// measured 9e-13 and 2e-7 relative from the CDF; the bounds leave room for libm differences.
constexpr double kDensityIntegralTolerance = 1e-9;
constexpr double kDensityRelTolerance = 1e-6;

std::vector<double> Draw(DelayModel model, int n) {
  std::vector<double> draws(n);
  for (double& d : draws) {
    d = model.Sample();
  }
  return draws;
}

double BinomialTolerance(double p, int n) {
  return kBinomialSigmas * std::sqrt(p * (1.0 - p) / n);
}

DelayModelConfig Trace(const std::filesystem::path& file) {
  DelayModelConfig config;
  config.kind = DelayKind::kTrace;
  config.trace = LoadDelayTrace(file);
  return config;
}

using test::MakeCommand;
using test::MakeFrame;

// A fresh directory per test for trace files written on the fly.
using TraceFileTest = testing_files::TempDirTest;
using DelayTraceFile = TraceFileTest;
using DelayChannelReorder = TraceFileTest;

TEST(OpenUnitUniform, StaysStrictlyInsideTheUnitInterval) {
  EXPECT_EQ(OpenUnitUniform(0), 0x1.0p-54);
  EXPECT_EQ(OpenUnitUniform(std::numeric_limits<std::uint64_t>::max()), 1.0 - 0x1.0p-54);
  EXPECT_EQ(OpenUnitUniform(std::uint64_t{1} << 63), 0.5 + 0x1.0p-54);
}

TEST(DelayModelConfig, PaperLinks) {
  const DelayModelConfig down = DelayModelConfig::PaperDownlink();
  EXPECT_EQ(down.kind, DelayKind::kGev);
  EXPECT_EQ(down.xi, 0.29);
  EXPECT_EQ(down.mu_s, 0.200);
  EXPECT_EQ(down.sigma_s, 0.009);
  EXPECT_EQ(down.truncate_s, 0.300);
  EXPECT_EQ(down.loss_probability, 0.0);
  EXPECT_EQ(down.scale, 1.0);
  const DelayModelConfig up = DelayModelConfig::PaperUplink();
  EXPECT_EQ(up.kind, DelayKind::kConstant);
  EXPECT_EQ(up.constant_s, 0.060);
}

TEST(DelayModelConfig, RejectsUnusableValues) {
  const auto rejected = [](auto edit) {
    DelayModelConfig c = DelayModelConfig::PaperDownlink();
    edit(c);
    EXPECT_THROW(DelayModel(c, 1), std::invalid_argument);
  };
  rejected([](DelayModelConfig& c) { c.loss_probability = 1.5; });
  rejected([](DelayModelConfig& c) { c.loss_probability = -0.1; });
  rejected([](DelayModelConfig& c) { c.scale = 0.0; });
  rejected([](DelayModelConfig& c) { c.sigma_s = 0.0; });
  rejected([](DelayModelConfig& c) { c.xi = 0.0; });          // Gumbel: unbounded below
  rejected([](DelayModelConfig& c) { c.mu_s = 0.01; });       // lower bound below 0 s
  rejected([](DelayModelConfig& c) { c.truncate_s = 0.1; });  // below the lower bound
  rejected([](DelayModelConfig& c) {
    c.kind = DelayKind::kConstant;
    c.constant_s = -0.01;
  });
}

TEST(GevSampler, MatchesTheTruncatedCdf) {
  const DelayModelConfig config = DelayModelConfig::PaperDownlink();
  std::vector<double> draws = Draw(DelayModel(config, 7), kDraws);
  std::sort(draws.begin(), draws.end());
  double ks = 0.0;
  for (int i = 0; i < kDraws; ++i) {
    const double f = TruncatedGevCdf(config, draws[i]);
    ks = std::max({ks, (i + 1.0) / kDraws - f, f - static_cast<double>(i) / kDraws});
  }
  EXPECT_LT(ks, kKsCoefficient / std::sqrt(static_cast<double>(kDraws)));
}

TEST(GevSampler, StaysWithinTheSupport) {
  const std::vector<double> draws = Draw(DelayModel(DelayModelConfig::PaperDownlink(), 7), kDraws);
  const auto [min, max] = std::minmax_element(draws.begin(), draws.end());
  EXPECT_GE(*min, kPaperLowerBound);
  EXPECT_LE(*max, 0.300);
}

TEST(GevSampler, UntruncatedTailMassMatchesTheNormaliser) {
  const DelayModelConfig config = DelayModelConfig::PaperDownlink();
  EXPECT_NEAR(GevCdf(config, 0.300), kPaperNormaliser, kNormaliserTolerance);
  DelayModelConfig untruncated = config;
  untruncated.truncate_s = std::numeric_limits<double>::infinity();
  const std::vector<double> draws = Draw(DelayModel(untruncated, 7), kDraws);
  const double above = static_cast<double>(std::count_if(draws.begin(), draws.end(),
                                                         [](double d) { return d > 0.300; })) /
                       kDraws;
  const double tail = 1.0 - GevCdf(config, 0.300);
  EXPECT_NEAR(above, tail, BinomialTolerance(tail, kDraws));
}

TEST(GevCdf, TruncatedIsNormalisedByTheTruncationMass) {
  const DelayModelConfig config = DelayModelConfig::PaperDownlink();
  EXPECT_EQ(TruncatedGevCdf(config, kPaperLowerBound - 1e-6), 0.0);
  EXPECT_EQ(TruncatedGevCdf(config, 0.300), 1.0);
  EXPECT_EQ(TruncatedGevCdf(config, 0.5), 1.0);
  for (const double x : {0.18, 0.2, 0.25, 0.29}) {
    EXPECT_DOUBLE_EQ(TruncatedGevCdf(config, x), GevCdf(config, x) / GevCdf(config, 0.300));
  }
}

TEST(GevDensity, IntegratesToOneAndIsTheCdfSlope) {
  const DelayModelConfig config = DelayModelConfig::PaperDownlink();
  constexpr int kSteps = 100000;
  const double h = (0.300 - kPaperLowerBound) / kSteps;
  double integral = 0.0;
  for (int i = 0; i < kSteps; ++i) {
    const double x = kPaperLowerBound + i * h;
    integral += 0.5 * h * (GevDensity(config, x) + GevDensity(config, x + h));
  }
  EXPECT_NEAR(integral, 1.0, kDensityIntegralTolerance);
  EXPECT_EQ(GevDensity(config, 0.31), 0.0);
  EXPECT_EQ(GevDensity(config, 0.1), 0.0);
  constexpr double kStep = 1e-7;
  for (const double x : {0.18, 0.2, 0.25, 0.29}) {
    const double slope =
        (TruncatedGevCdf(config, x + kStep) - TruncatedGevCdf(config, x - kStep)) / (2 * kStep);
    EXPECT_NEAR(GevDensity(config, x), slope, kDensityRelTolerance * slope);
  }
}

TEST(DelayModel, PinnedSequenceForSeed42) {
  DelayModel model(DelayModelConfig::PaperDownlink(), 42);
  for (const double expected :
       {0.19446597046833389, 0.25382525927005684, 0.25455177298056747, 0.19716413617106651}) {
    EXPECT_NEAR(model.Sample(), expected, kPinnedTolerance);
  }
}

TEST(DelayModel, SameSeedRepeatsDifferentSeedDiffers) {
  const DelayModelConfig config = DelayModelConfig::PaperDownlink();
  const std::vector<double> a = Draw(DelayModel(config, 3), 100);
  EXPECT_EQ(Draw(DelayModel(config, 3), 100), a);
  EXPECT_NE(Draw(DelayModel(config, 4), 100), a);
}

TEST(DelayModel, LossDoesNotChangeTheDelaySequence) {
  DelayModelConfig lossy = DelayModelConfig::PaperDownlink();
  lossy.loss_probability = 0.3;
  DelayModel model(lossy, 5);
  std::vector<double> delays;
  for (int i = 0; i < 100; ++i) {
    delays.push_back(model.Sample());
    model.Drop();
  }
  EXPECT_EQ(delays, Draw(DelayModel(DelayModelConfig::PaperDownlink(), 5), 100));
}

TEST(DelayModel, LossFractionMatchesTheProbability) {
  constexpr double kP = 0.1;
  DelayModelConfig config = DelayModelConfig::PaperUplink();
  config.loss_probability = kP;
  DelayModel model(config, 11);
  int dropped = 0;
  for (int i = 0; i < kDraws; ++i) {
    dropped += model.Drop() ? 1 : 0;
  }
  EXPECT_NEAR(static_cast<double>(dropped) / kDraws, kP, BinomialTolerance(kP, kDraws));
  DelayModel never(DelayModelConfig::PaperUplink(), 11);
  for (int i = 0; i < 1000; ++i) {
    ASSERT_FALSE(never.Drop());
  }
}

TEST(DelayModel, ScaleMultipliesEveryDelayAndTheTruncation) {
  DelayModelConfig uplink = DelayModelConfig::PaperUplink();
  uplink.scale = 1.5;
  EXPECT_DOUBLE_EQ(DelayModel(uplink, 1).Sample(), 0.090);

  const DelayModelConfig down = DelayModelConfig::PaperDownlink();
  DelayModelConfig doubled = down;
  doubled.scale = 2.0;
  const std::vector<double> base = Draw(DelayModel(down, 9), kDraws);
  const std::vector<double> scaled = Draw(DelayModel(doubled, 9), kDraws);
  for (int i = 0; i < kDraws; ++i) {
    ASSERT_EQ(scaled[i], 2.0 * base[i]) << "draw " << i;
  }
  EXPECT_DOUBLE_EQ(TruncatedGevCdf(doubled, 0.5), TruncatedGevCdf(down, 0.25));
  EXPECT_DOUBLE_EQ(GevDensity(doubled, 0.5), 0.5 * GevDensity(down, 0.25));
}

TEST(DelayTrace, LoadsValuesSkippingHeaderCommentsAndBlanks) {
  EXPECT_EQ(LoadDelayTrace(kData / "delay_trace.csv"),
            (std::vector<double>{0.21, 0.22, 0.23, 0.24, 0.25}));
}

TEST(DelayTrace, ReplaysInOrderFromASeededOffsetAndWraps) {
  const std::vector<double> trace = LoadDelayTrace(kData / "delay_trace.csv");
  const DelayModelConfig config = Trace(kData / "delay_trace.csv");
  std::set<std::size_t> offsets;
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    const std::vector<double> replay = Draw(DelayModel(config, seed), 12);
    const auto offset =
        static_cast<std::size_t>(std::find(trace.begin(), trace.end(), replay[0]) - trace.begin());
    ASSERT_LT(offset, trace.size());
    for (std::size_t i = 0; i < replay.size(); ++i) {
      ASSERT_EQ(replay[i], trace[(offset + i) % trace.size()]) << "seed " << seed << " i " << i;
    }
    EXPECT_EQ(Draw(DelayModel(config, seed), 12), replay);
    offsets.insert(offset);
  }
  EXPECT_GT(offsets.size(), 1u);
}

TEST_F(DelayTraceFile, BadFilesNameFileAndLine) {
  struct BadFile {
    const char* name;
    const char* content;
    std::string expected;  // substring of the message after "<dir>/"
  };
  const std::vector<BadFile> bad = {
      {"text.csv", "delay_s\n0.2\nabc\n", "text.csv:3: not a delay in seconds: 'abc'"},
      {"trailing.csv", "0.2 0.3\n", "trailing.csv:1: not a delay in seconds: '0.2 0.3'"},
      {"late_header.csv", "0.2\ndelay_s\n", "late_header.csv:2: not a delay"},
      {"negative.csv", "# t\n0.2\n-0.05\n", "negative.csv:3: delay must be finite and >= 0 s"},
      {"nan.csv", "nan\n", "nan.csv:1: delay must be finite"},
      {"empty.csv", "# nothing\ndelay_s\n\n", "empty.csv: delay trace has no delays"},
  };
  for (const BadFile& b : bad) {
    const std::filesystem::path file = WriteFile(b.name, b.content);
    try {
      DelayModel model(Trace(file), 1);
      ADD_FAILURE() << b.name << " loaded";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find((dir_ / b.expected).string()), std::string::npos)
          << e.what();
    }
  }
  const std::filesystem::path missing = dir_ / "missing.csv";
  try {
    LoadDelayTrace(missing);
    ADD_FAILURE() << "missing file loaded";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()),
              missing.string() + ": cannot open delay trace: No such file or directory");
  }
}

TEST(DelayChannel, ConstantUplinkArrivesExactlyAfterTheDelay) {
  DelayChannel<Command> uplink(DelayModel(DelayModelConfig::PaperUplink(), 1));
  for (int k = 0; k < 30; ++k) {
    const double t_send = k / 30.0;
    uplink.Send(MakeCommand(t_send), t_send);
    const Command* before = uplink.Receive(t_send + 0.060 - 1e-9);
    if (before != nullptr) {
      EXPECT_LT(before->stamp, t_send);
    }
    const Command* at = uplink.Receive(t_send + 0.060);
    ASSERT_NE(at, nullptr);
    EXPECT_EQ(at->stamp, t_send);
    EXPECT_NEAR(uplink.current_transit(), 0.060, kTimeTolerance);
    EXPECT_EQ(uplink.in_flight(), 0u);
  }
}

TEST(DelayChannel, LostMessagesLeaveTheOthersDelaysUnchanged) {
  DelayModelConfig lossy = DelayModelConfig::PaperDownlink();
  lossy.loss_probability = 0.3;
  DelayChannel<StateFrame> reference(DelayModel(DelayModelConfig::PaperDownlink(), 2));
  DelayChannel<StateFrame> channel(DelayModel(lossy, 2));
  int lost = 0;
  // one frame per second: every frame has arrived half a second later, none overtakes another
  for (int k = 1; k <= 200; ++k) {
    const double t = k;
    reference.Send(MakeFrame(t), t);
    channel.Send(MakeFrame(t), t);
    ASSERT_EQ(reference.Receive(t + 0.5)->stamp, t);
    const StateFrame* frame = channel.Receive(t + 0.5);
    if (frame == nullptr || frame->stamp != t) {
      ++lost;
      continue;
    }
    EXPECT_EQ(channel.current_transit(), reference.current_transit()) << "frame " << k;
  }
  EXPECT_GT(lost, 0);
  EXPECT_LT(lost, 200);
}

TEST_F(DelayChannelReorder, AnOlderLatePacketNeverReplacesANewerOne) {
  const DelayModel model(Trace(WriteFile("reorder.csv", "delay_s\n0.25\n0.05\n")), 0);
  ASSERT_EQ(DelayModel(model).Sample(), 0.25) << "seed 0 must start this trace at 0.25";
  DelayChannel<StateFrame> downlink(model);
  downlink.Send(MakeFrame(0.0), 0.0);            // arrives at 0.25
  downlink.Send(MakeFrame(1.0 / 30), 1.0 / 30);  // arrives at 0.083
  downlink.Send(MakeFrame(2.0 / 30), 2.0 / 30);  // arrives at 0.317
  EXPECT_EQ(downlink.in_flight(), 3u);

  const StateFrame* frame = downlink.Receive(0.1);
  ASSERT_NE(frame, nullptr);
  EXPECT_EQ(frame->stamp, 1.0 / 30);
  EXPECT_NEAR(downlink.current_transit(), 0.05, kTimeTolerance);

  frame = downlink.Receive(0.26);  // frame 0 arrives, older than the current one
  ASSERT_NE(frame, nullptr);
  EXPECT_EQ(frame->stamp, 1.0 / 30);
  EXPECT_NEAR(downlink.current_transit(), 0.05, kTimeTolerance);
  EXPECT_EQ(downlink.in_flight(), 1u);

  frame = downlink.Receive(0.32);
  ASSERT_NE(frame, nullptr);
  EXPECT_EQ(frame->stamp, 2.0 / 30);
  EXPECT_NEAR(downlink.current_transit(), 0.25, kTimeTolerance);
}

TEST_F(DelayChannelReorder, OvertakenPacketsArrivingInOneReceiveKeepTheNewest) {
  DelayChannel<StateFrame> downlink(
      DelayModel(Trace(WriteFile("reorder.csv", "delay_s\n0.25\n0.05\n")), 0));
  downlink.Send(MakeFrame(0.0), 0.0);            // arrives at 0.25
  downlink.Send(MakeFrame(1.0 / 30), 1.0 / 30);  // arrives at 0.083
  const StateFrame* frame = downlink.Receive(0.3);
  ASSERT_NE(frame, nullptr);
  EXPECT_EQ(frame->stamp, 1.0 / 30);
  EXPECT_NEAR(downlink.current_transit(), 0.05, kTimeTolerance);
}

TEST(DelayChannel, TiesPreferTheNewestStampThenTheLaterSend) {
  DelayChannel<Command> uplink(DelayModel(DelayModelConfig::PaperUplink(), 1));
  // same arrival time: the newer stamp wins though it was sent first
  uplink.Send(MakeCommand(0.5, 1.0), 0.2);
  uplink.Send(MakeCommand(0.4, 2.0), 0.2);
  const Command* c = uplink.Receive(0.3);
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c->road_wheel, 1.0);
  // same arrival time and stamp: the later send wins
  uplink.Send(MakeCommand(1.0, 3.0), 1.0);
  uplink.Send(MakeCommand(1.0, 4.0), 1.0);
  c = uplink.Receive(1.1);
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c->road_wheel, 4.0);
}

TEST(DelayChannel, ReceivePrimeAndFlush) {
  DelayChannel<Command> uplink(DelayModel(DelayModelConfig::PaperUplink(), 1));
  EXPECT_EQ(uplink.Receive(0.0), nullptr);
  EXPECT_EQ(uplink.current_transit(), 0.0);
  uplink.Send(MakeCommand(0.0, 1.0), 0.0);
  EXPECT_EQ(uplink.Receive(0.059), nullptr);
  EXPECT_EQ(uplink.in_flight(), 1u);

  // a primed message is current at once; a newer arrival replaces it, an older one does not
  uplink.Prime(MakeCommand(0.01, 2.0));
  const Command* c = uplink.Receive(0.01);
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c->road_wheel, 2.0);
  EXPECT_EQ(uplink.current_transit(), 0.0);
  c = uplink.Receive(0.060);
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c->road_wheel, 2.0);
  uplink.Send(MakeCommand(0.1, 3.0), 0.1);
  c = uplink.Receive(0.2);
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c->road_wheel, 3.0);

  uplink.Send(MakeCommand(0.3, 4.0), 0.3);
  uplink.Flush();
  EXPECT_EQ(uplink.in_flight(), 0u);
  EXPECT_EQ(uplink.Receive(1.0), nullptr);
  EXPECT_EQ(uplink.current_transit(), 0.0);
}

}  // namespace
}  // namespace teleopsim::control
