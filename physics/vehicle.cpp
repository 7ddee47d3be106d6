#include "physics/vehicle.h"

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <btBulletDynamicsCommon.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstring>

#include "physics/aero.h"
#include "physics/units.h"

namespace teleopsim::physics {
namespace {

using units::kGravity;
using units::kRadPerDeg;

constexpr double kSpinSmoothing = 1.0;  // rad/s; rolling-resistance torque fades in below it
const Eigen::Vector3d kAxisDown_B(0.0, 0.0, -1.0);  // suspension travel direction in B

btVector3 ToBt(const Eigen::Vector3d& v) {
  return {v.x(), v.y(), v.z()};
}
Eigen::Vector3d ToEigen(const btVector3& v) {
  return {v.x(), v.y(), v.z()};
}

bool IsFront(int w) {
  return w == kFL || w == kFR;
}
bool IsLeft(int w) {
  return w == kFL || w == kRL;
}

}  // namespace

// Bullet's world and its collaborators; the world owns none of them.
struct Vehicle::BulletWorld {
  btDefaultCollisionConfiguration collision_config;
  btCollisionDispatcher dispatcher{&collision_config};
  btDbvtBroadphase broadphase;
  btMultiBodyConstraintSolver solver;
  btMultiBodyDynamicsWorld world{&dispatcher, &broadphase, &solver, &collision_config};
  std::unique_ptr<btMultiBody> body;
};

// Per-wheel quantities of one step, computed before the forces are applied.
struct Vehicle::Corner {
  Eigen::Vector3d center_W;
  Eigen::Vector3d velocity_W;  // of the contact point, moving with the hub
  Eigen::Vector3d contact_W;
  Eigen::Vector3d x_W;  // contact frame: along the wheel, to its left, ground normal
  Eigen::Vector3d y_W;
  double deflection = 0.0;  // tyre radial, m
  double rolling_radius = 0.0;
  double vx = 0.0;
  double vy = 0.0;
};

Vehicle::Vehicle(const VehicleParams& params, const Environment& environment, double dt)
    : params_(params),
      environment_(environment),
      dt_(dt),
      bullet_(std::make_unique<BulletWorld>()),
      actuator_(params.steering.rate_limit_dps * kRadPerDeg,
                params.steering.max_road_wheel_deg * kRadPerDeg * params.steering.ratio),
      drive_(params) {
  BuildMultiBody();
  Reset({});
}

Vehicle::~Vehicle() {
  bullet_->world.removeMultiBody(body_);
}

std::array<double, kWheels> Vehicle::StaticWheelLoads() const {
  std::array<double, kWheels> loads{};
  for (int w = 0; w < kWheels; ++w) {
    const AxleSuspensionParams& axle = IsFront(w) ? params_.front : params_.rear;
    loads[w] = preload_[w] + axle.unsprung_mass_kg * kGravity;
  }
  return loads;
}

void Vehicle::BuildMultiBody() {
  const VehicleParams& p = params_;
  const double lf = p.cg_to_front_m, lr = p.cg_to_rear_m, wheelbase = p.wheelbase();
  const double r0 = p.tyre.r0_m, kt = p.tyre.vertical_stiffness_npm;
  // corners relative to the whole-car CG (on the ground below it), and their loaded radii
  std::array<Eigen::Vector3d, kWheels> corner;
  std::array<double, kWheels> mass{};
  double unsprung_x = 0.0, unsprung_z = 0.0, unsprung_izz = 0.0;
  for (int w = 0; w < kWheels; ++w) {
    const AxleSuspensionParams& axle = IsFront(w) ? p.front : p.rear;
    const double axle_mass = IsFront(w) ? p.front_axle_mass_kg : p.rear_axle_mass_kg;
    const double loaded_radius = r0 - 0.5 * axle_mass * kGravity / kt;
    corner[w] = {IsFront(w) ? lf : -lr, (IsLeft(w) ? 0.5 : -0.5) * axle.track_m, loaded_radius};
    mass[w] = axle.unsprung_mass_kg;
    unsprung_x += mass[w] * corner[w].x();
    unsprung_z += mass[w] * corner[w].z();
    // a wheel-like disc: its own yaw inertia plus the parallel-axis term
    unsprung_izz += mass[w] * (0.25 * r0 * r0 + corner[w].head<2>().squaredNorm());
  }
  sprung_mass_ = p.mass_kg - (mass[0] + mass[1] + mass[2] + mass[3]);
  // the sprung CG is where the whole-car CG lands once the unsprung masses are taken out
  const double xs = -unsprung_x / sprung_mass_;
  sprung_cg_height_ = (p.mass_kg * p.cg_height_m - unsprung_z) / sprung_mass_;
  cg_offset_B_ = {-xs, 0.0, p.cg_height_m - sprung_cg_height_};
  const double sprung_izz = p.yaw_inertia_kgm2 - unsprung_izz - sprung_mass_ * xs * xs;
  for (int w = 0; w < kWheels; ++w) {
    pivot_B_[w] = corner[w] - Eigen::Vector3d(xs, 0.0, sprung_cg_height_);
    // each spring carries its share of the sprung weight, by lever about the sprung CG
    const double lever = IsFront(w) ? lr + xs : lf - xs;
    preload_[w] = 0.5 * sprung_mass_ * kGravity * lever / wheelbase;
    tyre_params_[w] = p.tyre;
    tyre_params_[w].corner_mass_kg = preload_[w] / kGravity + mass[w];
  }

  auto body = std::make_unique<btMultiBody>(
      kWheels, sprung_mass_,
      btVector3(p.sprung_roll_inertia_kgm2, p.sprung_pitch_inertia_kgm2, sprung_izz), false, false);
  for (int w = 0; w < kWheels; ++w) {
    const double m = mass[w];
    const btVector3 inertia(0.25 * m * r0 * r0, 0.5 * m * r0 * r0, 0.25 * m * r0 * r0);
    body->setupPrismatic(w, m, inertia, -1, btQuaternion::getIdentity(), ToBt(kAxisDown_B),
                         ToBt(pivot_B_[w]), btVector3(0, 0, 0), true);
  }
  body->finalizeMultiDof();
  // no numerical damping, no sleeping: every dissipation is modelled
  body->setLinearDamping(0.0);
  body->setAngularDamping(0.0);
  body->setCanSleep(false);
  body->setHasSelfCollision(false);
  body->setUseGyroTerm(true);
  body_ = body.get();
  bullet_->world.setGravity(btVector3(0, 0, 0));  // applied explicitly, with the ground slope
  bullet_->world.addMultiBody(body_);
  bullet_->body = std::move(body);
}

void Vehicle::Reset(const VehicleStart& start) {
  const Eigen::Vector3d n = environment_.ground_normal_W();
  const Eigen::Quaterniond q_WB =
      Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), n) *
      Eigen::Quaterniond(Eigen::AngleAxisd(start.yaw, Eigen::Vector3d::UnitZ()));
  const Eigen::Vector3d ground(start.p_W.x(), start.p_W.y(), environment_.GroundHeight(start.p_W));
  const Eigen::Vector3d p_WB =
      ground + q_WB * Eigen::Vector3d(-cg_offset_B_.x(), 0.0, sprung_cg_height_);
  const Eigen::Vector3d v_W = q_WB * Eigen::Vector3d(start.speed, 0.0, 0.0);
  const Eigen::Quaterniond q_BW = q_WB.conjugate();
  body_->setBasePos(ToBt(p_WB));
  body_->setWorldToBaseRot(btQuaternion(q_BW.x(), q_BW.y(), q_BW.z(), q_BW.w()));
  body_->setBaseVel(ToBt(v_W));
  body_->setBaseOmega(btVector3(0, 0, 0));
  for (int w = 0; w < kWheels; ++w) {
    body_->setJointPos(w, 0.0);
    body_->setJointVel(w, 0.0);
    const double r0 = params_.tyre.r0_m;
    const double deflection = r0 - pivot_B_[w].z() - sprung_cg_height_;
    omega_[w] = start.speed / (r0 - deflection / 3.0);
    slip_[w] = {};
    mu_hint_[w] = kNoHint;
  }
  wind_hint_.fill(kNoHint);
  // the state before the first step reports the static loads, not zero
  fz_ = StaticWheelLoads();
  tyre_ = {};
  for (int w = 0; w < kWheels; ++w) {
    const Eigen::Vector3d wheel_W = p_WB + q_WB * pivot_B_[w];
    mu_[w] = environment_.Mu(wheel_W.head<2>(), &mu_hint_[w]);
  }
  actuator_.Reset(0.0);
  drive_.Reset();
  front_lateral_force_ = 0.0;
  wheel_steer_ = {};
  last_drive_ = {};
  brake_torque_ = {};
  wind_W_ = Eigen::Vector2d::Zero();
  aero_side_force_ = 0.0;
  prev_v_W_ = v_W;
  UpdateState();
}

