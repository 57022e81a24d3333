// Vehicle models: RK4 order, the affine forms X'' = F + G U and p'' = F_p + G_p U against
// numerical differentiation, and the common read-out.
#include <array>
#include <cmath>
#include <numbers>
#include <string>
#include <variant>

#include <gtest/gtest.h>

#include <Eigen/LU>

#include <uav/dynamics.hpp>
#include <uav/error.hpp>

namespace {

using uav::Autopilot;
using uav::Command;
using uav::PaperState;
using uav::UnicycleState;
using uav::Vec2;

template <class S>
S simulate(const Autopilot& ap, S s, const Command& u, double t_end, double dt) {
  const int n = static_cast<int>(std::lround(t_end / dt));
  for (int i = 0; i < n; ++i) s = uav::step(ap, s, u, dt);
  return s;
}

// Closed forms written out independently of the code:
// speed lag from v0 = 0: v(t) = vc (1 - e^{-t/tau}); x(t) = vc (t - tau (1 - e^{-t/tau})).
// critically damped heading from rest at 0: theta(t) = thc (1 - (1 + w t) e^{-w t}), w = 1/tau.
TEST(Rk4, FourthOrderOnTheAutopilotClosedForms) {
  const Autopilot ap{1.5, 0.7, 1.0};
  const Command u{60.0, 0.5};
  const double t_end = 2.0;
  const double v_exact = 60.0 * (1.0 - std::exp(-t_end / 1.5));
  const double x_exact = 60.0 * (t_end - 1.5 * (1.0 - std::exp(-t_end / 1.5)));
  const double w = 1.0 / 0.7;
  const double th_exact = 0.5 * (1.0 - (1.0 + w * t_end) * std::exp(-w * t_end));

  auto errors = [&](double dt) {
    // psi held at 0 by a zero command for the speed/position part.
    UnicycleState straight;
    straight = simulate(ap, straight, Command{60.0, 0.0}, t_end, dt);
    UnicycleState turning;
    turning = simulate(ap, turning, Command{0.0, u.heading}, t_end, dt);
    return std::array<double, 3>{std::abs(straight.v - v_exact),
                                 std::abs(straight.position.x() - x_exact),
                                 std::abs(turning.psi - th_exact)};
  };
  const auto coarse = errors(0.05);
  const auto fine = errors(0.025);
  for (std::size_t i = 0; i < 3; ++i) {
    ASSERT_GT(fine[i], 0.0) << i;
    const double ratio = coarse[i] / fine[i];
    EXPECT_GT(ratio, 14.0) << "quantity " << i;
    EXPECT_LT(ratio, 18.5) << "quantity " << i;
  }
}

TEST(Rk4, FourthOrderOnThePaperModelAgainstAFineStep) {
  const Autopilot ap{1.5, 0.7, 1.0};
  const PaperState s0{50.0, 0.3, 40.0, 0.2};
  const Command u{70.0, 1.1};
  const double t_end = 2.0;
  const PaperState ref = simulate(ap, s0, u, t_end, 0.025 / 32.0);
  auto err = [&](double dt) {
    return (uav::position(simulate(ap, s0, u, t_end, dt)) - uav::position(ref)).norm();
  };
  const double ratio = err(0.05) / err(0.025);
  EXPECT_GT(ratio, 14.0);
  EXPECT_LT(ratio, 18.5);
}

// Central second differences of X along an RK4 trajectory (fine step, constant command).
template <class S, class Pos>
Vec2 second_difference(const Autopilot& ap, const S& s, const Command& u, double h, Pos pos) {
  const S ahead = simulate(ap, s, u, h, h / 8.0);
  // backwards in time: RK4 with a negative step integrates the same ODE.
  const S behind = simulate(ap, s, u, -h, -h / 8.0);
  return (pos(ahead) - 2.0 * pos(s) + pos(behind)) / (h * h);
}

TEST(PaperModel, AffineFormMatchesNumericalSecondDerivative) {
  const Autopilot ap{1.2, 0.6, 0.8};
  const Command u{55.0, 0.9};
  PaperState s{40.0, 0.25, 30.0, 0.15};
  for (int k = 0; k < 5; ++k) {
    s = simulate(ap, s, u, 0.5, 0.01);
    const Vec2 numeric =
        second_difference(ap, s, u, 1e-3, [](const PaperState& x) { return uav::position(x); });
    const Vec2 model =
        uav::drift(ap, s) + uav::input_matrix(ap, s) * Eigen::Vector2d(u.speed, u.heading);
    EXPECT_LT((numeric - model).norm(), 1e-4 * (1.0 + model.norm())) << "instant " << k;
    // Eq. (4): X' = J (v, theta'), against a central first difference.
    const double h = 1e-4;
    const Vec2 vel_num =
        (uav::position(simulate(ap, s, u, h, h)) - uav::position(simulate(ap, s, u, -h, -h))) /
        (2.0 * h);
    EXPECT_LT((vel_num - uav::velocity(s)).norm(), 1e-5 * (1.0 + vel_num.norm()));
  }
}

TEST(PaperModel, InputMatrixDeterminantIsLTimesB0OverTauV) {
  const Autopilot ap{2.0, 0.5, 1.0};  // b0 = 4
  for (double l : {0.0, 0.5, 10.0, 250.0}) {
    const PaperState s{l, 1.3, 20.0, -0.1};
    EXPECT_NEAR(uav::input_matrix(ap, s).determinant(), l * 4.0 / 2.0, 1e-9 * (1.0 + l));
  }
}

TEST(Unicycle, LookAheadAffineFormMatchesNumericalSecondDerivative) {
  const Autopilot ap{0.8, 0.4, 0.9};
  const Command u{45.0, -0.7};
  const double L = 7.0;
  UnicycleState s{Vec2(10.0, -5.0), 0.4, 35.0, 0.1};
  for (int k = 0; k < 5; ++k) {
    s = simulate(ap, s, u, 0.4, 0.01);
    const Vec2 numeric = second_difference(
        ap, s, u, 1e-3, [L](const UnicycleState& x) { return uav::look_ahead_point(x, L); });
    const Vec2 model = uav::look_ahead_drift(ap, s, L) +
                       uav::look_ahead_input_matrix(ap, s, L) * Eigen::Vector2d(u.speed, u.heading);
    EXPECT_LT((numeric - model).norm(), 1e-4 * (1.0 + model.norm())) << "instant " << k;
    // X'' = v' t + v psi' n, written out by hand.
    const Vec2 t(std::cos(s.psi), std::sin(s.psi));
    const Vec2 n(-t.y(), t.x());
    const double v_dot = (u.speed - s.v) / ap.tau_v;
    const Vec2 x_ddot = v_dot * t + s.v * s.psi_dot * n;
    const Vec2 x_num =
        second_difference(ap, s, u, 1e-3, [](const UnicycleState& x) { return x.position; });
    EXPECT_LT((x_num - x_ddot).norm(), 1e-4 * (1.0 + x_ddot.norm()));
  }
}

TEST(Unicycle, LookAheadInputMatrixNeverSingular) {
  const Autopilot ap{2.0, 0.5, 1.0};  // det = L * 4 / 2
  for (double v : {0.0, 1.0, 100.0}) {
    for (double psi : {-3.0, 0.0, 2.0}) {
      const UnicycleState s{Vec2(1.0, 2.0), psi, v, 0.3};
      EXPECT_NEAR(uav::look_ahead_input_matrix(ap, s, 5.0).determinant(), 10.0, 1e-12);
    }
  }
}

TEST(Autopilot, HeadingErrorIsWrapped) {
  const Autopilot ap{};
  const UnicycleState s{Vec2::Zero(), 0.0, 10.0, 0.0};
  const auto a = uav::derivative(ap, s, Command{10.0, 0.1});
  const auto b = uav::derivative(ap, s, Command{10.0, 0.1 + 2.0 * std::numbers::pi});
  EXPECT_NEAR(a.psi_dot, b.psi_dot, 1e-12);
  EXPECT_NEAR(a.psi_dot, ap.b0() * 0.1, 1e-12);
  // b0 = 1/tau^2 and b1 = 2 zeta / tau with the defaults 0.5 s and 1.
  EXPECT_DOUBLE_EQ(ap.b0(), 4.0);
  EXPECT_DOUBLE_EQ(ap.b1(), 4.0);
}

TEST(Autopilot, ValidateNamesTheField) {
  try {
    Autopilot{0.0, 0.5, 1.0}.validate();
    FAIL() << "no throw";
  } catch (const uav::Error& e) {
    EXPECT_STREQ(e.what(), "autopilot/tau_v: must be positive and finite, got 0");
  }
  try {
    // The place is the caller's; the value is printed as it reads back (not 6 digits).
    Autopilot{1.0, 0.123456789, -0.1234567891}.validate("/vehicle");
    FAIL() << "no throw";
  } catch (const uav::Error& e) {
    EXPECT_STREQ(e.what(), "/vehicle/zeta: must be positive and finite, got -0.1234567891");
  }
  EXPECT_THROW((Autopilot{1.0, -1.0, 1.0}.validate()), uav::Error);
  EXPECT_THROW((Autopilot{1.0, 1.0, std::nan("")}.validate()), uav::Error);
  EXPECT_NO_THROW(Autopilot{}.validate());
}

TEST(ReadOut, PaperStateFromPosition) {
  const PaperState s = uav::paper_state(Vec2(3.0, 4.0), 12.0);
  EXPECT_DOUBLE_EQ(s.l, 5.0);
  EXPECT_NEAR(s.theta, std::atan2(4.0, 3.0), 1e-15);
  EXPECT_NEAR((uav::position(s) - Vec2(3.0, 4.0)).norm(), 0.0, 1e-12);
  // theta' = 0: the velocity is radial with magnitude v.
  EXPECT_NEAR((uav::velocity(s) - Vec2(7.2, 9.6)).norm(), 0.0, 1e-12);
  const PaperState o = uav::paper_state(Vec2::Zero(), 0.0, 0.7);
  EXPECT_EQ(o.l, 0.0);
  EXPECT_EQ(o.theta, 0.7);
}

TEST(ReadOut, CommonInterfaceThroughTheVariant) {
  // Paper model with theta' != 0: speed is v, course is the direction of X'.
  const uav::State p = PaperState{10.0, 0.0, 3.0, 0.4};  // X' = (3, 4)
  EXPECT_DOUBLE_EQ(uav::speed(p), 3.0);
  EXPECT_DOUBLE_EQ(uav::heading(p), 0.0);
  EXPECT_NEAR(uav::course(p), std::atan2(4.0, 3.0), 1e-12);
  EXPECT_NEAR((uav::velocity(p) - Vec2(3.0, 4.0)).norm(), 0.0, 1e-12);
  const uav::State u = UnicycleState{Vec2(1.0, 2.0), 2.0 * std::numbers::pi + 0.5, 8.0, 0.0};
  EXPECT_NEAR(uav::heading(u), 0.5, 1e-12);
  EXPECT_NEAR(uav::course(u), 0.5, 1e-12);
  EXPECT_EQ(uav::position(u), Vec2(1.0, 2.0));
  EXPECT_DOUBLE_EQ(uav::speed(u), 8.0);
  const auto stepped = uav::step(Autopilot{}, u, Command{9.0, 0.4}, 0.05);
  ASSERT_TRUE(std::holds_alternative<UnicycleState>(stepped));
  const auto direct = uav::step(Autopilot{}, std::get<UnicycleState>(u), Command{9.0, 0.4}, 0.05);
  EXPECT_EQ(std::get<UnicycleState>(stepped).position, direct.position);
  EXPECT_EQ(std::get<UnicycleState>(stepped).psi, direct.psi);
}

}  // namespace
