#include "tests/app/sim/vehicle_reference.h"

#include <cmath>

#include "physics/units.h"

namespace teleopsim::app::reference {
namespace {

using units::kDegPerRad;
using units::kGravity;

double NominalLoad(const physics::TyreParams& tyre) {
  return tyre.fnomin_n * tyre.lfzo;
}

// sin(2 atan(q))
double SinTwiceAtan(double q) {
  return std::sin(2.0 * std::atan(q));
}

// roll stiffness of one axle against the ground: springs and bar in series with the tyres, N m/rad
double AxleRollStiffness(const physics::AxleSuspensionParams& axle, double tyre_rate) {
  const double t2 = axle.track_m * axle.track_m;
  const double suspension = 0.5 * axle.spring_rate_npm * t2 + axle.anti_roll_nm_per_rad;
  const double tyres = 0.5 * tyre_rate * t2;
  return suspension * tyres / (suspension + tyres);
}

// table value at `angle_deg`, linear between the nodes
double Lookup(const physics::AeroParams& aero,
              const std::array<double, physics::AeroParams::kTable>& c, double angle_deg) {
  for (int i = 1; i < physics::AeroParams::kTable; ++i) {
    if (angle_deg <= aero.angle_deg[i]) {
      const double u =
          (angle_deg - aero.angle_deg[i - 1]) / (aero.angle_deg[i] - aero.angle_deg[i - 1]);
      return c[i - 1] + u * (c[i] - c[i - 1]);
    }
  }
  return c.back();
}

}  // namespace

double TyreCorneringStiffness(const physics::TyreParams& tyre, double fz) {
  const double fz0 = NominalLoad(tyre);
  return std::abs(tyre.pky1) * fz0 * SinTwiceAtan(fz / (tyre.pky2 * fz0));
}

double TyreRelaxationLength(const physics::TyreParams& tyre, double fz) {
  const double fz0 = NominalLoad(tyre);
  return tyre.pty1 * SinTwiceAtan(fz / (tyre.pty2 * fz0)) * tyre.r0_m * tyre.lfzo;
}

SingleTrack SingleTrackOf(const physics::VehicleParams& p) {
  SingleTrack car;
  car.mass = p.mass_kg;
  car.yaw_inertia = p.yaw_inertia_kgm2;
  car.a = p.cg_to_front_m;
  car.b = p.cg_to_rear_m;
  car.front_mass = p.front_axle_mass_kg;
  car.rear_mass = p.rear_axle_mass_kg;
  const double fz_front = 0.5 * p.front_axle_mass_kg * kGravity;
  const double fz_rear = 0.5 * p.rear_axle_mass_kg * kGravity;
  car.cf = 2.0 * TyreCorneringStiffness(p.tyre, fz_front);
  car.cr = 2.0 * TyreCorneringStiffness(p.tyre, fz_rear);
  car.compliance = p.steering.compliance_rad_per_n;
  car.sigma_f = TyreRelaxationLength(p.tyre, fz_front);
  car.sigma_r = TyreRelaxationLength(p.tyre, fz_rear);
  car.steer_ratio = p.steering.ratio;
  return car;
}

double UndersteerGradient(const SingleTrack& car) {
  return car.front_mass / car.cf - car.rear_mass / car.cr + car.compliance * car.front_mass;
}

double UndersteerGradientWithLoadTransfer(const physics::VehicleParams& p, double low_g,
                                          double high_g) {
  constexpr int kPoints = 301;
  const SingleTrack car = SingleTrackOf(p);
  const Roll roll = RollOf(p);
  const double fz_front = 0.5 * p.front_axle_mass_kg * kGravity;
  const double fz_rear = 0.5 * p.rear_axle_mass_kg * kGravity;
  auto axle = [&](double fz, double transfer) {
    return TyreCorneringStiffness(p.tyre, fz + transfer) +
           TyreCorneringStiffness(p.tyre, fz - transfer);
  };
  double sx = 0.0, sy = 0.0, sxx = 0.0, sxy = 0.0;
  for (int i = 0; i < kPoints; ++i) {
    const double g = low_g + (high_g - low_g) * i / (kPoints - 1);
    const double ay = g * kGravity;
    const double alpha_f = car.front_mass * ay / axle(fz_front, roll.front_transfer_n_per_g * g);
    const double alpha_r = car.rear_mass * ay / axle(fz_rear, roll.rear_transfer_n_per_g * g);
    const double steer = alpha_f - alpha_r + car.compliance * car.front_mass * ay;
    sx += ay;
    sy += steer;
    sxx += ay * ay;
    sxy += ay * steer;
  }
  return (kPoints * sxy - sx * sy) / (kPoints * sxx - sx * sx);
}

std::vector<Sample> Simulate(const SingleTrack& car, double v, double dt, double t_end,
                             const std::function<double(double)>& steer,
                             const std::function<Load(const Sample&)>& load) {
  std::vector<Sample> out;
  Sample s;
  double fy_front = 0.0, fy_rear = 0.0;  // relaxed axle forces, N
  const long steps = std::lround(t_end / dt);
  out.reserve(static_cast<std::size_t>(steps) + 1);
  out.push_back(s);
  for (long k = 0; k < steps; ++k) {
    // slip angles; the front wheels toe out by the compliance under the last front force
    const double alpha_f = steer(s.t) - car.compliance * fy_front - (s.vy + car.a * s.r) / v;
    const double alpha_r = -(s.vy - car.b * s.r) / v;
    fy_front += (car.cf * alpha_f - fy_front) * v / car.sigma_f * dt;
    fy_rear += (car.cr * alpha_r - fy_rear) * v / car.sigma_r * dt;
    const Load ext = load(s);
    const double vy_dot = (fy_front + fy_rear + ext.fy) / car.mass - v * s.r;
    const double r_dot = (car.a * fy_front - car.b * fy_rear + ext.mz) / car.yaw_inertia;
    s.x += (v * std::cos(s.yaw) - s.vy * std::sin(s.yaw)) * dt;
    s.y += (v * std::sin(s.yaw) + s.vy * std::cos(s.yaw)) * dt;
    s.yaw += s.r * dt;
    s.vy += vy_dot * dt;
    s.r += r_dot * dt;
    s.t = static_cast<double>(k + 1) * dt;
    out.push_back(s);
  }
  return out;
}

Roll RollOf(const physics::VehicleParams& p) {
  const double kt = p.tyre.vertical_stiffness_npm;
  const double k_front = AxleRollStiffness(p.front, kt);
  const double k_rear = AxleRollStiffness(p.rear, kt);
  // the sprung CG: the whole car less four unsprung corners at their loaded wheel-centre heights
  const double r_front = p.tyre.r0_m - 0.5 * p.front_axle_mass_kg * kGravity / kt;
  const double r_rear = p.tyre.r0_m - 0.5 * p.rear_axle_mass_kg * kGravity / kt;
  const double unsprung_front = 2.0 * p.front.unsprung_mass_kg;
  const double unsprung_rear = 2.0 * p.rear.unsprung_mass_kg;
  const double sprung = p.mass_kg - unsprung_front - unsprung_rear;
  const double h_sprung =
      (p.mass_kg * p.cg_height_m - unsprung_front * r_front - unsprung_rear * r_rear) / sprung;
  // the body swings about its wheel centres: weighted by the axle loads
  const double r_axis = (p.front_axle_mass_kg * r_front + p.rear_axle_mass_kg * r_rear) /
                        (p.front_axle_mass_kg + p.rear_axle_mass_kg);
  const double overturning = p.mass_kg * kGravity * p.cg_height_m;  // N m per g
  const double shift = sprung * kGravity * (h_sprung - r_axis);     // N m per rad of roll
  Roll roll;
  roll.roll_rad_per_g = overturning / (k_front + k_rear - shift);
  roll.front_transfer_n_per_g = k_front * roll.roll_rad_per_g / p.front.track_m;
  roll.rear_transfer_n_per_g = k_rear * roll.roll_rad_per_g / p.rear.track_m;
  return roll;
}

Load TableSideLoads(const physics::AeroParams& aero, double air_x, double air_y) {
  const double head = -air_x, side = -air_y;
  const double speed2 = head * head + side * side;
  double angle = std::abs(std::atan2(side, head)) * kDegPerRad;
  if (angle > 90.0)
    angle = 180.0 - angle;
  const double qa = 0.5 * aero.air_density * aero.frontal_area_m2 * speed2;
  const double downwind = side > 0.0 ? -1.0 : 1.0;
  return {downwind * qa * Lookup(aero, aero.c_side, angle),
          downwind * qa * aero.ref_length_m * Lookup(aero, aero.c_yaw, angle)};
}

}  // namespace teleopsim::app::reference