void Vehicle::Step(const VehicleCommand& command) {
  // actuator: the steering wheel moves toward the command within its rate limit; the road
  // wheels follow through the ratio, the Ackermann linkage and the lateral-force compliance
  actuator_.Step(command.steer_wheel, dt_);
  UpdateWheelSteer();

  // sense: wheel-speed slip for TC/ABS from the hub motion at the contact points
  std::array<Corner, kWheels> corners;
  std::array<double, kWheels> v_wheel{};
  for (int w = 0; w < kWheels; ++w) {
    corners[w] = ComputeCorner(w);
    v_wheel[w] = corners[w].vx;
  }
  const DriveControl::Torques torques =
      drive_.Step(command.accel_request, omega_, v_wheel, corners[kFL].rolling_radius, dt_);

  last_drive_ = torques.drive;

  // forces: tyres, wheel spins and suspension on the links; aero and gravity on the body
  ApplyCornerForces(corners, torques);
  ApplyBodyForces();

  // integrate: Bullet steps the multibody exactly once by dt (forces are cleared after it)
  bullet_->world.stepSimulation(dt_, 0);
  ++steps_;  // time as a step count times dt: every module's clock agrees exactly
  UpdateState();
}

void Vehicle::UpdateWheelSteer() {
  const SteeringParams& st = params_.steering;
  const double delta = actuator_.angle() / st.ratio;
  const double wheelbase = params_.wheelbase();
  const double half_track = 0.5 * params_.front.track_m * st.ackermann;
  const double t = std::tan(delta);
  const double compliance = st.compliance_rad_per_n * front_lateral_force_;
  // the inner wheel steers more: for a left turn (t > 0) that is the left one
  wheel_steer_[kFL] = std::atan(wheelbase * t / (wheelbase - half_track * t)) - compliance;
  wheel_steer_[kFR] = std::atan(wheelbase * t / (wheelbase + half_track * t)) - compliance;
  wheel_steer_[kRL] = 0.0;
  wheel_steer_[kRR] = 0.0;
}

