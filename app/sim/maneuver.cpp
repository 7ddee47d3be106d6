#include "app/sim/maneuver.h"

#include <cmath>
#include <cstdio>
#include <functional>
#include <stdexcept>

#include "control/disturbance_estimator.h"
#include "control/speed_controller.h"
#include "physics/environment.h"
#include "physics/units.h"
#include "physics/vehicle.h"

namespace teleopsim::app {
namespace {

using physics::Environment;
using physics::Vehicle;
using physics::VehicleCommand;
using physics::VehicleState;
using units::kDegPerRad;
using units::kGravity;
using units::kMpsPerKmh;

constexpr double kRecordPeriod = 0.01;  // s: the 100 Hz timeseries

constexpr const char* kHeader =
    "t,x,y,z,roll,pitch,yaw,vx,vy,yaw_rate,ax,ay,steer_wheel_deg,road_wheel_deg,fz_fl,fz_fr,"
    "fz_rl,fz_rr,speed,omega_fl,omega_fr,omega_rl,omega_rr,wind_x,wind_y,case\n";

// Steps one car and keeps its 100 Hz samples (for the figures) and CSV rows (for the file).
class Run {
 public:
  Run(const physics::VehicleParams& params, const Environment& env, double dt, std::string name,
      std::string* csv)
      : vehicle_(params, env, dt), name_(std::move(name)), csv_(csv) {}

  Vehicle& vehicle() { return vehicle_; }
  const std::vector<VehicleState>& samples() const { return samples_; }

  // steps while `until` is false, for at most `max_time` of simulated time
  void Drive(double max_time, const std::function<VehicleCommand(const VehicleState&)>& driver,
             const std::function<bool(const VehicleState&)>& until = nullptr) {
    const double dt = vehicle_.dt();
    const auto record_every = std::max<long>(1, std::lround(kRecordPeriod / dt));
    const long steps = std::lround(max_time / dt);
    for (long i = 0; i < steps; ++i) {
      const VehicleState& s = vehicle_.state();
      if (step_count_ % record_every == 0)
        Record(s);
      if (until && until(s))
        return;
      vehicle_.Step(driver(s));
      ++step_count_;
      if (!std::isfinite(vehicle_.state().p_WB.sum() + vehicle_.state().v_B.sum())) {
        throw std::runtime_error("maneuver case '" + name_ + "': the state became NaN at t = " +
                                 std::to_string(vehicle_.state().t) + " s");
      }
    }
  }

 private:
  void Record(const VehicleState& s) {
    samples_.push_back(s);
    char row[640];
    const auto& w = s.wheels;
    std::snprintf(row, sizeof row,
                  "%.3f,%.6f,%.6f,%.6f,%.7f,%.7f,%.7f,%.5f,%.5f,%.6f,%.5f,%.5f,%.4f,%.5f,%.2f,%.2f,"
                  "%.2f,%.2f,%.5f,%.4f,%.4f,%.4f,%.4f,%.3f,%.3f,%s\n",
                  s.t, s.p_WB.x(), s.p_WB.y(), s.p_WB.z(), s.roll, s.pitch, s.yaw, s.v_B.x(),
                  s.v_B.y(), s.omega_B.z(), s.accel_H.x(), s.accel_H.y(),
                  s.steer_wheel * kDegPerRad, s.road_wheel * kDegPerRad, w[0].fz, w[1].fz, w[2].fz,
                  w[3].fz, s.speed(), w[0].omega, w[1].omega, w[2].omega, w[3].omega, s.wind_W.x(),
                  s.wind_W.y(), name_.c_str());
    csv_->append(row);
  }

