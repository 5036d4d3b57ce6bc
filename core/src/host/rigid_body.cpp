#include "host/rigid_body.hpp"

#include <Eigen/Dense>

#include "pasim/frames.hpp"

namespace pasim::host {

namespace {
Mat3 skew(const Vec3& a) {
  Mat3 s;
  s << 0.0, -a.z(), a.y(), a.z(), 0.0, -a.x(), -a.y(), a.x(), 0.0;
  return s;
}

// Solves M_ff a_f = b_f on the free DOFs; the locked entries of the result are zero.
Vec6 solve_free(const Mat6& m, const Vec6& b, const FreeDofs& free) {
  std::array<Eigen::Index, 6> index{};
  Eigen::Index n = 0;
  for (Eigen::Index k = 0; k < 6; ++k)
    if (free[static_cast<std::size_t>(k)]) index[static_cast<std::size_t>(n++)] = k;
  Vec6 result = Vec6::Zero();
  if (n == 0) return result;
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 6, 6> reduced(n, n);
  Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 6, 1> rhs(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    rhs[i] = b[index[static_cast<std::size_t>(i)]];
    for (Eigen::Index j = 0; j < n; ++j) reduced(i, j) = m(index[static_cast<std::size_t>(i)], index[static_cast<std::size_t>(j)]);
  }
  const auto solved = reduced.ldlt().solve(rhs).eval();
  for (Eigen::Index i = 0; i < n; ++i) result[index[static_cast<std::size_t>(i)]] = solved[i];
  return result;
}
}  // namespace

Mat6 mass_matrix(const InertiaModel& inertia) {
  const MassProperties& mp = inertia.mass;
  const double m = mp.mass;
  const Vec3& r = mp.centre_of_gravity;
  const Mat3 inertia_o = mp.inertia_cg + m * (r.squaredNorm() * Mat3::Identity() - r * r.transpose());
  Mat6 mass;
  mass << m * Mat3::Identity(), -m * skew(r), m * skew(r), inertia_o;
  return mass + inertia.added_mass;
}

Vec6 relative_momentum(std::span<const MovingMass> moving) {
  Vec6 h = Vec6::Zero();
  for (const auto& p : moving) {
    h.head<3>() += p.mass * p.velocity;
    h.tail<3>() += p.mass * p.position.cross(p.velocity);
  }
  return h;
}

Vec6 generalised_momentum(const InertiaModel& inertia, const RigidBodyState& s) {
  Vec6 nu;
  nu << s.velocity_body, s.rates_body;
  return mass_matrix(inertia) * nu + relative_momentum(inertia.moving);
}

Vec6 body_accelerations(const InertiaModel& inertia, const RigidBodyState& s, const Wrench& w, const FreeDofs& free) {
  return solve_free(mass_matrix(inertia), generalised_force(inertia, s, w), free);
}

Vec6 generalised_force(const InertiaModel& inertia, const RigidBodyState& s, const Wrench& w) {
  const MassProperties& mp = inertia.mass;
  const double m = mp.mass;
  const Vec3& r = mp.centre_of_gravity;
  const Vec3& v = s.velocity_body;
  const Vec3& om = s.rates_body;
  const Mat3 inertia_o = mp.inertia_cg + m * (r.squaredNorm() * Mat3::Identity() - r * r.transpose());

  Vec6 rhs;
  rhs.head<3>() = w.force - m * om.cross(v) - m * om.cross(om.cross(r));
  rhs.tail<3>() = w.moment - om.cross(inertia_o * om) - m * r.cross(om.cross(v));
  // Coriolis terms of the parts moving relative to the body.
  for (const auto& p : inertia.moving) {
    const Vec3 coriolis = 2.0 * p.mass * om.cross(p.velocity);
    rhs.head<3>() -= coriolis;
    rhs.tail<3>() -= p.position.cross(coriolis);
  }
  // Added-mass Coriolis and centripetal terms (Fossen 2011, eq. 6.43).
  if (!inertia.added_mass.isZero(0.0)) {
    Vec6 nu;
    nu << v, om;
    const Vec6 p = inertia.added_mass * nu;
    rhs.head<3>() -= om.cross(p.head<3>());
    rhs.tail<3>() -= v.cross(p.head<3>()) + om.cross(p.tail<3>());
  }
  return rhs;
}

Vec6 momentum_preserving_jump(const InertiaModel& inertia, const Vec6& delta_relative, const FreeDofs& free) {
  return solve_free(mass_matrix(inertia), -delta_relative, free);
}

void pack(const RigidBodyState& s, Eigen::VectorXd& x) {
  x.resize(rigid_body_state_size);
  x << s.position_ned, s.attitude, s.velocity_body, s.rates_body;
}

RigidBodyState unpack(const Eigen::VectorXd& x) {
  RigidBodyState s;
  s.position_ned = x.segment<3>(0);
  s.attitude = x.segment<3>(3);
  s.velocity_body = x.segment<3>(6);
  s.rates_body = x.segment<3>(9);
  return s;
}

void rigid_body_derivative(const InertiaModel& inertia, const RigidBodyState& s, const Wrench& wrench,
                           const FreeDofs& free, Eigen::VectorXd& x_dot) {
  x_dot.resize(rigid_body_state_size);
  Vec3 position_rate = frames::body_to_earth(s.attitude) * s.velocity_body;
  if (!free[static_cast<std::size_t>(Dof::heave)]) position_rate.z() = 0.0;
  Vec3 attitude_rate = frames::euler_rates(s.attitude, s.rates_body);
  for (int k = 0; k < 3; ++k)
    if (!free[static_cast<std::size_t>(3 + k)]) attitude_rate[k] = 0.0;
  x_dot << position_rate, attitude_rate, body_accelerations(inertia, s, wrench, free);
}

}  // namespace pasim::host
