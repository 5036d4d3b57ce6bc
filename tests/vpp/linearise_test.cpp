// Linearisation of the dynamic model about a steady state (core/vpp/linearise.hpp).
#include <cmath>

#include <gtest/gtest.h>

#include "host/plugin_host.hpp"
#include "host/rigid_body.hpp"
#include "pasim/vpp/equilibrium.hpp"
#include "pasim/vpp/linearise.hpp"
#include "temp_files.hpp"

using namespace pasim;
using namespace pasim::vpp;

namespace {
const std::filesystem::path source_dir = PASIM_SOURCE_DIR;
const std::filesystem::path box_file = source_dir / "boats/test_box/test_box.yaml";

// boats/test_box (README): 2 m x 1 m box of 200 kg, CG 0.1 m above the keel plane (the
// body origin), gyradius 0.35 m in roll; box_hull with 8 x 4 strips; heave damping
// 1500 N s/m, roll damping 150 N m s/rad; sea water 1025.9 kg/m^3, standard gravity.
constexpr double rho = 1025.9, g = standard_gravity, length = 2.0, beam = 1.0, mass = 200.0;
constexpr double draft = mass / (rho * length * beam);  // Archimedes
constexpr double kg = 0.1;                              // CG above the keel
constexpr double heave_damping = 1500.0, roll_damping = 150.0;
// Roll inertia about the body origin: about the CG plus the parallel-axis term.
constexpr double ixx = mass * 0.35 * 0.35 + mass * kg * kg;

// Roll stiffness of the strip model (box_hull), to first order in the heel phi: strip
// j at y_j (width dy) is immersed to T + y_j phi and carries rho g V_j at half its
// immersion above the keel, so the buoyancy moment is -rho g phi (L dy sum y_j^2 +
// L B T^2 / 2); the weight at KG above the origin adds + m g KG phi. With many strips
// dy sum y_j^2 -> B^3/12 and this is -m g GM (GM = KB + BM - KG).
double strip_roll_stiffness(int columns_y) {
  const double dy = beam / columns_y;
  double sum = 0.0;
  for (int j = 0; j < columns_y; ++j) {
    const double y = -0.5 * beam + (j + 0.5) * dy;
    sum += y * y;
  }
  return -rho * g * (length * dy * sum + length * beam * draft * draft / 2.0) + mass * g * kg;
}
}  // namespace

TEST(Linearise, StateNamesAndUnits) {
  EXPECT_EQ(state_index("heel"), 3);
  EXPECT_EQ(state_index("r"), 11);
  EXPECT_STREQ(state_unit(state_index("w")), "m/s");
  EXPECT_TRUE(is_angle_state(state_index("heading")));
  EXPECT_FALSE(is_angle_state(state_index("p")));
  const ConfigError e = test::config_error([] { state_index("roll_rate"); });
  EXPECT_NE(std::string(e.what()).find("one of north, east, down, heel"), std::string::npos) << e.what();
}

TEST(Linearise, TheFloatingBoxHasItsClosedFormHeaveAndRollModel) {
  // Heave and roll free, at rest at the Archimedes draft: A is the spring-damper pair
  //   z' = w, w' = -(rho g L B / m) z - (c_w / m) w,
  //   phi' = p, p' = (K_phi / I_xx) phi - (c_p / I_xx) p
  // (heave and roll decouple: the CG is on the centreline, so M_RB has no heave-roll
  // term, and the box is symmetric).
  host::PluginHost plugins({PASIM_BUILD_PLUGIN_DIR});
  EquilibriumSpec spec;
  spec.trims = {{"throttle", 0.0}};
  Linearisation box(box_file, plugins, spec, {false, false, true, true, false, false});
  OperatingPoint x0{RigidBodyState{}, box.held_adjustments()};
  x0.state.position_ned.z() = draft;
  LinearModelSpec ls;
  ls.states = {state_index("down"), state_index("heel"), state_index("w"), state_index("p")};
  ls.inputs = {"throttle"};
  const LinearModel m = box.linearise(x0, ls);
  Eigen::Matrix4d expected;
  expected << 0, 0, 1, 0,                                      //
      0, 0, 0, 1,                                              //
      -rho * g * length * beam / mass, 0, -heave_damping / mass, 0,  //
      0, strip_roll_stiffness(4) / ixx, 0, -roll_damping / ixx;
  EXPECT_LT((m.a - expected).norm(), 1e-6 * expected.norm()) << "A =\n" << m.a << "\nexpected\n" << expected;
  EXPECT_LT(m.residual.norm(), 1e-9) << "the floating box is at rest";
  EXPECT_LT(m.b.norm(), 1e-9) << "the thrust acts in surge, which is locked";
  // Signs: pressed down, the box is pushed up (w' < 0 per metre down); heeled to
  // starboard it rights itself (p' < 0 per radian of heel).
  EXPECT_LT(m.a(2, 0), 0.0);
  EXPECT_LT(m.a(3, 1), 0.0);

  // The heave mode: omega_n = sqrt(k / m) = 10.0 rad/s, zeta = c / (2 sqrt(k m)) = 0.37.
  const double k = rho * g * length * beam;
  const auto ms = modes(m.a, m.state_names, Eigen::Vector4d(0.1, 0.05, 1.0, 0.1));
  ASSERT_EQ(ms.size(), 2u);  // two complex pairs
  bool heave_found = false;
  for (const Mode& mode : ms) {
    EXPECT_TRUE(mode.oscillatory());
    EXPECT_TRUE(mode.stable());
    if (std::abs(mode.natural_frequency - std::sqrt(k / mass)) < 1e-4) {
      heave_found = true;
      EXPECT_NEAR(mode.damping_ratio, heave_damping / (2.0 * std::sqrt(k * mass)), 1e-6);
      EXPECT_NEAR(mode.period, 2.0 * M_PI / (std::sqrt(k / mass) * std::sqrt(1.0 - std::pow(mode.damping_ratio, 2))), 1e-6);
      EXPECT_NE(mode.description.find("down"), std::string::npos) << mode.description;
      EXPECT_EQ(mode.description.find("heel"), std::string::npos) << mode.description;
    }
  }
  EXPECT_TRUE(heave_found);
}

