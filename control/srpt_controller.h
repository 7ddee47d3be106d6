#pragma once

#include <utility>
#include <vector>

#include "control/disturbance_estimator.h"
#include "control/messages.h"
#include "control/nmpc.h"
#include "physics/vehicle_state.h"

namespace teleopsim::control {

// The vehicle side of SRPT, stepped with the plant (1 / dt Hz):
// | input  | the car's own measurements (VehicleState: pose, velocities, IMU yaw rate, steering) |
// |        | and the newest received command (reference pose, V_ref)                           |
// | state  | the disturbance estimate (every step), the NMPC (every horizon / N = 20 ms), and   |
// |        | the last solve's commands, held until the next                                      |
// | output | road-wheel angle command and acceleration request                                   |
// It sees nothing of the track, its mu map or the wind.
struct SrptControllerParams {
  NmpcParams nmpc;
  DisturbanceEstimatorParams estimator;
  bool estimate_disturbance = true;  // feed the yaw-rate and lateral-velocity offsets to the NMPC
  double steer_ratio = 16.0;         // steering-wheel angle / road-wheel angle of the car
};

// Every solve's inputs, for replaying a run's NMPC load in a benchmark.
struct NmpcInputLog {
  NmpcParams params;
  std::vector<std::pair<NmpcMeasurement, NmpcReference>> inputs;
};

class SrptController {
 public:
  SrptController(const SrptControllerParams& params, double plant_dt);

  struct Output {
    double road_wheel_cmd = 0.0;        // rad
    double accel_cmd = 0.0;             // m/s^2
    const NmpcOutput* solve = nullptr;  // this step's solve, or nullptr between solves
  };
  Output Step(const physics::VehicleState& state, const Command& newest);
  // flushes the warm start, the estimate and the held commands (a vehicle reset)
  void Reset();
  const NmpcStats& stats() const { return nmpc_.stats(); }
  // what the last solve was given (the estimates included)
  const NmpcMeasurement& measurement() const { return measurement_; }
  // test hook: the next `count` solves fail
  void ForceFailures(int count) { nmpc_.ForceFailures(count); }
  // benchmark hook: append every solve's inputs to `log` (nullptr: off)
  void RecordInputs(NmpcInputLog* log);

 private:
  SrptControllerParams params_;
  double dt_;
  long steps_per_solve_;
  long step_ = 0;
  Nmpc nmpc_;
  DisturbanceEstimator estimator_;
  NmpcMeasurement measurement_;
  NmpcOutput last_;
  NmpcInputLog* log_ = nullptr;
};

}  // namespace teleopsim::control