  Vehicle vehicle_;
  std::string name_;
  std::string* csv_;
  std::vector<VehicleState> samples_;
  long step_count_ = 0;
};

std::string Hex(std::uint64_t value) {
  char buffer[24];
  std::snprintf(buffer, sizeof buffer, "%016llx", static_cast<unsigned long long>(value));
  return buffer;
}

// least-squares slope of y over x
double Slope(const std::vector<double>& x, const std::vector<double>& y) {
  const double n = static_cast<double>(x.size());
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sx += x[i];
    sy += y[i];
    sxx += x[i] * x[i];
    sxy += x[i] * y[i];
  }
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

// first time after `after` that value(s) rises through `level`, interpolated between samples
double Crossing(const std::vector<VehicleState>& samples,
                const std::function<double(const VehicleState&)>& value, double level,
                double after) {
  for (std::size_t i = 1; i < samples.size(); ++i) {
    const double a = value(samples[i - 1]), b = value(samples[i]);
    if (samples[i].t > after && a < level && b >= level) {
      return samples[i - 1].t + (level - a) / (b - a) * (samples[i].t - samples[i - 1].t);
    }
  }
  return std::nan("");
}

VehicleCommand Hold(double steer_wheel, double accel) {
  return {steer_wheel, accel};
}

// ---- the maneuvers ----

nlohmann::ordered_json Static(const physics::VehicleParams& p, const ManeuverSettings& m,
                              std::string* csv) {
  const Environment env(1.0);
  Run run(p, env, m.dt, "static", csv);
  run.vehicle().Reset({});
  run.Drive(3.0, [](const VehicleState&) { return Hold(0.0, 0.0); });
  // mean loads over the last second
  std::array<double, physics::kWheels> fz{};
  int n = 0;
  for (const VehicleState& s : run.samples()) {
    if (s.t < 2.0)
      continue;
    for (int w = 0; w < physics::kWheels; ++w)
      fz[w] += s.wheels[w].fz;
    ++n;
  }
  const std::array<double, physics::kWheels> expected = {
      0.5 * p.front_axle_mass_kg * kGravity, 0.5 * p.front_axle_mass_kg * kGravity,
      0.5 * p.rear_axle_mass_kg * kGravity, 0.5 * p.rear_axle_mass_kg * kGravity};
  nlohmann::ordered_json out;
  double sum = 0.0, worst = 0.0;
  const char* names[] = {"fl", "fr", "rl", "rr"};
  for (int w = 0; w < physics::kWheels; ++w) {
    fz[w] /= n;
    sum += fz[w];
    worst = std::max(worst, std::abs(fz[w] / expected[w] - 1.0));
    out["fz_" + std::string(names[w]) + "_n"] = fz[w];
    out["fz_" + std::string(names[w]) + "_expected_n"] = expected[w];
  }
  out["max_load_error_pct"] = 100.0 * worst;
  out["sum_fz_over_mg"] = sum / (p.mass_kg * kGravity);
  out["ride_height_m"] = run.samples().back().p_WB.z();
  out["final_speed_mps"] = run.samples().back().speed();
  out["state_hash"] = Hex(run.vehicle().StateHash());
  return out;
}

nlohmann::ordered_json Launch(const physics::VehicleParams& p, const ManeuverSettings& m,
                              std::string* csv) {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (double mu : m.mu_list) {
    const Environment env(mu);
    Run run(p, env, m.dt, "mu=" + std::to_string(mu).substr(0, 4), csv);
    run.vehicle().Reset({});
    run.Drive(
        15.0, [&](const VehicleState&) { return Hold(0.0, p.powertrain.max_accel_mps2); },
        [](const VehicleState& s) { return s.v_B.x() > 30.0 * kMpsPerKmh; });
    // mean acceleration from 5 to 25 km/h (below the power limit)
    double t1 = -1, t2 = -1;
    for (const VehicleState& s : run.samples()) {
      if (t1 < 0 && s.v_B.x() >= 5.0 * kMpsPerKmh)
        t1 = s.t;
      if (t2 < 0 && s.v_B.x() >= 25.0 * kMpsPerKmh)
        t2 = s.t;
    }
    const double accel = t2 > t1 && t1 >= 0 ? 20.0 * kMpsPerKmh / (t2 - t1) : 0.0;
    const double l = p.wheelbase();
    // FWD, traction limited: front load m g lR / L less the transfer mu m g h / L
    const double expected = mu * kGravity * (p.cg_to_rear_m / l) / (1.0 + mu * p.cg_height_m / l);
    out.push_back({{"mu", mu},
                   {"accel_mps2", accel},
                   {"expected_mps2", expected},
                   {"ratio", accel / expected},
                   {"state_hash", Hex(run.vehicle().StateHash())}});
  }
  return out;
}

nlohmann::ordered_json Brake(const physics::VehicleParams& p, const ManeuverSettings& m,
                             std::string* csv) {
  constexpr double kStartSpeed = 100.0 * kMpsPerKmh;
  constexpr double kStopped = 0.05;  // m/s
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (double mu : m.mu_list) {
    const Environment env(mu);
    Run run(p, env, m.dt, "mu=" + std::to_string(mu).substr(0, 4), csv);
    run.vehicle().Reset({.speed = kStartSpeed});
    const Eigen::Vector3d start = run.vehicle().state().p_WB;
    auto brake = [&](const VehicleState&) { return Hold(0.0, -p.powertrain.max_decel_mps2); };
    run.Drive(30.0, brake, [](const VehicleState& s) { return s.speed() < kStopped; });
    const double distance = (run.vehicle().state().p_WB - start).head<2>().norm();
    const double stop_time = run.vehicle().state().t;
    // held on the brakes a while longer: a stopped car must stay still
    run.Drive(1.0, brake);
    const double creep = (run.vehicle().state().p_WB - start).head<2>().norm() - distance;
    const double expected = kStartSpeed * kStartSpeed / (2.0 * mu * kGravity);
    out.push_back({{"mu", mu},
                   {"distance_m", distance},
                   {"expected_m", expected},
                   {"ratio", distance / expected},
                   {"stop_time_s", stop_time},
                   {"creep_after_stop_m", creep},
                   {"state_hash", Hex(run.vehicle().StateHash())}});
  }
  return out;
}

// ISO 4138 style, constant speed with a slow steer ramp until the lateral acceleration saturates.
nlohmann::ordered_json SteadyCircle(const physics::VehicleParams& p, const ManeuverSettings& m,
                                    std::string* csv) {
  constexpr double kRampRate = 4.0 / kDegPerRad;  // steering wheel, rad/s: quasi-steady
  const double v = m.circle_speed_kmh * kMpsPerKmh;
  const Environment env(1.0);
  Run run(p, env, m.dt, "circle", csv);
  run.vehicle().Reset({.speed = v});
  control::SpeedController speed({});
  const double dt = m.dt;
  double ay_max = 0.0;
  run.Drive(
      90.0,
      [&](const VehicleState& s) {
        return Hold(std::max(0.0, s.t - 1.0) * kRampRate, speed.Step(v, s.v_B.x(), dt));
      },
      [&](const VehicleState& s) {
        ay_max = std::max(ay_max, s.accel_H.y());
        // past the limit: the lateral acceleration no longer grows with steer
        return s.t > 5.0 && s.accel_H.y() < 0.9 * ay_max;
      });
  // linear range 0.1-0.4 g: understeer gradient (road wheel) and roll gradient
  std::vector<double> ay_g, delta_deg, roll_deg, ay_all, transfer_front, transfer_rear;
  for (const VehicleState& s : run.samples()) {
    ay_all.push_back(s.accel_H.y());
    const double g = s.accel_H.y() / kGravity;
    if (s.t > 1.5 && g > 0.1 && g < 0.4) {
      ay_g.push_back(g);
      // the driver's input through the overall ratio, as ISO 4138 (compliance is part of the car)
      delta_deg.push_back(s.steer_wheel / p.steering.ratio * kDegPerRad);
      roll_deg.push_back(s.roll * kDegPerRad);
      // lateral load transfer of each axle: the load each outer (right) wheel gains, N
      const auto& w = s.wheels;
      transfer_front.push_back(0.5 * (w[physics::kFR].fz - w[physics::kFL].fz));
      transfer_rear.push_back(0.5 * (w[physics::kRR].fz - w[physics::kRL].fz));
    }
  }
  // the peak of a 0.5 s moving mean, so one noisy sample does not set it
  double peak = 0.0;
  const std::size_t window = 50;
  for (std::size_t i = window; i <= ay_all.size(); ++i) {
    double sum = 0.0;
    for (std::size_t k = i - window; k < i; ++k)
      sum += ay_all[k];
    peak = std::max(peak, sum / static_cast<double>(window));
  }
  const double ackermann_deg_per_g = p.wheelbase() / (v * v) * kGravity * kDegPerRad;
  nlohmann::ordered_json out;
  out["speed_mps"] = v;
  out["understeer_gradient_deg_per_g"] = Slope(ay_g, delta_deg) - ackermann_deg_per_g;
  out["roll_gradient_deg_per_g"] = Slope(ay_g, roll_deg);
  out["max_ay_mps2"] = peak;
  out["max_ay_over_mu_g"] = peak / kGravity;
  out["samples_in_linear_range"] = ay_g.size();
  out["state_hash"] = Hex(run.vehicle().StateHash());
  out["front_load_transfer_n_per_g"] = Slope(ay_g, transfer_front);
  out["rear_load_transfer_n_per_g"] = Slope(ay_g, transfer_rear);
  return out;
}

// ISO 7401 style step steer: the actuator ramps at its limit to a fixed steering-wheel angle.
nlohmann::ordered_json StepSteer(const physics::VehicleParams& p, const ManeuverSettings& m,
                                 std::string* csv) {
  constexpr double kStepTime = 1.0;  // s
  constexpr double kDuration = 6.0;  // s
  const double v = m.step_steer_speed_kmh * kMpsPerKmh;
  // steering-wheel angle for the target lateral acceleration by the linear single-track model
  // with the car's nominal understeer gradient, the one the grip estimate corrects for (the
  // result reports the acceleration reached)
  const double understeer = control::DisturbanceEstimatorParams{}.understeer_deg_per_g;
  const double delta_road =
      (p.wheelbase() / (v * v) + understeer / kDegPerRad / kGravity) * m.step_steer_ay;
  const double target = delta_road * p.steering.ratio;
  const Environment env(1.0);
  Run run(p, env, m.dt, "step", csv);
  run.vehicle().Reset({.speed = v});
  control::SpeedController speed({});
  const double dt = m.dt;
  run.Drive(kDuration, [&](const VehicleState& s) {
    return Hold(s.t >= kStepTime ? target : 0.0, speed.Step(v, s.v_B.x(), dt));
  });
  const auto& samples = run.samples();
  double r_ss = 0.0, ay_ss = 0.0;
  int n = 0;
  for (const VehicleState& s : samples) {
    if (s.t >= kDuration - 1.0) {
      r_ss += s.omega_B.z();
      ay_ss += s.accel_H.y();
      ++n;
    }
  }
  r_ss /= n;
  ay_ss /= n;
  const double t50 = Crossing(
      samples, [](const VehicleState& s) { return s.steer_wheel; }, 0.5 * target, 0.0);
  const double t90 = Crossing(
      samples, [](const VehicleState& s) { return s.omega_B.z(); }, 0.9 * r_ss, t50);
  double t_peak = 0, r_peak = 0;
  for (const VehicleState& s : samples) {
    if (s.omega_B.z() > r_peak) {
      r_peak = s.omega_B.z();
      t_peak = s.t;
    }
  }
  nlohmann::ordered_json out;
  out["speed_mps"] = v;
  out["steer_wheel_deg"] = target * kDegPerRad;
  out["steady_yaw_rate_dps"] = r_ss * kDegPerRad;
  out["steady_ay_mps2"] = ay_ss;
  out["response_time_s"] = t90 - t50;
  out["peak_response_time_s"] = t_peak - t50;
  out["overshoot_pct"] = 100.0 * (r_peak / r_ss - 1.0);
  out["state_hash"] = Hex(run.vehicle().StateHash());
  return out;
}

// Straight run through a crosswind gust from the left at constant (zero) steering.
nlohmann::ordered_json Gust(const physics::VehicleParams& p, const ManeuverSettings& m,
                            std::string* csv) {
  constexpr double kLength = 1500.0;  // m of straight road
  constexpr double kCenter = 700.0;   // m: the gust centre
  physics::TrackDef def;
  def.name = "gust";
  def.regions = {"straight"};
  physics::SegmentDef straight;
  straight.region = "straight";
  straight.length_m = kLength;
  straight.gust = physics::GustDef{.peak_mps = m.gust_peak_mps,
                                   .base_mps = 0.0,
                                   .length_m = m.gust_length_m,
                                   .center_m = kCenter,
                                   .from_side = +1};
  def.segments = {straight};
  const physics::Track track(def, 0.1);
  const Environment env(track);
  const double v = m.gust_speed_kmh * kMpsPerKmh;
  Run run(p, env, m.dt, "gust", csv);
  run.vehicle().Reset({.speed = v});
  control::SpeedController speed({});
  const double dt = m.dt;
  const double t_center = kCenter / v;
  run.Drive(t_center + 3.0,
            [&](const VehicleState& s) { return Hold(0.0, speed.Step(v, s.v_B.x(), dt)); });
  double peak_r = 0.0, peak_ay = 0.0, drift = 0.0;
  for (const VehicleState& s : run.samples()) {
    if (std::abs(s.omega_B.z()) > std::abs(peak_r))
      peak_r = s.omega_B.z();
    if (std::abs(s.accel_H.y()) > std::abs(peak_ay))
      peak_ay = s.accel_H.y();
    if (s.t <= t_center + 1.0)
      drift = s.p_WB.y();
  }
  nlohmann::ordered_json out;
  out["speed_mps"] = v;
  out["gust_peak_mps"] = m.gust_peak_mps;
  out["gust_length_m"] = m.gust_length_m;
  out["peak_yaw_rate_dps"] = peak_r * kDegPerRad;
  out["peak_ay_mps2"] = peak_ay;
  out["drift_1s_after_centre_m"] = drift;
  // the gust blows from the left, toward -y: downwind is a negative drift and yaw
  out["downwind"] = drift < 0.0 && peak_r < 0.0 && peak_ay < 0.0;
  out["state_hash"] = Hex(run.vehicle().StateHash());
  return out;
}

nlohmann::ordered_json SlopeHold(const physics::VehicleParams& p, const ManeuverSettings& m,
                                 std::string* csv) {
  const Environment env(1.0, m.slope_grade);
  Run run(p, env, m.dt, "slope", csv);
  run.vehicle().Reset({});
  auto hold = [&](const VehicleState&) { return Hold(0.0, -p.powertrain.max_decel_mps2); };
  run.Drive(2.0, hold);  // the tread springs take up the slope force
  const Eigen::Vector3d settled = run.vehicle().state().p_WB;
  double max_speed = 0.0;
  run.Drive(8.0, [&](const VehicleState& s) {
    max_speed = std::max(max_speed, s.speed());
    return hold(s);
  });
  nlohmann::ordered_json out;
  out["grade"] = m.slope_grade;
  out["creep_m"] = (run.vehicle().state().p_WB - settled).norm();
  out["max_speed_after_settling_mps"] = max_speed;
  out["state_hash"] = Hex(run.vehicle().StateHash());
  return out;
}

// The steering actuator from 0 to 180 deg at the steering wheel.
nlohmann::ordered_json ActuatorStep(const physics::VehicleParams& p, const ManeuverSettings& m,
                                    std::string* csv) {
  constexpr double kStepTime = 0.1;  // s
  constexpr double kTarget = 180.0 / kDegPerRad;
  const Environment env(1.0);
  Run run(p, env, m.dt, "actuator", csv);
  run.vehicle().Reset({.speed = 5.0});
  // the ramp's slope by least squares over 10-90 % of the travel, at the plant rate
  std::vector<double> ramp_t, ramp_angle;
  double t_done = -1;
  run.Drive(1.0, [&](const VehicleState& s) {
    if (s.steer_wheel >= 0.1 * kTarget && s.steer_wheel <= 0.9 * kTarget) {
      ramp_t.push_back(s.t);
      ramp_angle.push_back(s.steer_wheel * kDegPerRad);
    }
    if (t_done < 0 && s.steer_wheel >= kTarget - 1e-9)
      t_done = s.t;
    return Hold(s.t >= kStepTime - 1e-12 ? kTarget : 0.0, 0.0);
  });
  nlohmann::ordered_json out;
  out["limit_dps"] = p.steering.rate_limit_dps;
  out["rate_dps"] = Slope(ramp_t, ramp_angle);
  out["time_to_target_s"] = t_done - kStepTime;
  out["final_deg"] = run.vehicle().state().steer_wheel * kDegPerRad;
  out["state_hash"] = Hex(run.vehicle().StateHash());
  return out;
}

using ManeuverFn = nlohmann::ordered_json (*)(const physics::VehicleParams&,
                                              const ManeuverSettings&, std::string*);
struct Entry {
  const char* name;
  ManeuverFn run;
};
constexpr Entry kManeuvers[] = {
    {"static", Static},        {"launch", Launch},
    {"brake", Brake},          {"steady-circle", SteadyCircle},
    {"step-steer", StepSteer}, {"gust", Gust},
    {"slope-hold", SlopeHold}, {"actuator-step", ActuatorStep},
};

}  // namespace

const std::vector<std::string>& ManeuverNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const Entry& e : kManeuvers)
      out.emplace_back(e.name);
    return out;
  }();
  return names;
}

ManeuverOutput RunManeuver(const std::string& name, const physics::VehicleParams& params,
                           const ManeuverSettings& settings) {
  for (const Entry& e : kManeuvers) {
    if (name == e.name) {
      ManeuverOutput out;
      out.timeseries_csv = kHeader;
      out.summary["maneuver"] = name;
      out.summary["vehicle"] = params.name;
      out.summary["dt_s"] = settings.dt;
      out.summary["result"] = e.run(params, settings, &out.timeseries_csv);
      return out;
    }
  }
  std::string list;
  for (const std::string& n : ManeuverNames())
    list += (list.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown maneuver '" + name + "' (one of: " + list + ")");
}

}  // namespace teleopsim::app
