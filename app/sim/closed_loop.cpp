#include "app/sim/closed_loop.h"

#include <chrono>
#include <cmath>
#include <optional>
#include <stdexcept>

#include "app/sim/frame_schedule.h"
#include "app/sim/loop_params.h"
#include "app/sim/region_rules.h"
#include "control/delay_channel.h"
#include "control/drivers.h"
#include "control/human_operator.h"
#include "control/kinematic_model.h"
#include "control/reference_pose_decider.h"
#include "control/srpt_controller.h"
#include "physics/environment.h"
#include "physics/units.h"
#include "physics/vehicle.h"

namespace teleopsim::app {

namespace {

using control::Command;
using control::Pose2;
using control::StateFrame;
using physics::VehicleState;
using Phase = RunTiming::Phase;
using units::kMpsPerKmh;

// a message due at this step's time counts as arrived despite the rounding of t_send + delay
constexpr double kArrivalSlack = 1e-9;  // s

class ClosedLoop {
 public:
  ClosedLoop(const physics::Track& track, const physics::VehicleParams& vehicle,
             const RunSettings& settings, bool profile, FrameHook frames, HumanSteer human,
             const RunProbes& probes)
      : track_(track),
        frames_(std::move(frames)),
        human_steer_(std::move(human)),
        probes_(probes),
        params_(vehicle),
        settings_(settings),
        profile_(profile),
        environment_(track),
        vehicle_(vehicle, environment_, settings.dt),
        downlink_(control::DelayModel(settings.mode.delayed ? settings.downlink : NoDelay(),
                                      StreamSeed(settings.seed, 0))),
        uplink_(control::DelayModel(settings.mode.delayed ? settings.uplink : NoDelay(),
                                    StreamSeed(settings.seed, 1))),
        smith_(SmithParams(settings, vehicle)),
        speed_controller_(settings.speed),
        lookahead_(settings.lookahead_k2_s, MaxRoadWheel(vehicle)),
        stanley_(vehicle.cg_to_front_m, MaxRoadWheel(vehicle)),
        decider_(settings.decider_horizon_s, vehicle.cg_to_front_m),
        human_({.max_road_wheel_rad = MaxRoadWheel(vehicle), .wheelbase_m = vehicle.wheelbase()}),
        v_ref_(settings.speed_kmh * kMpsPerKmh),
        gain_(DriverGain(settings)),
        regions_(track, settings) {
    if (settings.mode.human && !human_steer_) {
      throw std::invalid_argument(std::string("mode ") + settings.mode.name +
                                  " needs a person (teleopsim-gui) or a recorded human input");
    }
    if (srpt()) {
      srpt_.emplace(SrptParams(settings, vehicle), settings.dt);
      srpt_->RecordInputs(probes.nmpc_inputs);
    }
    PlaceCar(0.0);
    steps_ = std::lround(settings_.max_time_s / settings_.dt);
    steps_per_second_ = std::lround(1.0 / settings_.dt);
    operator_rate_ = std::lround(settings_.operator_rate_hz);
    record_every_ = std::max<long>(1, std::lround(1.0 / (settings_.record_rate_hz * settings_.dt)));
    wall_start_ = Clock::now();
  }

  bool Step();
  bool done() const { return done_; }
  double time() const { return vehicle_.state().t; }
  FrameSample Sample() const { return MakeSample(vehicle_.state().t, Project()); }
  const std::vector<double>& solve_ms() const { return solve_ms_; }
  RunResult Finish();

 private:
  // puts the car on the centreline at s, aligned, at V_ref, and flushes every buffer
  void PlaceCar(double s);
  StateFrame Frame() const;
  bool srpt() const { return settings_.mode.driver == DriverKind::kReferencePose; }
  // the operator's three phases at one 30 Hz tick
  const StateFrame& ReceiveFrame(double t);
  Command Operate(const StateFrame& frame, double t);
  void SendCommand(const Command& command, double t);
  // the vehicle controller: steering-wheel angle and acceleration request for this step
  physics::VehicleCommand ControlVehicle(const Command& command, double t);
  void RecordSolve(double t, const control::NmpcOutput& solve,
                   const control::NmpcMeasurement& measured);
  void Record(double t, const physics::TrackProjection& proj);
  physics::TrackProjection Project() const;
  FrameSample MakeSample(double t, const physics::TrackProjection& proj) const;
  void EmitFrames(const physics::TrackProjection& proj);
  // with --profile, adds the time since the previous lap to `phase`
  void Lap(RunTiming::Phase phase);
  // the region rules and metrics after a step; false when the run is over
  bool CheckRegions(const physics::TrackProjection& proj, const VehicleState& after);

  using Clock = std::chrono::steady_clock;