Vehicle::Corner Vehicle::ComputeCorner(int w) const {
  const Eigen::Vector3d p_WB = ToEigen(body_->getBasePos());
  const Eigen::Matrix3d R_WB = RotationWB();
  const Eigen::Vector3d v_W = ToEigen(body_->getBaseVel());
  const Eigen::Vector3d omega_W = ToEigen(body_->getBaseOmega());
  const Eigen::Vector3d axis_W = R_WB * kAxisDown_B;
  const Eigen::Vector3d n = environment_.ground_normal_W();

  Corner c;
  c.center_W = p_WB + R_WB * (pivot_B_[w] + kAxisDown_B * body_->getJointPos(w));
  const Eigen::Vector3d hub_velocity_W =
      v_W + omega_W.cross(c.center_W - p_WB) + axis_W * body_->getJointVel(w);
  // the ground plane passes through the origin: the centre's height over it is center . n
  const double height = c.center_W.dot(n);
  c.deflection = params_.tyre.r0_m - height;
  c.contact_W = c.center_W - height * n;
  c.velocity_W = hub_velocity_W + omega_W.cross(c.contact_W - c.center_W);
  c.rolling_radius = params_.tyre.r0_m - std::max(0.0, c.deflection) / 3.0;
  const Eigen::Vector3d heading_W =
      R_WB * Eigen::Vector3d(std::cos(wheel_steer_[w]), std::sin(wheel_steer_[w]), 0.0);
  c.x_W = (heading_W - heading_W.dot(n) * n).normalized();
  c.y_W = n.cross(c.x_W);
  c.vx = c.velocity_W.dot(c.x_W);
  c.vy = c.velocity_W.dot(c.y_W);
  return c;
}

