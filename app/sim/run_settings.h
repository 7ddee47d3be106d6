#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "control/delay_model.h"
#include "control/smith_predictor.h"
#include "control/speed_controller.h"
#include "control/srpt_controller.h"

namespace teleopsim::app {

enum class DriverKind { kLookahead, kStanley, kReferencePose, kHumanSteering };

// One teleoperation mode: the paper's eight (section IV) and three with a person in the loop
// (docs/design.md section 2).
struct ModeInfo {
  const char* name = "";  // as on the command line, e.g. "smith-lookahead"
  DriverKind driver = DriverKind::kLookahead;
  bool delayed = false;  // the network delays apply (otherwise tau1 = tau2 = 0)
  bool smith = false;    // the operator sees the Smith-predicted pose
  bool human = false;    // driven by a person (teleopsim-gui) or a recorded human input
};

// Every mode, the paper's eight first, in the paper's order.
const std::vector<ModeInfo>& Modes();
// nullopt for an unknown name
std::optional<ModeInfo> FindMode(std::string_view name);
// the names of every mode, comma separated (for messages)
std::string ModeNames();

// Everything one closed-loop run needs besides the track and the car.
struct RunSettings {
  ModeInfo mode = Modes().front();
  double speed_kmh = 26.0;  // V_ref
  std::uint64_t seed = 1;   // network delay draws
  double max_time_s = 300.0;
  double dt = 1e-3;                // plant step, s
  double operator_rate_hz = 30.0;  // sampler, driver and both links
  double record_rate_hz = 100.0;   // timeseries rows
  control::DelayModelConfig downlink = control::DelayModelConfig::PaperDownlink();
  control::DelayModelConfig uplink = control::DelayModelConfig::PaperUplink();
  double lookahead_k2_s = 0.9;            // look-ahead time k2
  std::filesystem::path lookahead_gains;  // k1 per speed
  std::filesystem::path stanley_gains;    // k per speed
  double gain_override = 0.0;             // > 0: use this gain instead of the table (tuning)
  control::SmithPredictorParams smith;
  control::SpeedControllerParams speed;
  control::SrptControllerParams srpt;
  double decider_horizon_s = 1.0;  // dt_H of the reference-pose decider (paper 1 s)
  double reset_cte_m = 2.5;        // a region past this is reset at its end
  double reset_heading_deg = 60.0;
  double lost_cte_m = 8.0;     // past this the region ends at once
  double stall_time_s = 10.0;  // no kStallGain_m of progress for this long: lost too; 0 = off
  double end_s = -1.0;         // < 0: the whole track; else stop at this arc length (tuning)
};

// Instrumentation of one run for tests and benchmarks: no configuration key sets it, and a run
// without it is the run its settings describe.
struct RunProbes {
  double forced_failures_at_s = -1.0;  // from this time on (s) ...
  int forced_failures = 0;             // ... this many NMPC solves fail (the fallback tests)
  control::NmpcInputLog* nmpc_inputs = nullptr;  // every NMPC solve's inputs are appended here
};

}  // namespace teleopsim::app
