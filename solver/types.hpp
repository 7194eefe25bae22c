#pragma once
// Fixed-size algebra types shared by the point functions of the flow solver (no heap use).
//
// Primitive state   Q = (p, u, v, w, T)            indices kP, kU, kV, kW, kT
// Conservative state W = (rho, rho u, rho v, rho w, rho E)  indices kRho, kMomX.., kRhoE
// All quantities are non-dimensional, see solver/gas_model.hpp.
#include <Eigen/Core>

namespace flapwing::solver {

using Vec3 = Eigen::Vector3d;
using Vec5 = Eigen::Matrix<double, 5, 1>;
using Mat5 = Eigen::Matrix<double, 5, 5>;

// Primitive variable indices.
inline constexpr int kP = 0;
inline constexpr int kU = 1;
inline constexpr int kV = 2;
inline constexpr int kW = 3;
inline constexpr int kT = 4;

// Conservative variable indices.
inline constexpr int kRho = 0;
inline constexpr int kMomX = 1;
inline constexpr int kMomY = 2;
inline constexpr int kMomZ = 3;
inline constexpr int kRhoE = 4;

// Velocity vector of a primitive state.
inline Vec3 velocity(const Vec5& q) {
  return q.segment<3>(kU);
}

// Build a primitive state from its parts.
inline Vec5 primitive(double p, const Vec3& u, double T) {
  Vec5 q;
  q << p, u.x(), u.y(), u.z(), T;
  return q;
}

}  // namespace flapwing::solver