void Vehicle::ApplyCornerForces(const std::array<Corner, kWheels>& corners,
                                const DriveControl::Torques& torques) {
  const Eigen::Vector3d n = environment_.ground_normal_W();
  const Eigen::Vector3d gravity_W(0.0, 0.0, -kGravity);
  front_lateral_force_ = 0.0;
  for (int w = 0; w < kWheels; ++w) {
    const Corner& c = corners[w];
    const AxleSuspensionParams& axle = IsFront(w) ? params_.front : params_.rear;
    // tyre: a radial spring-damper that can only push, then the slip forces
    double fz = 0.0;
    if (c.deflection > 0.0) {
      fz = std::max(0.0, params_.tyre.vertical_stiffness_npm * c.deflection -
                             params_.tyre.vertical_damping_nspm * c.velocity_W.dot(n));
    }
    mu_[w] = environment_.Mu(c.contact_W.head<2>(), &mu_hint_[w]);
    tyre_[w] = StepTyre(tyre_params_[w], {fz, mu_[w], c.vx, c.vy, omega_[w] * c.rolling_radius},
                        dt_, &slip_[w]);
    fz_[w] = fz;
    if (IsFront(w))
      front_lateral_force_ += tyre_[w].fy;

    // wheel spin: drive, tyre and rolling-resistance torques, then the brake as Coulomb
    // friction that may stop the wheel within the step but never reverses it
    const double inertia = axle.wheel_inertia_kgm2;
    const double rolling = params_.powertrain.rolling_resistance * fz * c.rolling_radius *
                           std::tanh(omega_[w] / kSpinSmoothing);
    const double free_omega =
        omega_[w] + dt_ / inertia * (torques.drive[w] - tyre_[w].fx * c.rolling_radius - rolling);
    const double brake_stop = dt_ / inertia * torques.brake[w];
    double brake_on_wheel = 0.0;  // about the axle, N m
    if (std::abs(free_omega) <= brake_stop) {
      brake_on_wheel = -inertia * free_omega / dt_;
      omega_[w] = 0.0;
    } else {
      brake_on_wheel = -std::copysign(torques.brake[w], free_omega);
      omega_[w] = free_omega + dt_ / inertia * brake_on_wheel;
    }
    brake_torque_[w] = -brake_on_wheel;

    // the hub takes the contact force with its moment about the wheel centre, except the part
    // about the spin axle, which the wheel's spin takes; about the axle it gets the reactions of
    // the drive shaft and the brake instead (the rolling-resistance couple closes through the
    // ground)
    const Eigen::Vector3d f_W = tyre_[w].fx * c.x_W + tyre_[w].fy * c.y_W + fz * n;
    const Eigen::Vector3d axle_W = n.cross(c.x_W);
    const Eigen::Vector3d contact_moment_W = (c.contact_W - c.center_W).cross(f_W);
    const Eigen::Vector3d hub_moment_W = contact_moment_W - contact_moment_W.dot(axle_W) * axle_W -
                                         (torques.drive[w] + brake_on_wheel) * axle_W;
    body_->addLinkForce(w, ToBt(f_W + axle.unsprung_mass_kg * gravity_W));
    body_->addLinkTorque(w, ToBt(hub_moment_W));

    // suspension: preloaded spring, two-rate damper, anti-roll bar and end stops along the
    // travel axis (positive pushes the wheel down and the body up)
    const double q = body_->getJointPos(w);
    const double qdot = body_->getJointVel(w);
    const double q_other = body_->getJointPos(w ^ 1);  // the other wheel of the axle
    double force = preload_[w] - axle.spring_rate_npm * q -
                   (qdot > 0.0 ? axle.damping_rebound_nspm : axle.damping_bump_nspm) * qdot -
                   axle.anti_roll_nm_per_rad / (axle.track_m * axle.track_m) * (q - q_other);
    if (q < -axle.bump_travel_m)
      force += axle.stop_rate_npm * (-axle.bump_travel_m - q);
    if (q > axle.rebound_travel_m)
      force -= axle.stop_rate_npm * (q - axle.rebound_travel_m);
    body_->addJointTorque(w, force);
  }
}