  const physics::Track& track_;
  FrameSchedule frames_;
  const HumanSteer human_steer_;
  const RunProbes probes_;
  std::vector<control::Pose2> nmpc_path_;   // the latest solve's, for frames
  std::optional<double> lateral_capacity_;  // the latest solve's grip estimate, for frames
  bool failures_forced_ = false;
  const physics::VehicleParams params_;
  const RunSettings settings_;
  const bool profile_;
  physics::Environment environment_;
  physics::Vehicle vehicle_;
  control::DelayChannel<StateFrame> downlink_;
  control::DelayChannel<Command> uplink_;
  control::SmithPredictor smith_;
  control::SpeedController speed_controller_;
  control::LookaheadDriver lookahead_;
  control::StanleyDriver stanley_;
  control::ReferencePoseDecider decider_;
  control::HumanOperator human_;
  std::optional<control::SrptController> srpt_;
  const double v_ref_;
  const double gain_;
  long steps_ = 0;  // the max_time_s budget
  // the integer schedule: plant steps per second, operator ticks per second, steps per row
  long steps_per_second_ = 0, operator_rate_ = 0, record_every_ = 0;
  long n_ = 0;  // plant steps taken
  long operator_tick_ = 0;
  bool done_ = false;
  bool finished_ = false;
  Clock::time_point wall_start_, phase_start_;

  double s_hint_ = 0.0;
  RegionRules regions_;

