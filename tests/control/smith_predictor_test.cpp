// The nominal kinematic model and the operator-side Smith predictor (paper section II-B,
// docs/design.md section 6.3).
#include "control/smith_predictor.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>
#include <vector>

#include "control/kinematic_model.h"
#include "control/messages.h"
#include "physics/units.h"

namespace teleopsim::control {
namespace {

// Closed forms against the integrator: rounding only.
constexpr double kClosedFormPositionTol = 1e-9;  // m
constexpr double kClosedFormAngleTol = 1e-12;    // rad
constexpr double kSpeedTol = 1e-11;              // m/s
// A 10 ms step against a 1 ms step over a weaving 10 s drive (the integrator is fourth order).
constexpr double kStepSizePositionTol = 1e-8;  // m
// The exactness requirement when the plant is the nominal model...
constexpr double kExactPositionTol = 0.01;  // m
constexpr double kExactYawTol = 1e-3;       // rad
// ...and what the predictor achieves (integration accuracy): commands switching on the model grid
// instead of at their acting times would still pass the requirement, not this.
constexpr double kAchievedPositionTol = 1e-8;  // m
constexpr double kAchievedYawTol = 1e-9;       // rad
// One 80 ms step against the predictor's 5 ms steps.
constexpr double kOneStepPositionTol = 1e-7;  // m

constexpr double kOperatorPeriod = 1.0 / 30.0;  // s
constexpr double kSampleOffset = 0.0047;        // vehicle sampler phase against the operator, s
constexpr double kPlantDt = 0.001;              // s
constexpr double kMinDelay = 0.17;              // downlink delay range, s
constexpr double kMaxDelay = 0.30;

double Wrap(double angle) {
  return std::remainder(angle, 2.0 * std::numbers::pi);
}

double Distance(const Pose2& a, const Pose2& b) {
  return std::hypot(a.x - b.x, a.y - b.y);
}

// Weaving steering with more rate than the actuator has, and a speed step.
double WeavingSteer(double t) {
  return 0.25 * std::sin(2.0 * std::numbers::pi * 0.3 * t) +
         0.06 * std::sin(2.0 * std::numbers::pi * 1.1 * t + 0.5);
}
double SpeedProfile(double t) {
  return t < 12.0 ? 7.5 : 6.5;
}

// The vehicle in the loop tests: the kinematic model on a 1 ms grid, each command switching at
// exactly its acting time, optionally with disturbances the predictor does not know.
class Plant {
 public:
  Plant(const KinematicModelParams& params, const KinematicState& start, double road_wheel,
        double v_ref, double drag_mps2)
      : params_(params), state_(start), active_{road_wheel, v_ref}, drag_mps2_(drag_mps2) {}

  void Schedule(double t_act, double road_wheel, double v_ref) {
    pending_.push_back({t_act, {road_wheel, v_ref}});
  }

  void AdvanceTo(double t_end) {
    while (t_ < t_end) {
      while (!pending_.empty() && pending_.front().t_act <= t_) {
        active_ = pending_.front().command;
        pending_.pop_front();
      }
      double k = std::floor(t_ / kPlantDt) + 1.0;
      if (k * kPlantDt <= t_ + 1e-12) {
        k += 1.0;
      }
      double t_next = std::min(k * kPlantDt, t_end);
      if (!pending_.empty()) {
        t_next = std::min(t_next, pending_.front().t_act);
      }
      const double dt = t_next - t_;
      StepKinematic(params_, active_.road_wheel, active_.v_ref, dt, &state_);
      state_.speed -= drag_mps2_ * dt;
      t_ = t_next;
    }
  }

  const KinematicState& state() const { return state_; }

