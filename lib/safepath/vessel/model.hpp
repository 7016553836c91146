#pragma once
// The 3-DOF under-actuated surface vessel (Fossen 2011, ch. 6-7):
//   eta_dot = [R(psi) 0; 0 1] nu,   M nu_dot + C(nu) nu + D(nu) nu = B(nu) tau,
// eta = [x, y, psi] in the field's metres, psi from the +x axis counter-
// clockwise (a z-up frame: body y points to port). Fossen's equations are
// written for z down; for a port-starboard symmetric hull the sway-yaw
// equations are odd in (v, r, delta), so the same equations hold mirrored and
// only the meaning of the rudder sign changes (positive delta turns clockwise
// here). nu = [u, v, r], tau = [T_u, delta] (surge thrust and rudder angle).
//
// Parameters: the Mariner class cargo vessel (L = 160.93 m, U0 = 7.7175 m/s =
// 15 kn), prime-system hydrodynamic derivatives from the planar-motion-mechanism
// tests of M. S. Chislett and J. Strom-Tejsen (1965), "Planar motion mechanism
// tests and full-scale steering and manoeuvring predictions for a Mariner class
// vessel", Hydro- and Aerodynamics Laboratory, Lyngby, Rep. Hy-6, as tabulated
// in T. I. Fossen, Handbook of Marine Craft Hydrodynamics and Motion Control
// (Wiley 2011) and in the MSS toolbox model `mariner.m`. The prime system is
// Froude-consistent, so the same numbers describe any hull length L: masses
// scale with 1/2 rho L^3, speeds with sqrt(L), times with sqrt(L), forces with L^3.
// See model.cpp for how the Abkowitz-form derivatives are split into M, C, D, B.
#include <Eigen/Core>

#include "safepath/field/angles.hpp"

namespace safepath::vessel {

// The longest RK4 step the simulator takes, s, and its default: the
// controller's one-step lag (controller.hpp) is negligible at it.
inline constexpr double kMaxStepS = 0.05;

// Prime-system (1/2 rho L^2 U^2 force, 1/2 rho L^3 U^2 moment, 1/2 rho L^3
// mass, U velocity, U/L yaw rate) coefficients of the Mariner, as published.
struct MarinerCoefficients {
  double m = 798e-5, Iz = 39.2e-5, xG = -0.023;
  double Xudot = -42e-5, Yvdot = -748e-5, Yrdot = -9.354e-5, Nvdot = 4.646e-5, Nrdot = -43.8e-5;
  double Xu = -184e-5;  // surge resistance slope at U0 (used for the quadratic resistance)
  double Yv = -1160e-5, Yr = -499e-5, Nv = -264e-5, Nr = -166e-5;
  double Yvvv = -8078e-5, Yvvr = 15356e-5, Nvvv = 1636e-5, Nvvr = -5483e-5;
  double Yd = 278e-5, Nd = -139e-5;
  double full_scale_length_m = 160.93;
  double full_scale_speed_mps = 7.7175;      // 15 knots, the PMM tests' nominal speed
  double full_scale_rudder_rate_rad_s = radians(5.0);  // 5 deg/s
};

// A vessel in dimensional SI form: everything the simulator and controllers use.
struct VesselModel {
  double length_m = 0.0;          // hull length L (m)
  double rho_kg_m3 = 1025.0;      // sea water density
  double cruise_speed_mps = 0.0;  // surge speed held by the speed controller

  // Rigid body + added mass, symmetric positive definite (kg, kg m, kg m^2).
  double m11 = 0.0, m22 = 0.0, m23 = 0.0, m33 = 0.0;

  // Surge resistance X = X_uu |u| u (N s^2/m^2, negative).
  double X_uu = 0.0;
  // Sway-yaw damping proportional to surge speed: D_sy(u) = |u| * Dbar,
  // [Y; N]_damping = -|u| Dbar [v; r] (Dbar in kg/m, kg, kg, kg m).
  Eigen::Matrix2d Dbar = Eigen::Matrix2d::Zero();
  // Cubic cross-flow terms (published Y_vvv, Y_vvr, N_vvv, N_vvr), dimensional:
  // Y += (Yvvv v^3 + Yvvr v^2 r) / U, N += (Nvvv v^3 + Nvvr v^2 r) / U, U = |(u, v)|.
  double Y_vvv = 0.0, Y_vvr = 0.0, N_vvv = 0.0, N_vvr = 0.0;
  // Rudder: Y = Y_delta U^2 delta (N s^2/m^2/rad), N = N_delta U^2 delta (N s^2/m/rad).
  double Y_delta = 0.0, N_delta = 0.0;

  // Actuator limits.
  double thrust_max_N = 0.0;      // thrust in [0, thrust_max] (propeller ahead only)
  double rudder_max_rad = 0.0;    // |delta| <= rudder_max
  double rudder_rate_rad_s = 0.0; // |delta_dot| <= rudder_rate
};

// The default hull: the Mariner Froude-scaled to `length_m` (see README/model.cpp
// for why 6 m: the minimum turning radius, ~2.5 L, lands in the 10-25 m band that
// a 256 m field's Dubins planner needs).
VesselModel default_vessel(double length_m = 6.0);
// The Mariner at any length; throws InputError for a non-positive or non-finite length.
VesselModel scaled_mariner(double length_m, const MarinerCoefficients& c = {});

// Surge resistance at speed u (N, positive = opposing forward motion).
double resistance(const VesselModel& model, double u);

// Matrix form pieces, all built from the model's coefficients.
Eigen::Matrix3d mass_matrix(const VesselModel& model);
Eigen::Matrix3d coriolis_matrix(const VesselModel& model, const Eigen::Vector3d& nu);
Eigen::Matrix3d damping_matrix(const VesselModel& model, const Eigen::Vector3d& nu);
// B(nu): 3 x 2, columns for thrust T_u (N) and rudder angle delta (rad).
Eigen::Matrix<double, 3, 2> input_matrix(const VesselModel& model, const Eigen::Vector3d& nu);
// nu_dot = M^-1 (B tau - C nu - D nu), tau = [thrust, delta].
Eigen::Vector3d acceleration(const VesselModel& model, const Eigen::Vector3d& nu, double thrust,
                             double delta);
// Kinetic energy 1/2 nu^T M nu (J).
double kinetic_energy(const VesselModel& model, const Eigen::Vector3d& nu);

// Full state: position/heading and body velocities.
struct VesselState {
  double x = 0.0, y = 0.0, psi = 0.0;  // m, m, rad
  double u = 0.0, v = 0.0, r = 0.0;    // m/s, m/s, rad/s
  Eigen::Vector3d nu() const { return {u, v, r}; }
};

// One classical RK4 step of the 6-state ODE with thrust and rudder held.
VesselState rk4_step(const VesselModel& model, const VesselState& s, double thrust, double delta,
                     double dt);

}  // namespace safepath::vessel