Eigen::Matrix3d Vehicle::RotationWB() const {
  const btQuaternion q_BW = body_->getWorldToBaseRot();
  return Eigen::Quaterniond(q_BW.w(), q_BW.x(), q_BW.y(), q_BW.z()).conjugate().toRotationMatrix();
}

void Vehicle::ApplyBodyForces() {
  const Eigen::Matrix3d R_WB = RotationWB();
  const Eigen::Vector3d p_WB = ToEigen(body_->getBasePos());
  const Eigen::Vector3d v_W = ToEigen(body_->getBaseVel());
  const Eigen::Vector3d omega_W = ToEigen(body_->getBaseOmega());
  const double wheelbase = params_.wheelbase();

  // aero: each axle's share of the side load follows the wind at that axle station (a gust a
  // few metres long loads the front and rear differently); drag and roll use the mean
  std::array<AeroLoads, 2> station;
  Eigen::Vector2d wind_sum = Eigen::Vector2d::Zero();
  for (int a = 0; a < 2; ++a) {
    const double x = a == 0 ? params_.cg_to_front_m : -params_.cg_to_rear_m;
    const Eigen::Vector3d r_W = R_WB * (Eigen::Vector3d(x, 0.0, 0.0) + cg_offset_B_);
    const Eigen::Vector2d wind = environment_.Wind((p_WB + r_W).head<2>(), &wind_hint_[a]);
    wind_sum += wind;
    const Eigen::Vector3d air_W =
        Eigen::Vector3d(wind.x(), wind.y(), 0.0) - (v_W + omega_W.cross(r_W));
    station[a] = ComputeAero(params_.aero, R_WB.transpose() * air_W);
  }
  // side load as two axle forces: Y_f + Y_r = F_y and (Y_f - Y_r) L / 2 = M_z about the midpoint
  const double y_front = 0.5 * station[0].force_B.y() + station[0].moment_B.z() / wheelbase;
  const double y_rear = 0.5 * station[1].force_B.y() - station[1].moment_B.z() / wheelbase;
  Eigen::Vector3d force_B(0.5 * (station[0].force_B.x() + station[1].force_B.x()), y_front + y_rear,
                          0.0);
  Eigen::Vector3d moment_B(0.5 * (station[0].moment_B.x() + station[1].moment_B.x()), 0.0,
                           0.5 * (y_front - y_rear) * wheelbase);
  // the coefficients refer to a point on the road midway between the axles
  const Eigen::Vector3d ref_B =
      Eigen::Vector3d(0.5 * (params_.cg_to_front_m - params_.cg_to_rear_m), 0.0,
                      -params_.cg_height_m) +
      cg_offset_B_;
  moment_B += ref_B.cross(force_B);
  wind_W_ = 0.5 * wind_sum;
  aero_side_force_ = force_B.y();

  body_->addBaseForce(ToBt(R_WB * force_B + sprung_mass_ * Eigen::Vector3d(0.0, 0.0, -kGravity)));
  body_->addBaseTorque(ToBt(R_WB * moment_B));
}

