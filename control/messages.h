#pragma once

namespace teleopsim::control {

// A planar pose in the world frame W.
struct Pose2 {
  double x = 0.0;    // m
  double y = 0.0;    // m
  double yaw = 0.0;  // rad
};

// Downlink, vehicle -> operator, 30 Hz: what the camera/state stream shows of the car.
struct StateFrame {
  double stamp = 0.0;       // creation time on the vehicle, s
  Pose2 X_WV;               // pose of the vehicle (CG) in W
  double speed = 0.0;       // forward speed, m/s
  double road_wheel = 0.0;  // road-wheel steering angle, rad
};

// Uplink, operator -> vehicle, 30 Hz. Modes 1-6 send a road-wheel angle; SRPT a reference pose.
struct Command {
  double stamp = 0.0;       // creation time at the control station, s
  double road_wheel = 0.0;  // road-wheel steering angle command, rad (modes 1-6)
  double v_ref = 0.0;       // speed limit / reference, m/s
  Pose2 X_WR;               // reference pose in W (SRPT)
};

}  // namespace teleopsim::control