 private:
  struct Held {
    double road_wheel;
    double v_ref;
  };
  struct Timed {
    double t_act;
    Held command;
  };
  KinematicModelParams params_;
  KinematicState state_;
  Held active_;
  double drag_mps2_;
  double t_ = 0.0;
  std::deque<Timed> pending_;
};

struct LoopConfig {
  SmithPredictorParams predictor;
  KinematicModelParams plant;
  double drag_mps2 = 0.0;  // plant-only speed disturbance
  double duration_s = 20.0;
};

struct PredictionError {
  double t_p;
  double position;  // m
  double yaw;       // rad
};

struct LoopResult {
  std::vector<PredictionError> errors;
  double max_abs_road_wheel = 0.0;  // plant, rad
  double min_speed = std::numeric_limits<double>::infinity();
  double max_speed = 0.0;
  int stale_frames = 0;  // frames that arrived after a newer one, so were never used
};

// The closed loop of docs/design.md section 1 around the predictor: 30 Hz frames with a
// pseudo-random downlink delay, the operator at 30 Hz using the newest arrived frame, commands
// acting tau1 later. Each prediction is compared with the plant's pose at t_now + tau1.
LoopResult RunLoop(const LoopConfig& config) {
  const KinematicState start{{3.0, -2.0, 0.4}, 6.5, 0.0};
  SmithPredictor predictor(config.predictor);
  predictor.Reset(0.0, start, 0.0, SpeedProfile(0.0));
  Plant plant(config.plant, start, 0.0, SpeedProfile(0.0), config.drag_mps2);

  std::mt19937 rng(20240611);
  struct InFlight {
    double arrival;
    StateFrame frame;
  };
  struct Check {
    double t_p;
    Pose2 predicted;
  };
  std::vector<InFlight> in_flight;
  std::deque<Check> checks;
  StateFrame newest;
  bool have_frame = false;
  int next_sample = 0;
  LoopResult result;

  const int ticks = static_cast<int>(config.duration_s / kOperatorPeriod);
  for (int k = 0; k <= ticks; ++k) {
    const double t_now = k * kOperatorPeriod;
    // Vehicle side up to t_now, in time order: frame samples and the checks of earlier predictions.
    for (;;) {
      const double t_sample = kSampleOffset + next_sample * kOperatorPeriod;
      const double t_check =
          checks.empty() ? std::numeric_limits<double>::infinity() : checks.front().t_p;
      const double t_event = std::min(t_sample, t_check);
      if (t_event > t_now) {
        break;
      }
      plant.AdvanceTo(t_event);
      const KinematicState& s = plant.state();
      if (t_check <= t_sample) {
        result.errors.push_back({t_check, Distance(checks.front().predicted, s.X_WV),
                                 std::abs(Wrap(checks.front().predicted.yaw - s.X_WV.yaw))});
        checks.pop_front();
        continue;
      }
      const double u = static_cast<double>(rng()) / 4294967296.0;
      in_flight.push_back({t_sample + kMinDelay + (kMaxDelay - kMinDelay) * u,
                           {t_sample, s.X_WV, s.speed, s.road_wheel}});
      result.max_abs_road_wheel = std::max(result.max_abs_road_wheel, std::abs(s.road_wheel));
      result.min_speed = std::min(result.min_speed, s.speed);
      result.max_speed = std::max(result.max_speed, s.speed);
      ++next_sample;
    }
    // Operator side: the newest arrived frame.
    for (auto it = in_flight.begin(); it != in_flight.end();) {
      if (it->arrival > t_now) {
        ++it;
        continue;
      }
      if (!have_frame || it->frame.stamp > newest.stamp) {
        newest = it->frame;
        have_frame = true;
      } else {
        ++result.stale_frames;
      }
      it = in_flight.erase(it);
    }
    if (have_frame) {
      checks.push_back({t_now + config.predictor.tau1_s, predictor.Predict(newest, t_now)});
    }
    const double road_wheel = WeavingSteer(t_now);
    const double v_ref = SpeedProfile(t_now);
    predictor.CommandSent(t_now, road_wheel, v_ref);
    plant.Schedule(t_now + config.predictor.tau1_s, road_wheel, v_ref);
  }
  return result;
}

double MaxPositionError(const std::vector<PredictionError>& errors, double t_from = 0.0) {
  double max = 0.0;
  for (const PredictionError& e : errors) {
    if (e.t_p >= t_from) {
      max = std::max(max, e.position);
    }
  }
  return max;
}

double MaxYawError(const std::vector<PredictionError>& errors) {
  double max = 0.0;
  for (const PredictionError& e : errors) {
    max = std::max(max, e.yaw);
  }
  return max;
}

TEST(StepKinematic, StraightLineAtConstantSpeed) {
  const KinematicModelParams params;
  KinematicState s{{1.0, 2.0, 0.3}, 7.0, 0.0};
  constexpr double kDt = 0.005;
  constexpr int kSteps = 1000;
  for (int i = 0; i < kSteps; ++i) {
    StepKinematic(params, 0.0, 7.0, kDt, &s);
  }
  const double d = 7.0 * kDt * kSteps;
  EXPECT_NEAR(s.X_WV.x, 1.0 + d * std::cos(0.3), kClosedFormPositionTol);
  EXPECT_NEAR(s.X_WV.y, 2.0 + d * std::sin(0.3), kClosedFormPositionTol);
  EXPECT_NEAR(s.X_WV.yaw, 0.3, kClosedFormAngleTol);
  EXPECT_NEAR(s.speed, 7.0, kSpeedTol);
}

TEST(StepKinematic, ConstantSteerDrivesTheClosedFormCircle) {
  const KinematicModelParams params;
  constexpr double kDelta = 0.2;
  constexpr double kV = 7.0;
  const double beta = std::atan(params.cg_to_rear_m * std::tan(kDelta) / params.wheelbase_m);
  const double radius = params.wheelbase_m / (std::tan(kDelta) * std::cos(beta));
  for (const double dt : {0.001, 0.005, 0.01}) {
    SCOPED_TRACE(dt);
    const Pose2 X0{-4.0, 1.5, -0.7};
    KinematicState s{X0, kV, kDelta};
    const double course0 = X0.yaw + beta;
    const double cx = X0.x - radius * std::sin(course0);
    const double cy = X0.y + radius * std::cos(course0);
    const int steps = static_cast<int>(std::lround(3.0 / dt));
    for (int i = 0; i < steps; ++i) {
      StepKinematic(params, kDelta, kV, dt, &s);
    }
    const double t = steps * dt;
    const double course = course0 + kV * t / radius;
    EXPECT_NEAR(std::hypot(s.X_WV.x - cx, s.X_WV.y - cy), radius, kClosedFormPositionTol);
    EXPECT_NEAR(s.X_WV.x, cx + radius * std::sin(course), kClosedFormPositionTol);
    EXPECT_NEAR(s.X_WV.y, cy - radius * std::cos(course), kClosedFormPositionTol);
    EXPECT_NEAR(s.X_WV.yaw, X0.yaw + kV * t / radius, kClosedFormAngleTol);
  }
}

TEST(StepKinematic, ActuatorMovesAtExactlyTheRateLimitAndStopsAtTheBound) {
  const KinematicModelParams params;
  const double rate = 360.0 / 16.0 * units::kRadPerDeg;
  EXPECT_NEAR(RoadWheelRateLimit(params), rate, kClosedFormAngleTol);
  constexpr double kDt = 0.01;
  KinematicState s{{}, 5.0, 0.0};
  // Toward a command beyond the bound: rate * dt per step, then held at the bound.
  double previous = s.road_wheel;
  while (s.road_wheel < params.max_road_wheel_rad) {
    StepKinematic(params, 1.0, 5.0, kDt, &s);
    const double step = s.road_wheel - previous;
    if (s.road_wheel < params.max_road_wheel_rad) {
      EXPECT_NEAR(step, rate * kDt, kClosedFormAngleTol);
    } else {
      EXPECT_LE(step, rate * kDt + kClosedFormAngleTol);
    }
    previous = s.road_wheel;
  }
  StepKinematic(params, 1.0, 5.0, kDt, &s);
  EXPECT_EQ(s.road_wheel, params.max_road_wheel_rad);
  // Back down to a command inside the range: same rate, lands exactly on it.
  previous = s.road_wheel;
  for (int i = 0; i < 200; ++i) {
    StepKinematic(params, -0.1, 5.0, kDt, &s);
    if (s.road_wheel > -0.1) {
      EXPECT_NEAR(previous - s.road_wheel, rate * kDt, kClosedFormAngleTol);
    }
    previous = s.road_wheel;
  }
  EXPECT_EQ(s.road_wheel, -0.1);
}

TEST(StepKinematic, SpeedLoopSaturatesThenApproachesExponentially) {
  const KinematicModelParams params;
  // From 0 toward 10 m/s: 3 m/s^2 until the error is 3 / 1.5 = 2 m/s (t = 8 / 3 s), then
  // e(t) = 2 exp(-1.5 (t - 8 / 3)).
  const double t_sat = 8.0 / 3.0;
  auto closed_form = [&](double t) {
    return t < t_sat ? 3.0 * t : 10.0 - 2.0 * std::exp(-1.5 * (t - t_sat));
  };
  for (const double dt : {0.001, 0.01}) {
    SCOPED_TRACE(dt);
    KinematicState s;
    const int steps = static_cast<int>(std::lround(5.0 / dt));
    for (int i = 1; i <= steps; ++i) {
      StepKinematic(params, 0.0, 10.0, dt, &s);
      ASSERT_NEAR(s.speed, closed_form(i * dt), kSpeedTol) << i;
    }
    // Distance: the integral of the closed form.
    const double distance = 1.5 * t_sat * t_sat + 10.0 * (5.0 - t_sat) -
                            2.0 / 1.5 * (1.0 - std::exp(-1.5 * (5.0 - t_sat)));
    EXPECT_NEAR(s.X_WV.x, distance, kClosedFormPositionTol);
  }
  // Braking saturates at the deceleration bound.
  KinematicState s{{}, 10.0, 0.0};
  StepKinematic(params, 0.0, 0.0, 0.1, &s);
  EXPECT_NEAR(s.speed, 10.0 - 6.0 * 0.1, kSpeedTol);
}

TEST(StepKinematic, TenMillisecondStepMatchesOneMillisecond) {
  const KinematicModelParams params;
  KinematicState fine{{0.0, 0.0, 0.2}, 4.0, 0.0};
  KinematicState coarse = fine;
  for (int j = 0; j < 1000; ++j) {  // commands held over 10 ms
    const double t = j * 0.01;
    const double road_wheel = 1.5 * WeavingSteer(t);
    const double v_ref = t < 5.0 ? 9.0 : 3.0;
    StepKinematic(params, road_wheel, v_ref, 0.01, &coarse);
    for (int i = 0; i < 10; ++i) {
      StepKinematic(params, road_wheel, v_ref, 0.001, &fine);
    }
  }
  EXPECT_NEAR(fine.road_wheel, coarse.road_wheel, kClosedFormAngleTol);
  EXPECT_NEAR(fine.speed, coarse.speed, kSpeedTol);
  EXPECT_LT(Distance(fine.X_WV, coarse.X_WV), kStepSizePositionTol);
}

TEST(SmithPredictor, ExactWhenThePlantIsTheNominalModel) {
  for (const bool reinitialise : {false, true}) {
    for (const double model_dt : {0.001, 0.005, 0.01}) {
      SCOPED_TRACE(testing::Message() << "reinitialise " << reinitialise << " dt " << model_dt);
      LoopConfig config;
      config.predictor.reinitialise = reinitialise;
      config.predictor.model_dt_s = model_dt;
      const LoopResult r = RunLoop(config);
      // The run is a meaningful test: substantial steering at ~7 m/s, reordered frames.
      EXPECT_GT(r.max_abs_road_wheel, 0.25);
      EXPECT_GT(r.min_speed, 6.0);
      EXPECT_LT(r.max_speed, 8.0);
      EXPECT_GT(r.stale_frames, 10);
      EXPECT_GT(r.errors.size(), 500u);
      EXPECT_LT(MaxPositionError(r.errors), kExactPositionTol);
      EXPECT_LT(MaxYawError(r.errors), kExactYawTol);
      EXPECT_LT(MaxPositionError(r.errors), kAchievedPositionTol);
      EXPECT_LT(MaxYawError(r.errors), kAchievedYawTol);
    }
  }
}

TEST(SmithPredictor, WheelbaseErrorDefeatsBothModesEqually) {
  // The model's speed and steer follow the commands as the plant's do, so the longer wheelbase
  // only changes the motion over t_f..t_p, which both modes get wrong the same way.
  LoopConfig config;
  config.plant.wheelbase_m = 1.1 * config.predictor.model.wheelbase_m;
  const LoopResult free_running = RunLoop(config);
  config.predictor.reinitialise = true;
  const LoopResult reinitialised = RunLoop(config);
  EXPECT_GT(MaxPositionError(free_running.errors), 3.0 * kExactPositionTol);
  EXPECT_NEAR(MaxPositionError(free_running.errors), MaxPositionError(reinitialised.errors),
              1e3 * kAchievedPositionTol);
}

TEST(SmithPredictor, SpeedDisturbanceGrowsTheFreeRunningErrorOnly) {
  // An unmodelled drag (grade, headwind) slows the plant below the model's speed. The free model
  // never learns it; the re-initialised one starts from the frame's speed.
  LoopConfig config;
  config.drag_mps2 = 1.0;
  const LoopResult free_running = RunLoop(config);
  config.predictor.reinitialise = true;
  const LoopResult reinitialised = RunLoop(config);
  const double free_first = free_running.errors.front().position;
  const double free_late = MaxPositionError(free_running.errors, 5.0);
  const double reinit_max = MaxPositionError(reinitialised.errors);
  EXPECT_GT(free_late, 3.0 * free_first) << free_first;
  EXPECT_GT(free_late, 0.1);
  EXPECT_LT(reinit_max, 0.1);
  EXPECT_GT(free_late, 2.0 * reinit_max) << reinit_max;
}

TEST(SmithPredictor, ResetClearsTheScheduleAndTheHistory) {
  const SmithPredictorParams params;
  SmithPredictor used(params);
  used.Reset(0.0, {{0.0, 0.0, 0.0}, 7.0, 0.0}, 0.0, 7.0);
  StateFrame frame;
  for (int k = 0; k < 90; ++k) {  // 3 s of hard steering; the last commands are still in flight
    const double t = k * kOperatorPeriod;
    used.Predict(frame, t);
    used.CommandSent(t, 0.4, 9.0);
  }
  const double t0 = 2.99;  // the model is already at 3.027 s
  const KinematicState start{{10.0, -5.0, 1.0}, 5.0, 0.02};
  SmithPredictor fresh(params);
  used.Reset(t0, start, 0.05, 5.0);
  fresh.Reset(t0, start, 0.05, 5.0);
  EXPECT_EQ(used.model_time(), t0);
  EXPECT_EQ(used.model_state().X_WV.x, start.X_WV.x);
  EXPECT_EQ(used.model_state().X_WV.y, start.X_WV.y);
  EXPECT_EQ(used.model_state().speed, start.speed);
  EXPECT_EQ(used.model_state().X_WV.yaw, start.X_WV.yaw);
  EXPECT_EQ(used.model_state().road_wheel, start.road_wheel);

  // Before the first command acts the model holds the initial one, as the vehicle does.
  frame = {t0, start.X_WV, start.speed, start.road_wheel};
  const double t_now = t0 + 0.02;
  const Pose2 first = used.Predict(frame, t_now);
  KinematicState reference = start;
  StepKinematic(params.model, 0.05, 5.0, 0.02 + params.tau1_s, &reference);
  EXPECT_LT(Distance(first, reference.X_WV), kOneStepPositionTol);
  EXPECT_EQ(fresh.Predict(frame, t_now).x, first.x);

  // Identical afterwards, also for a frame older than the reset (no old poses to interpolate).
  StateFrame stale = frame;
  stale.stamp = t0 - 0.5;
  for (int k = 1; k < 30; ++k) {
    const double t = t_now + k * kOperatorPeriod;
    const StateFrame& f = k == 5 ? stale : frame;
    const Pose2 a = used.Predict(f, t);
    const Pose2 b = fresh.Predict(f, t);
    ASSERT_EQ(a.x, b.x) << k;
    ASSERT_EQ(a.y, b.y) << k;
    ASSERT_EQ(a.yaw, b.yaw) << k;
    used.CommandSent(t, -0.1, 6.0);
    fresh.CommandSent(t, -0.1, 6.0);
  }
}

TEST(SmithPredictor, CommandSentRunsTheFreeModelToTheActingTime) {
  const SmithPredictorParams params;
  SmithPredictor predictor(params);
  const KinematicState start{{1.0, 2.0, -0.5}, 6.0, 0.0};
  predictor.Reset(0.0, start, 0.08, 7.0);
  predictor.CommandSent(0.5, -0.2, 7.0);
  EXPECT_NEAR(predictor.model_time(), 0.5 + params.tau1_s, 1e-15);
  KinematicState reference = start;
  for (int i = 0; i < std::lround((0.5 + params.tau1_s) / 0.001); ++i) {
    StepKinematic(params.model, 0.08, 7.0, 0.001, &reference);
  }
  EXPECT_LT(Distance(predictor.model_state().X_WV, reference.X_WV), kAchievedPositionTol);
  EXPECT_NEAR(predictor.model_state().road_wheel, 0.08, kClosedFormAngleTol);
}

TEST(SmithPredictor, RejectsCommandsOutOfOrderOrActingInThePredictedPast) {
  SmithPredictor predictor{SmithPredictorParams{}};
  predictor.Reset(0.0, {}, 0.0, 5.0);
  predictor.CommandSent(0.1, 0.0, 5.0);
  EXPECT_THROW(predictor.CommandSent(0.05, 0.0, 5.0), std::invalid_argument);
  predictor.Predict(StateFrame{}, 0.5);
  EXPECT_THROW(predictor.CommandSent(0.4, 0.0, 5.0), std::invalid_argument);
  EXPECT_NO_THROW(predictor.CommandSent(0.5, 0.0, 5.0));
  SmithPredictorParams no_step;
  no_step.model_dt_s = 0.0;
  EXPECT_THROW(SmithPredictor{no_step}, std::invalid_argument);
}

}  // namespace
}  // namespace teleopsim::control
