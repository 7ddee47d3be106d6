// The validation maneuvers against the figures of the vehicle issue and docs/design.md
// section 4.7.
#include "app/sim/maneuver.h"

#include <gtest/gtest.h>

#include <cmath>

#include "app/config/config_keys.h"
#include "app/config/data_dir.h"
#include "app/config/vehicle_keys.h"
#include "physics/units.h"
#include "tests/app/sim/vehicle_reference.h"

namespace teleopsim::app {
namespace {

using units::kDegPerRad;
using units::kGravity;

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

// Understeer against the model's own prediction from its parameters: the linear single track,
// K = m_f / Cf - m_r / Cr + c m_f, with the tyre's B C D at the static wheel loads and the front
// compliance steer c (the model has no roll steer), corrected for the lateral load transfer of
// the roll-stiffness split on the load-sensitive tyre (fitted over the maneuver's 0.1-0.4 g).
// Sedan: 2.16 deg/g linear, 2.27 with the transfer, measured 2.49 (1.15 / 1.10 of them);
// compact: 1.40 / 1.47, measured 1.68 (1.20 / 1.14). Bounds: the issue's +-20 %, of the linear
// prediction for the sedan and of the corrected one for both cars (the compact sits at the edge
// of the linear one). Half the front cornering stiffness reads 6.49 deg/g.
// returns the measured gradient, deg/g
double ExpectUndersteerIsThePrediction(const physics::VehicleParams& car) {
  SCOPED_TRACE(car.name);
  constexpr double kCorrectedTol = 0.20;
  const auto r = Result(RunManeuver("steady-circle", car, {}));
  const double measured = r["understeer_gradient_deg_per_g"].get<double>();
  const double corrected =
      reference::UndersteerGradientWithLoadTransfer(car, 0.1, 0.4) * kGravity * kDegPerRad;
  EXPECT_NEAR(measured / corrected, 1.0, kCorrectedTol)
      << measured << " vs " << corrected << " deg/g";
  // the band for the limit: 0.8-1.0 mu g (measured 0.98)
  EXPECT_GE(r["max_ay_over_mu_g"].get<double>(), 0.8);
  EXPECT_LE(r["max_ay_over_mu_g"].get<double>(), 1.0);
  return measured;
}

TEST(Maneuver, SteadyCircleUndersteerIsTheLinearPrediction) {
  constexpr double kLinearTol = 0.20;
  const physics::VehicleParams car = Sedan();
  const double measured = ExpectUndersteerIsThePrediction(car);
  const double linear =
      reference::UndersteerGradient(reference::SingleTrackOf(car)) * kGravity * kDegPerRad;
  EXPECT_NEAR(measured / linear, 1.0, kLinearTol) << measured << " vs " << linear << " deg/g";
}

// Roll and lateral load transfer per axle against the roll-stiffness split (vehicle_reference.h:
// springs plus bar in series with the tyres per axle, roll centre at the ground, the body swinging
// about its wheel centres): 5.00 deg/g, 3531 / 2526 N/g front / rear. Measured 4.98 deg/g and
// 3544 / 2538 N/g (-0.5 %, +0.4 %, +0.5 %); bound 3 %. Swapped bars take 26 % off the front.
void ExpectLoadTransferFollowsTheRollStiffness(const physics::VehicleParams& car) {
  SCOPED_TRACE(car.name);
  constexpr double kRollTol = 0.03;
  const auto r = Result(RunManeuver("steady-circle", car, {}));
  const reference::Roll roll = reference::RollOf(car);
  EXPECT_NEAR(r["roll_gradient_deg_per_g"].get<double>() / (roll.roll_rad_per_g * kDegPerRad), 1.0,
              kRollTol);
  EXPECT_NEAR(r["front_load_transfer_n_per_g"].get<double>() / roll.front_transfer_n_per_g, 1.0,
              kRollTol)
      << r["front_load_transfer_n_per_g"] << " vs " << roll.front_transfer_n_per_g << " N/g";
  EXPECT_NEAR(r["rear_load_transfer_n_per_g"].get<double>() / roll.rear_transfer_n_per_g, 1.0,
              kRollTol)
      << r["rear_load_transfer_n_per_g"] << " vs " << roll.rear_transfer_n_per_g << " N/g";
}

TEST(Maneuver, SteadyCircleLoadTransferFollowsTheRollStiffness) {
  ExpectLoadTransferFollowsTheRollStiffness(Sedan());
}

// The step-steer figures of the linear single-track model (cornering stiffness at the static
// loads, compliance steer, tyre relaxation sigma / v) given the maneuver's own input: the
// steering wheel ramps at the actuator limit from 1 s to the reported angle.
struct StepFigures {
  double response_s, peak_s, overshoot_pct, steady_yaw_rate_dps;
};
StepFigures ReferenceStepSteer(const physics::VehicleParams& p, double v, double steer_wheel) {
  constexpr double kStepTime = 1.0, kDuration = 6.0, kDt = 1e-4;  // s (maneuver.cpp's step)
  const double rate = p.steering.rate_limit_dps / kDegPerRad;
  const reference::SingleTrack car = reference::SingleTrackOf(p);
  auto wheel = [&](double t) { return std::min(steer_wheel, std::max(0.0, t - kStepTime) * rate); };
  const auto samples = reference::Simulate(
      car, v, kDt, kDuration, [&](double t) { return wheel(t) / car.steer_ratio; },
      [](const reference::Sample&) { return reference::Load{}; });
  double r_ss = 0.0;
  int n = 0;
  for (const auto& s : samples) {
    if (s.t >= kDuration - 1.0) {
      r_ss += s.r;
      ++n;
    }
  }
  r_ss /= n;
  const double t50 = kStepTime + 0.5 * steer_wheel / rate;
  double t90 = std::nan(""), t_peak = 0.0, r_peak = 0.0;
  for (const auto& s : samples) {
    if (std::isnan(t90) && s.t > t50 && s.r >= 0.9 * r_ss)
      t90 = s.t;
    if (s.r > r_peak) {
      r_peak = s.r;
      t_peak = s.t;
    }
  }
  return {t90 - t50, t_peak - t50, 100.0 * (r_peak / r_ss - 1.0), r_ss * kDegPerRad};
}

// Reference (above): response 0.159 s, peak 0.310 s, overshoot 9.7 %, 10.97 deg/s. Measured
// 0.147 s (-7.4 %), 0.300 s (-3.5 %), 13.0 % (+3.3 points), 10.49 deg/s (-4.5 %: the load
// transfer the linear model leaves out). Bounds: peak time 10 % (yaw inertia x2 makes it
// 0.59 s), response time 15 %, overshoot 5 points, steady yaw rate 10 % (the linear gain
// v / (L + K v^2); half the front cornering stiffness takes 40 % off it).
void ExpectStepSteerMatchesTheSingleTrackModel(const physics::VehicleParams& car) {
  SCOPED_TRACE(car.name);
  constexpr double kPeakTol = 0.10, kResponseTol = 0.15, kOvershootPoints = 5.0, kGainTol = 0.10;
  const auto r = Result(RunManeuver("step-steer", car, {}));
  const StepFigures ref = ReferenceStepSteer(car, r["speed_mps"].get<double>(),
                                             r["steer_wheel_deg"].get<double>() / kDegPerRad);
  EXPECT_NEAR(r["peak_response_time_s"].get<double>() / ref.peak_s, 1.0, kPeakTol)
      << r["peak_response_time_s"] << " vs " << ref.peak_s << " s";
  EXPECT_NEAR(r["response_time_s"].get<double>() / ref.response_s, 1.0, kResponseTol)
      << r["response_time_s"] << " vs " << ref.response_s << " s";
  EXPECT_NEAR(r["overshoot_pct"].get<double>(), ref.overshoot_pct, kOvershootPoints);
  EXPECT_NEAR(r["steady_yaw_rate_dps"].get<double>() / ref.steady_yaw_rate_dps, 1.0, kGainTol)
      << r["steady_yaw_rate_dps"] << " vs " << ref.steady_yaw_rate_dps << " deg/s";
}

TEST(Maneuver, StepSteerMatchesTheSingleTrackModel) {
  ExpectStepSteerMatchesTheSingleTrackModel(Sedan());
}

TEST(Maneuver, ActuatorSlopeIsTheLimit) {
  const auto r = Result(RunManeuver("actuator-step", Sedan(), {}));
  EXPECT_NEAR(r["rate_dps"].get<double>(), 360.0, 360.0 * kRateTolerance);
  EXPECT_NEAR(r["time_to_target_s"].get<double>(), 0.5, 1e-6);
  EXPECT_DOUBLE_EQ(r["final_deg"].get<double>(), 180.0);
}

// Drift and peak yaw rate of the single-track model (tyres linear at the static loads, with
// compliance and relaxation) forced by the aero table's side force and yaw moment at each axle
// station, split F / 2 +- M / L between the axles as docs/design.md section 4.6 states, along the
// Chinese-hat profile the car drives through at constant speed. Left out: drag (the speed is
// held), the aero roll moment and the load transfer it causes.
struct GustFigures {
  double drift_m, peak_yaw_rate_dps;
};
GustFigures ReferenceGust(const physics::VehicleParams& p, const ManeuverSettings& m) {
  constexpr double kCenter = 700.0, kDt = 1e-4;  // m: maneuver.cpp's gust centre; s
  const double v = m.gust_speed_kmh * units::kMpsPerKmh;
  const double t_center = kCenter / v;
  const reference::SingleTrack car = reference::SingleTrackOf(p);
  const double l = p.wheelbase();
  auto load = [&](const reference::Sample& s) {
    reference::Load axle[2];
    for (int i = 0; i < 2; ++i) {
      const double x = i == 0 ? car.a : -car.b;  // axle station from the CG, m
      const double u = m.gust_peak_mps *
                       std::exp(-std::abs(s.x + x * std::cos(s.yaw) - kCenter) / m.gust_length_m);
      // wind (0, -u) in the world, in the body frame; less the station's own velocity
      const double wind_x = -u * std::sin(s.yaw), wind_y = -u * std::cos(s.yaw);
      axle[i] = reference::TableSideLoads(p.aero, wind_x - v, wind_y - (s.vy + s.r * x));
    }
    const double front = 0.5 * axle[0].fy + axle[0].mz / l;
    const double rear = 0.5 * axle[1].fy - axle[1].mz / l;
    // about the CG: the axle loads act at the axles
    return reference::Load{front + rear, car.a * front - car.b * rear};
  };
  const auto samples = reference::Simulate(
      car, v, kDt, t_center + 3.0, [](double) { return 0.0; }, load);
  GustFigures out{0.0, 0.0};
  for (const auto& s : samples) {
    if (std::abs(s.r) > std::abs(out.peak_yaw_rate_dps))
      out.peak_yaw_rate_dps = s.r;
    if (s.t <= t_center + 1.0)
      out.drift_m = s.y;
  }
  out.peak_yaw_rate_dps *= kDegPerRad;
  return out;
}

// Reference (above): -3.62 m 1 s after the centre, -2.41 deg/s. Measured -3.53 m (-2.6 %),
// -2.39 deg/s (-0.6 %); bound 10 % (the issue asks for 20 %). In the reference a quarter of the
// side force gives -2.6 m, three times -6.2 m.
void ExpectGustMatchesTheAeroTable(const physics::VehicleParams& car) {
  SCOPED_TRACE(car.name);
  constexpr double kGustTol = 0.10;
  const ManeuverSettings settings;
  const auto r = Result(RunManeuver("gust", car, settings));
  const GustFigures ref = ReferenceGust(car, settings);
  EXPECT_TRUE(r["downwind"].get<bool>());
  EXPECT_NEAR(r["drift_1s_after_centre_m"].get<double>() / ref.drift_m, 1.0, kGustTol)
      << r["drift_1s_after_centre_m"] << " vs " << ref.drift_m << " m";
  EXPECT_NEAR(r["peak_yaw_rate_dps"].get<double>() / ref.peak_yaw_rate_dps, 1.0, kGustTol)
      << r["peak_yaw_rate_dps"] << " vs " << ref.peak_yaw_rate_dps << " deg/s";
}

TEST(Maneuver, GustDriftAndYawRateMatchTheAeroTable) {
  ExpectGustMatchesTheAeroTable(Sedan());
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
  for (const char* key : {"understeer_gradient_deg_per_g", "roll_gradient_deg_per_g", "max_ay_mps2",
                          "front_load_transfer_n_per_g", "rear_load_transfer_n_per_g"}) {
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

// The same references and bounds hold for a car of other mass, inertia, axle split, tyre,
// suspension and aero (assets/vehicles/compact.toml): they follow the parameters, not the sedan.
// Measured against the references: understeer 1.14, roll 0.993, load transfer 1.003 / 1.008;
// step steer peak 0.93, response 0.90, overshoot +3.6 points, yaw rate 0.93; gust 0.97 / 0.99.
TEST(Maneuver, TheDerivedBoundsHoldForTheSecondVehicle) {
  const physics::VehicleParams compact = VehicleParamsFrom(
      ResolveWithVehicle(BuildSchema(), std::nullopt,
                         {"vehicle.file=" + (AssetDir() / "vehicles/compact.toml").string()}));
  ASSERT_EQ(compact.name, "compact");
  ExpectUndersteerIsThePrediction(compact);
  ExpectLoadTransferFollowsTheRollStiffness(compact);
  ExpectStepSteerMatchesTheSingleTrackModel(compact);
  ExpectGustMatchesTheAeroTable(compact);
}

TEST(Maneuver, UnknownNameIsAnError) {
  EXPECT_THROW(RunManeuver("barrel-roll", Sedan(), {}), std::invalid_argument);
}

}  // namespace
}  // namespace teleopsim::app
