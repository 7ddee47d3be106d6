#pragma once

#include <cstddef>
#include <vector>

#include "control/kinematic_model.h"
#include "control/messages.h"

namespace teleopsim::control {

struct SmithPredictorParams {
  KinematicModelParams model;  // the nominal vehicle
  double tau1_s = 0.060;       // uplink delay: a command acts tau1 after it is sent, s (60 ms)
  double model_dt_s = 0.005;   // model integration step, s (1 ms .. 10 ms)
  double history_s = 2.0;      // span of model poses and commands kept, s; > oldest frame age (0.3)
  bool reinitialise = false;   // re-initialise the model from each frame instead of running it free
};

// Operator-side Smith predictor, classic form (paper section II-B, docs/design.md section 6.3).
// | rate   | every operator tick, 30 Hz                                                        |
// | input  | the newest received StateFrame (stamp t_f, delayed by the downlink); the commands |
// |        | sent (CommandSent), each acting tau1 after it was sent                            |
// | state  | the schedule of the commands with their acting times; free running also the      |
// |        | nominal model and its pose history over history_s                                 |
// | output | predicted X_WV at t_p = t_now + tau1, when the command computed now will act      |
//
// Free running: X_pred = X_WV(t_f) o [X_M(t_f)^-1 o X_M(t_p)], the model's motion from t_f to t_p
// in its own frame at t_f applied in the vehicle's frame at t_f. The model is driven by the
// commands as the vehicle applies them, its step split at each acting time, so when the plant is
// the nominal model the prediction is exact up to the integration error.
//
// Re-initialised: the model restarts from the frame's pose, speed and road-wheel angle at t_f and
// runs with the scheduled commands to t_p; its pose there is the prediction.
//
// Per tick, call Predict(frame, t_now), then CommandSent(t_now, ...) with the command computed
// from it. Buffers are reused, so steady operation does not allocate.
class SmithPredictor {
 public:
  explicit SmithPredictor(const SmithPredictorParams& params);

  // Restarts the model at time t from the true state; drops the commands and the pose history (all
  // in-flight messages are flushed at a reset). The initial command acts until the first sent one.
  void Reset(double t, const KinematicState& start, double initial_road_wheel_cmd, double v_ref);

  // Records a command sent at t_sent; it acts from t_sent + tau1, up to which the free model is
  // advanced. Throws std::invalid_argument if it is older than the previous command or would act
  // before a time already predicted (t_sent before the last Predict's t_now).
  void CommandSent(double t_sent, double road_wheel_cmd, double v_ref);

  // Predicted pose of the vehicle at t_now + tau1 from the newest received frame. The yaw is the
  // frame's yaw plus the model's yaw change, so it keeps the frame's wrapping convention. A frame
  // older than history_s (before the oldest kept pose) uses the oldest kept pose.
  Pose2 Predict(const StateFrame& delayed, double t_now);

  // The model behind the last prediction (free running: the free model) and its time, s.
  const KinematicState& model_state() const { return model_; }
  double model_time() const { return model_t_; }
  const SmithPredictorParams& params() const { return params_; }

 private:
  // A FIFO over a vector: popping advances a head index and the consumed prefix is erased in bulk,
  // so steady use recycles the vector's capacity.
  template <typename T>
  class Fifo {
   public:
    void clear() {
      items_.clear();
      head_ = 0;
    }
    void push_back(const T& item) { items_.push_back(item); }
    void pop_front() {
      ++head_;
      if (head_ >= kMinCompaction && 2 * head_ >= items_.size()) {
        items_.erase(items_.begin(), items_.begin() + static_cast<std::ptrdiff_t>(head_));
        head_ = 0;
      }
    }
    std::size_t size() const { return items_.size() - head_; }
    const T& operator[](std::size_t i) const { return items_[head_ + i]; }
    const T& front() const { return items_[head_]; }
    const T& back() const { return items_.back(); }
    const T* begin() const { return items_.data() + head_; }
    const T* end() const { return items_.data() + items_.size(); }

   private:
    static constexpr std::size_t kMinCompaction = 64;
    std::vector<T> items_;
    std::size_t head_ = 0;
  };

  struct ScheduledCommand {
    double t_act = 0.0;  // acting time on the vehicle, s
    double road_wheel = 0.0;
    double v_ref = 0.0;
  };
  struct Sample {
    double t = 0.0;
    KinematicState state;
  };

  // Index of the command in effect at t.
  std::size_t ActiveCommand(double t) const;
  // Integrates *state from *t to t_end on the grid grid_origin + k model_dt, split at the acting
  // times; appends each step's end to the history if record.
  void Integrate(double grid_origin, double t_end, double* t, KinematicState* state, bool record);
  // Free model's pose at t within the history.
  Pose2 ModelPoseAt(double t) const;
  // Drops the poses and commands no longer needed for times after t_latest - history_s.
  void Trim(double t_latest);

  SmithPredictorParams params_;
  KinematicState model_;
  double model_t_ = 0.0;
  double grid_origin_ = 0.0;  // the free model steps on grid_origin_ + k model_dt, s
  double t_committed_ = 0.0;  // latest t_p predicted: commands must act at or after it, s
  Fifo<Sample> history_;
  Fifo<ScheduledCommand> commands_;  // sorted by t_act; the first is in effect at the horizon
};

}  // namespace teleopsim::control