  // what the operator last used, for the log
  double tau2_transit_ = 0.0, tau2_age_ = 0.0;
  Pose2 shown_;
  Pose2 predicted_;
  Pose2 reference_;  // the reference pose the vehicle tracks
  std::vector<TimeseriesSample> timeseries_;
  std::vector<NmpcSolveRecord> nmpc_solves_;
  std::vector<HumanInputSample> human_input_;
  std::vector<double> solve_ms_;
  RunTiming timing_;
};

void ClosedLoop::PlaceCar(double s) {
  const physics::CenterlinePoint c = track_.At(s);
  vehicle_.Reset({.p_W = c.p_W, .yaw = c.heading, .speed = v_ref_});
  s_hint_ = s;
  regions_.Placed(s, vehicle_.state().t);
  // flush in-flight messages, then prime both links as at a run start
  downlink_.Flush();
  uplink_.Flush();
  const StateFrame frame = Frame();
  downlink_.Prime(frame);
  uplink_.Prime(Command{frame.stamp, 0.0, v_ref_, frame.X_WV});
  smith_.Reset(frame.stamp, {frame.X_WV, frame.speed, 0.0}, 0.0, v_ref_);
  speed_controller_.Reset();
  lookahead_.Reset(s);
  stanley_.Reset(s);
  decider_.Reset(s);
  if (srpt_)
    srpt_->Reset();
  shown_ = predicted_ = reference_ = frame.X_WV;
}

StateFrame ClosedLoop::Frame() const {
  const VehicleState& v = vehicle_.state();
  return {v.t, {v.p_WB.x(), v.p_WB.y(), v.yaw}, v.v_B.x(), v.road_wheel};
}

const StateFrame& ClosedLoop::ReceiveFrame(double t) {
  // never null: primed at every placement
  const StateFrame* frame = downlink_.Receive(t + kArrivalSlack);
  tau2_transit_ = downlink_.current_transit();
  tau2_age_ = t - frame->stamp;  // the paper's tau2: the age of the frame in use
  return *frame;
}

Command ClosedLoop::Operate(const StateFrame& frame, double t) {
  shown_ = frame.X_WV;
  Command command{t, 0.0, v_ref_, {}};
  const double steer = settings_.mode.human ? human_steer_(t) : 0.0;
  if (settings_.mode.human)
    human_input_.push_back({.t = t, .steer = steer});
  if (srpt()) {
    // the round trip the operator knows: the constant uplink plus the frame's age
    const double tau = (settings_.mode.delayed ? smith_.params().tau1_s : 0.0) + tau2_age_;
    command.X_WR =
        settings_.mode.human
            ? human_.ReferencePose(frame.X_WV, decider_.LookaheadDistance(frame.speed, tau), steer)
            : decider_.Decide(track_, frame.X_WV, frame.speed, tau);
    return command;
  }
  Pose2 pose = frame.X_WV;
  if (settings_.mode.smith) {
    predicted_ = smith_.Predict(frame, t);
    pose = predicted_;
  }
  if (settings_.mode.driver == DriverKind::kHumanSteering) {
    command.road_wheel = human_.RoadWheel(steer);
    return command;
  }
  command.road_wheel = settings_.mode.driver == DriverKind::kLookahead
                           ? lookahead_.Steer(track_, pose, frame.speed, gain_)
                           : stanley_.Steer(track_, pose, frame.speed, gain_);
  return command;
}

void ClosedLoop::SendCommand(const Command& command, double t) {
  uplink_.Send(command, t);
  if (settings_.mode.smith)
    smith_.CommandSent(t, command.road_wheel, command.v_ref);
}

physics::VehicleCommand ClosedLoop::ControlVehicle(const Command& command, double t) {
  const VehicleState& state = vehicle_.state();
  if (srpt_) {
    reference_ = command.X_WR;
    if (probes_.forced_failures > 0 && !failures_forced_ && t >= probes_.forced_failures_at_s) {
      srpt_->ForceFailures(probes_.forced_failures);
      failures_forced_ = true;
    }
    const control::SrptController::Output out = srpt_->Step(state, command);
    if (out.solve != nullptr)
      RecordSolve(t, *out.solve, srpt_->measurement());
    return {out.road_wheel_cmd * params_.steering.ratio, out.accel_cmd};
  }
  return {command.road_wheel * params_.steering.ratio,
          speed_controller_.Step(command.v_ref, state.v_B.x(), settings_.dt)};
}

void ClosedLoop::RecordSolve(double t, const control::NmpcOutput& solve,
                             const control::NmpcMeasurement& measured) {
  solve_ms_.push_back(solve.solve_ms);
  nmpc_path_ = solve.path;
  lateral_capacity_ = measured.lateral_capacity;
  nmpc_solves_.push_back({.t = t,
                          .status = solve.status,
                          .iterations = solve.iterations,
                          .fallback = solve.fallback,
                          .solve_ms = solve.solve_ms,
                          .road_wheel_cmd = solve.road_wheel_cmd,
                          .accel_cmd = solve.accel_cmd,
                          .yaw_rate_offset = measured.yaw_rate_offset,
                          .lateral_velocity_offset = measured.lateral_velocity,
                          .lateral_capacity = measured.lateral_capacity,
                          .path = solve.path});
}

void ClosedLoop::Record(double t, const physics::TrackProjection& proj) {
  const VehicleState& v = vehicle_.state();
  const physics::CenterlinePoint c = track_.At(proj.s);
  // the wind across the road, positive toward the road's left
  const double wind = v.wind_W.dot(Eigen::Vector2d(-c.tangent_W.y(), c.tangent_W.x()));
  TimeseriesSample row{.t = t,
                       .s = proj.s,
                       .region = track_.regions()[track_.RegionAt(proj.s)].name,
                       .x = v.p_WB.x(),
                       .y = v.p_WB.y(),
                       .z = v.p_WB.z(),
                       .roll = v.roll,
                       .pitch = v.pitch,
                       .yaw = v.yaw,
                       .v = v.v_B.x(),
                       .steer_wheel = v.steer_wheel,
                       .road_wheel = v.road_wheel,
                       .cte = proj.lateral_m,
                       .heading_err = proj.heading_error,
                       .tau1 = uplink_.current_transit(),
                       .tau2_transit = tau2_transit_,
                       .tau2_age = tau2_age_,
                       .delayed = settings_.mode.delayed ? std::optional(shown_) : std::nullopt,
                       .predicted = settings_.mode.smith ? std::optional(predicted_) : std::nullopt,
                       .reference = srpt() ? std::optional(reference_) : std::nullopt,
                       .wind_across = wind};
  timeseries_.push_back(std::move(row));
}

physics::TrackProjection ClosedLoop::Project() const {
  const VehicleState& v = vehicle_.state();
  return track_.ProjectNear(v.p_WB.head<2>(), v.yaw, s_hint_);
}

FrameSample ClosedLoop::MakeSample(double t, const physics::TrackProjection& proj) const {
  const VehicleState& v = vehicle_.state();
  const physics::CenterlinePoint c = track_.At(proj.s);
  FrameSample f;
  f.t = t;
  f.X_WV = {v.p_WB.x(), v.p_WB.y(), v.yaw};
  f.speed = v.v_B.x();
  f.v_ref = v_ref_;
  f.steer_wheel = v.steer_wheel;
  f.road_wheel = v.road_wheel;
  f.cte = proj.lateral_m;
  f.region = track_.regions()[track_.RegionAt(proj.s)].name;
  f.tau1 = uplink_.current_transit();
  f.tau2 = tau2_age_;
  f.wind_across = v.wind_W.dot(Eigen::Vector2d(-c.tangent_W.y(), c.tangent_W.x()));
  if (settings_.mode.delayed)
    f.delayed = shown_;
  if (settings_.mode.smith)
    f.predicted = predicted_;
  if (srpt()) {
    f.reference = reference_;
    f.nmpc_path = nmpc_path_;
    f.lateral_capacity = lateral_capacity_;
  }
  return f;
}

void ClosedLoop::EmitFrames(const physics::TrackProjection& proj) {
  const double t = vehicle_.state().t;
  if (frames_.Due(t))
    frames_.Emit(t, MakeSample(t, proj));
}

void ClosedLoop::Lap(RunTiming::Phase phase) {
  if (!profile_)
    return;
  const auto now = Clock::now();
  timing_.phase_s[static_cast<std::size_t>(phase)] +=
      std::chrono::duration<double>(now - phase_start_).count();
  phase_start_ = now;
}

bool ClosedLoop::CheckRegions(const physics::TrackProjection& proj, const VehicleState& after) {
  const RegionRules::Verdict verdict = regions_.Check(proj, after.t, after.v_B.x(), settings_.dt);
  finished_ = verdict.finished;
  if (verdict.restart_s)
    PlaceCar(*verdict.restart_s);
  return !verdict.over;
}

bool ClosedLoop::Step() {
  if (done_)
    return false;
  const double dt = settings_.dt;
  const long n = n_++;
  const double t = static_cast<double>(n) * dt;
  if (profile_)
    phase_start_ = Clock::now();
  // the 30 Hz blocks run at steps round(k / rate), an exact integer schedule
  if (n == (operator_tick_ * steps_per_second_ * 2 + operator_rate_) / (2 * operator_rate_)) {
    ++operator_tick_;
    // sense: the vehicle's 30 Hz state sampler
    downlink_.Send(Frame(), t);
    Lap(Phase::kSense);
    // downlink: the newest frame that has arrived
    const StateFrame& frame = ReceiveFrame(t);
    Lap(Phase::kDownlink);
    // operator: the driver model (or the person) on the pose it is shown
    const Command command = Operate(frame, t);
    Lap(Phase::kOperator);
    // uplink: the command leaves; it acts tau1 later
    SendCommand(command, t);
    Lap(Phase::kUplink);
  }
  // vehicle controller: the newest command that has arrived; the speed loop (modes 1-6) or
  // the NMPC at 50 Hz (SRPT)
  const physics::VehicleCommand vehicle_command =
      ControlVehicle(*uplink_.Receive(t + kArrivalSlack), t);
  Lap(Phase::kVehicleController);
  // plant: one 1 ms step of the car
  vehicle_.Step(vehicle_command);
  Lap(Phase::kPlant);
  // record: metrics every step, a timeseries row at 100 Hz, frames, the region and reset rules
  const VehicleState& after = vehicle_.state();
  const physics::TrackProjection proj = Project();
  s_hint_ = proj.s;
  if ((n + 1) % record_every_ == 0)
    Record(after.t, proj);
  EmitFrames(proj);
  const bool more = CheckRegions(proj, after);
  Lap(Phase::kRecord);
  // at the end, lost in the last region, or out of time
  done_ = !more || n_ >= steps_;
  return !done_;
}

RunResult ClosedLoop::Finish() {
  done_ = true;
  RunResult result;
  result.regions = regions_.Regions();
  result.lap = regions_.Lap();
  result.resets = regions_.resets();
  result.finished = finished_;
  result.timeseries = std::move(timeseries_);
  result.human_input = std::move(human_input_);
  if (srpt_) {
    result.nmpc_solves = std::move(nmpc_solves_);
    result.nmpc = srpt_->stats();
  }
  timing_.sim_s = vehicle_.state().t;
  timing_.wall_s = std::chrono::duration<double>(Clock::now() - wall_start_).count();
  timing_.solve_ms = std::move(solve_ms_);
  result.timing = std::move(timing_);
  return result;
}

}  // namespace

struct ClosedLoopRun::Impl : ClosedLoop {
  using ClosedLoop::ClosedLoop;
};

ClosedLoopRun::ClosedLoopRun(const physics::Track& track, const physics::VehicleParams& vehicle,
                             const RunSettings& settings, bool profile, FrameHook frames,
                             HumanSteer human, const RunProbes& probes)
    : impl_(std::make_unique<Impl>(track, vehicle, settings, profile, std::move(frames),
                                   std::move(human), probes)) {}
ClosedLoopRun::~ClosedLoopRun() = default;
bool ClosedLoopRun::Step() {
  return impl_->Step();
}
bool ClosedLoopRun::done() const {
  return impl_->done();
}
double ClosedLoopRun::time() const {
  return impl_->time();
}
FrameSample ClosedLoopRun::Sample() const {
  return impl_->Sample();
}
const std::vector<double>& ClosedLoopRun::solve_ms() const {
  return impl_->solve_ms();
}
RunResult ClosedLoopRun::Finish() {
  return impl_->Finish();
}

RunResult RunClosedLoop(const physics::Track& track, const physics::VehicleParams& vehicle,
                        const RunSettings& settings, bool profile, const FrameHook& frames,
                        HumanSteer human, const RunProbes& probes) {
  ClosedLoopRun run(track, vehicle, settings, profile, frames, std::move(human), probes);
  while (run.Step()) {
  }
  return run.Finish();
}

}  // namespace teleopsim::app