void Vehicle::UpdateState() {
  const Eigen::Matrix3d R_WB = RotationWB();
  const Eigen::Vector3d v_W = ToEigen(body_->getBaseVel());
  const Eigen::Vector3d omega_W = ToEigen(body_->getBaseOmega());
  VehicleState& s = state_;
  s.t = static_cast<double>(steps_) * dt_;
  s.p_WB = ToEigen(body_->getBasePos());
  s.yaw = std::atan2(R_WB(1, 0), R_WB(0, 0));
  s.pitch = std::asin(std::clamp(-R_WB(2, 0), -1.0, 1.0));
  s.roll = std::atan2(R_WB(2, 1), R_WB(2, 2));
  s.v_B = R_WB.transpose() * v_W;
  s.omega_B = R_WB.transpose() * omega_W;
  const Eigen::Vector3d accel_W =
      steps_ > 0 ? Eigen::Vector3d((v_W - prev_v_W_) / dt_) : Eigen::Vector3d::Zero();
  prev_v_W_ = v_W;
  s.specific_force_B = R_WB.transpose() * (accel_W + Eigen::Vector3d(0.0, 0.0, kGravity));
  // the horizontal frame H: yawed with the car, z up
  const Eigen::Matrix3d R_WH =
      Eigen::AngleAxisd(s.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  s.accel_H = R_WH.transpose() * accel_W;
  s.steer_wheel = actuator_.angle();
  s.wheel_steer = wheel_steer_;
  s.road_wheel = 0.5 * (wheel_steer_[kFL] + wheel_steer_[kFR]);
  for (int w = 0; w < kWheels; ++w) {
    VehicleState::WheelState& ws = s.wheels[w];
    ws.omega = omega_[w];
    ws.fx = tyre_[w].fx;
    ws.fy = tyre_[w].fy;
    ws.fz = fz_[w];
    ws.slip_ratio = tyre_[w].slip_ratio;
    ws.slip_angle = tyre_[w].slip_angle;
    ws.mu = mu_[w];
    ws.travel = body_->getJointPos(w);
    ws.drive_torque = last_drive_[w];
    ws.brake_torque = brake_torque_[w];
  }
  s.wind_W = wind_W_;
  s.aero_side_force = aero_side_force_;
}

std::uint64_t Vehicle::StateHash() const {
  std::uint64_t hash = 1469598103934665603ull;
  auto mix = [&hash](double value) {
    std::uint64_t bits = 0;
    std::memcpy(&bits, &value, sizeof bits);
    for (int i = 0; i < 8; ++i) {
      hash ^= (bits >> (8 * i)) & 0xffu;
      hash *= 1099511628211ull;
    }
  };
  const btVector3 p = body_->getBasePos(), v = body_->getBaseVel(), o = body_->getBaseOmega();
  const btQuaternion q = body_->getWorldToBaseRot();
  for (double x : {p.x(), p.y(), p.z(), v.x(), v.y(), v.z(), o.x(), o.y(), o.z(), q.x(), q.y(),
                   q.z(), q.w(), actuator_.angle(), static_cast<double>(steps_)}) {
    mix(x);
  }
  for (int w = 0; w < kWheels; ++w) {
    for (double x :
         {body_->getJointPos(w), body_->getJointVel(w), omega_[w], slip_[w].u, slip_[w].v}) {
      mix(x);
    }
  }
  return hash;
}

}  // namespace teleopsim::physics