TEST(Linearise, TheModelReproducesTheNonlinearDerivativeToSecondOrder) {
  // The box at 3 m/s under 60 % thrust, all six DOFs free, linearised on every state
  // but north and east, with the throttle as input: for a perturbation eps * d, the
  // error f(x0 + eps d) - f(x0) - eps (A d + B e) is O(eps^2), so halving eps divides
  // it by 4 (and the linear term matches the nonlinear change to 1e-3 at eps = 1e-3).
  host::PluginHost plugins({PASIM_BUILD_PLUGIN_DIR});
  EquilibriumSpec spec;
  spec.balances = {true, false, true, false, true, false};
  spec.trims = {{"throttle", 0.6}};
  Equilibrium equilibrium(box_file, plugins, spec);
  EquilibriumGuess guess;
  guess.speed = 1.0;
  guess.sinkage = 0.2;
  const EquilibriumResult e = equilibrium.solve(guess);
  ASSERT_TRUE(e.converged);
  Linearisation box(box_file, plugins, spec);
  const OperatingPoint x0 = box.operating_point(e);
  LinearModelSpec ls;
  for (int s = 2; s < 12; ++s) ls.states.push_back(s);
  ls.inputs = {"throttle"};
  const LinearModel m = box.linearise(x0, ls);
  EXPECT_LT(m.residual.norm(), 1e-6) << m.residual.transpose();
  // Surge: 100 N of thrust per unit throttle and 20 N s/m of damping, through the
  // surge-pitch coupling of M_RB (the CG 0.1 m above the origin where the thrust acts):
  // the (u, u) entry of M^-1 on (u, q) is I_yy,o / (m I_yy,o - (m z_G)^2).
  const double iyy = mass * 0.6 * 0.6 + mass * kg * kg;
  const double surge_compliance = iyy / (mass * iyy - std::pow(mass * kg, 2));
  EXPECT_NEAR(m.b(state_index("u") - 2, 0), 100.0 * surge_compliance, 1e-6);
  EXPECT_NEAR(m.a(state_index("u") - 2, state_index("u") - 2), -20.0 * surge_compliance, 1e-6);

  // A direction touching every kept state and the input, in typical sizes.
  Eigen::VectorXd d(10);
  d << 0.1, 0.05, -0.03, 0.02, 0.5, -0.3, 0.2, 0.1, -0.05, 0.08;
  const double du = 0.2;
  const Eigen::VectorXd f0 = box.derivative(x0);
  const auto error = [&](double eps) {
    Eigen::VectorXd x(host::rigid_body_state_size);
    host::pack(x0.state, x);
    x.tail(10) += eps * d;
    OperatingPoint p{host::unpack(x), x0.adjustments};
    p.adjustments[m.input_indices[0]] += eps * du;
    const Eigen::VectorXd change = (box.derivative(p) - f0).tail(10);
    const Eigen::VectorXd linear = eps * (m.a * d + m.b * Eigen::VectorXd::Constant(1, du));
    return std::pair{(change - linear).norm(), linear.norm()};
  };
  const auto [e1, l1] = error(2e-3);
  const auto [e2, l2] = error(1e-3);
  EXPECT_LT(e2, 1e-3 * l2) << "the linear model is the nonlinear change to first order";
  EXPECT_NEAR(e1 / e2, 4.0, 0.4) << "the remainder is second order: " << e1 << " " << e2;
}

TEST(Linearise, BadInputsAreConfigErrorsNamingWhatIsAllowed) {
  host::PluginHost plugins({PASIM_BUILD_PLUGIN_DIR});
  EquilibriumSpec spec;
  Linearisation box(box_file, plugins, spec);
  const OperatingPoint x0{RigidBodyState{}, box.held_adjustments()};
  LinearModelSpec ls;
  ls.states = {state_index("w")};
  ls.inputs = {"rudder"};
  const ConfigError unknown = test::config_error([&] { box.linearise(x0, ls); });
  EXPECT_NE(std::string(unknown.what()).find("has no adjustment 'rudder' (it has: throttle)"), std::string::npos)
      << unknown.what();
  ls.inputs = {"throttle", "throttle"};
  EXPECT_NE(std::string(test::config_error([&] { box.linearise(x0, ls); }).what()).find("given twice"), std::string::npos);
  ls.inputs = {};
  ls.states = {};
  EXPECT_NE(std::string(test::config_error([&] { box.linearise(x0, ls); }).what()).find("at least one state"),
            std::string::npos);
}
