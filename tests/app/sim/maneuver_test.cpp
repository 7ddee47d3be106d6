// The validation maneuvers against the figures of the vehicle issue and docs/design.md
// section 4.7.
#include "app/sim/maneuver.h"

#include <gtest/gtest.h>

#include <cmath>

#include "app/config/config_keys.h"
#include "app/config/data_dir.h"
#include "app/config/vehicle_keys.h"

namespace teleopsim::app {
namespace {

// Acceptance bands from the issue; the model's measured values are in the comments.
constexpr double kStaticLoadTolerance = 0.01;  // measured 0.004 %
constexpr double kLaunchTolerance = 0.15;      // measured ratios 0.87-0.95
constexpr double kBrakeShort = 0.05;           // measured ratios 0.99-1.05
constexpr double kBrakeLong = 0.15;
constexpr double kRateTolerance = 1e-3;      // actuator slope; measured exact
constexpr double kStepSizeTolerance = 0.02;  // 1 vs 2 kHz; measured < 0.5 %

physics::VehicleParams Sedan() {
  return VehicleParamsFrom(ResolveWithVehicle(BuildSchema(), std::nullopt, {}));
}

const nlohmann::ordered_json& Result(const ManeuverOutput& out) {
  return out.summary["result"];
}

TEST(Maneuver, StaticLoadsMatchTheAxleLoads) {
  const auto r = Result(RunManeuver("static", Sedan(), {}));
  EXPECT_LT(r["max_load_error_pct"].get<double>(), 100.0 * kStaticLoadTolerance);
  EXPECT_NEAR(r["sum_fz_over_mg"].get<double>(), 1.0, 1e-3);
  EXPECT_LT(std::abs(r["final_speed_mps"].get<double>()), 1e-3);
}

TEST(Maneuver, TractionLimitedLaunchPerMu) {
  const auto r = Result(RunManeuver("launch", Sedan(), {}));
  ASSERT_EQ(r.size(), 4u);
  for (const auto& c : r) {
    EXPECT_NEAR(c["ratio"].get<double>(), 1.0, kLaunchTolerance) << "mu " << c["mu"];
  }
}

TEST(Maneuver, BrakingDistancePerMu) {
  const auto r = Result(RunManeuver("brake", Sedan(), {}));
  ASSERT_EQ(r.size(), 4u);
  for (const auto& c : r) {
    EXPECT_GE(c["ratio"].get<double>(), 1.0 - kBrakeShort) << "mu " << c["mu"];
    EXPECT_LE(c["ratio"].get<double>(), 1.0 + kBrakeLong) << "mu " << c["mu"];
    // stopped on the brakes the car stays put (no creep, no jitter)
    EXPECT_LT(std::abs(c["creep_after_stop_m"].get<double>()), 0.05) << "mu " << c["mu"];
  }
}

TEST(Maneuver, SteadyCircleUndersteerAndLimit) {
  const auto r = Result(RunManeuver("steady-circle", Sedan(), {}));
  const double k = r["understeer_gradient_deg_per_g"];
  EXPECT_GE(k, 1.5);
  EXPECT_LE(k, 3.5);
  EXPECT_GE(r["max_ay_over_mu_g"].get<double>(), 0.8);
  EXPECT_LE(r["max_ay_over_mu_g"].get<double>(), 1.0);
  // the front anti-roll bar: ~4-5 deg/g expected
  EXPECT_GT(r["roll_gradient_deg_per_g"].get<double>(), 3.0);
  EXPECT_LT(r["roll_gradient_deg_per_g"].get<double>(), 6.0);
}

TEST(Maneuver, StepSteerResponseTime) {
  const auto r = Result(RunManeuver("step-steer", Sedan(), {}));
  EXPECT_GE(r["response_time_s"].get<double>(), 0.1);
  EXPECT_LE(r["response_time_s"].get<double>(), 0.35);
  EXPECT_GT(r["steady_ay_mps2"].get<double>(), 3.0);
}

TEST(Maneuver, ActuatorSlopeIsTheLimit) {
  const auto r = Result(RunManeuver("actuator-step", Sedan(), {}));
  EXPECT_NEAR(r["rate_dps"].get<double>(), 360.0, 360.0 * kRateTolerance);
  EXPECT_NEAR(r["time_to_target_s"].get<double>(), 0.5, 1e-6);
  EXPECT_DOUBLE_EQ(r["final_deg"].get<double>(), 180.0);
}

TEST(Maneuver, GustPushesAndYawsTheCarDownwind) {
  const auto r = Result(RunManeuver("gust", Sedan(), {}));
  EXPECT_TRUE(r["downwind"].get<bool>());
  EXPECT_LT(r["drift_1s_after_centre_m"].get<double>(), -0.5);
  EXPECT_LT(r["peak_yaw_rate_dps"].get<double>(), -0.5);
}

TEST(Maneuver, HoldsOnATenPercentSlope) {
  const auto r = Result(RunManeuver("slope-hold", Sedan(), {}));
  EXPECT_LT(r["creep_m"].get<double>(), 1e-3);
  EXPECT_LT(r["max_speed_after_settling_mps"].get<double>(), 1e-2);
}

// 1 kHz and 2 kHz agree: the plant step is small enough not to shape the results.
TEST(Maneuver, OneAndTwoKilohertzAgree) {
  ManeuverSettings fine;
  fine.dt = 5e-4;
  const physics::VehicleParams car = Sedan();
  auto near = [](double a, double b) { return std::abs(a / b - 1.0) <= kStepSizeTolerance; };
  const auto step1 = Result(RunManeuver("step-steer", car, {}));
  const auto step2 = Result(RunManeuver("step-steer", car, fine));
  for (const char* key :
       {"response_time_s", "peak_response_time_s", "steady_yaw_rate_dps", "steady_ay_mps2"}) {
    EXPECT_TRUE(near(step1[key], step2[key])) << key << ": " << step1[key] << " vs " << step2[key];
  }
  const auto circle1 = Result(RunManeuver("steady-circle", car, {}));
  const auto circle2 = Result(RunManeuver("steady-circle", car, fine));
  for (const char* key :
       {"understeer_gradient_deg_per_g", "roll_gradient_deg_per_g", "max_ay_mps2"}) {
    EXPECT_TRUE(near(circle1[key], circle2[key]))
        << key << ": " << circle1[key] << " vs " << circle2[key];
  }
}

TEST(Maneuver, IdenticalRunsAreBitIdentical) {
  const physics::VehicleParams car = Sedan();
  const ManeuverOutput a = RunManeuver("step-steer", car, {});
  const ManeuverOutput b = RunManeuver("step-steer", car, {});
  EXPECT_EQ(Result(a)["state_hash"], Result(b)["state_hash"]);
  EXPECT_EQ(a.timeseries_csv, b.timeseries_csv);
}

TEST(Maneuver, TheSecondVehicleRunsEveryManeuver) {
  const physics::VehicleParams compact = VehicleParamsFrom(
      ResolveWithVehicle(BuildSchema(), std::nullopt,
                         {"vehicle.file=" + (AssetDir() / "vehicles/compact.toml").string()}));
  EXPECT_NE(compact.mass_kg, Sedan().mass_kg);
  for (const std::string& name : ManeuverNames()) {
    const ManeuverOutput out = RunManeuver(name, compact, {});
    EXPECT_EQ(out.summary["vehicle"], compact.name);
    EXPECT_GT(out.timeseries_csv.size(), 1000u) << name;
  }
  EXPECT_LT(Result(RunManeuver("static", compact, {}))["max_load_error_pct"].get<double>(), 1.0);
}

TEST(Maneuver, UnknownNameIsAnError) {
  EXPECT_THROW(RunManeuver("barrel-roll", Sedan(), {}), std::invalid_argument);
}

}  // namespace
}  // namespace teleopsim::app
