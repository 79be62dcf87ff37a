#include "orchestrator/analysis/sampled_loop.hpp"

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <unsupported/Eigen/MatrixFunctions>

#include "orchestrator/analysis/require.hpp"

namespace indisim::analysis {
namespace {

// Polynomials in z as coefficient vectors in ascending powers (index i holds the z^i coefficient).
using Poly = Eigen::VectorXd;

Poly monomial(int power, double coefficient) {
  Poly p = Poly::Zero(power + 1);
  p(power) = coefficient;
  return p;
}

Poly add(const Poly& a, const Poly& b) {
  Poly sum = Poly::Zero(std::max(a.size(), b.size()));
  sum.head(a.size()) += a;
  sum.head(b.size()) += b;
  return sum;
}

Poly multiply(const Poly& a, const Poly& b) {
  Poly product = Poly::Zero(a.size() + b.size() - 1);
  for (Eigen::Index i = 0; i < a.size(); ++i) product.segment(i, b.size()) += a(i) * b;
  return product;
}

Poly descending(const Poly& ascending) {
  Eigen::Index degree = ascending.size() - 1;
  while (degree > 0 && ascending(degree) == 0.0) --degree;
  return ascending.head(degree + 1).reverse();
}

}  // namespace

ZohDiscretisation discretise_zoh(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                 double period_s) {
  require(A.rows() == A.cols(), "discretise_zoh: A must be square");
  require(B.rows() == A.rows(), "discretise_zoh: B must have as many rows as A");
  require(period_s > 0.0 && std::isfinite(period_s), "discretise_zoh: period must be positive");
  const Eigen::Index n = A.rows();
  const Eigen::Index m = B.cols();
  // Van Loan's block form: expm([[A B];[0 0]] T) = [[Phi Gamma];[0 I]], exact for a held input.
  Eigen::MatrixXd augmented = Eigen::MatrixXd::Zero(n + m, n + m);
  augmented.topLeftCorner(n, n) = A * period_s;
  augmented.topRightCorner(n, m) = B * period_s;
  const Eigen::MatrixXd exponential = augmented.exp();
  return {exponential.topLeftCorner(n, n), exponential.topRightCorner(n, m)};
}

Eigen::MatrixXd sampled_closed_loop(const ContinuousLti& plant, const DiscreteLti& controller,
                                    double period_s) {
  const Eigen::Index n_x = plant.A.rows();
  const Eigen::Index n_u = plant.B.cols();
  const Eigen::Index n_y = plant.C.rows();
  const Eigen::Index n_z = controller.A.rows();
  require(plant.C.cols() == n_x, "sampled_closed_loop: plant C must have as many columns as A");
  require(controller.A.cols() == n_z && controller.B.rows() == n_z && controller.B.cols() == n_y,
          "sampled_closed_loop: controller A, B do not match its state or the plant output");
  require(controller.C.rows() == n_u && controller.C.cols() == n_z && controller.D.rows() == n_u &&
              controller.D.cols() == n_y,
          "sampled_closed_loop: controller C, D do not match the plant input or output");
  const ZohDiscretisation plant_zoh = discretise_zoh(plant.A, plant.B, period_s);
  // u_k = Cc z_k + Dc C x_k; x_{k+1} = Phi x_k + Gamma u_k; z_{k+1} = Ac z_k + Bc C x_k.
  Eigen::MatrixXd loop(n_x + n_z, n_x + n_z);
  loop.topLeftCorner(n_x, n_x) = plant_zoh.Phi + plant_zoh.Gamma * controller.D * plant.C;
  loop.topRightCorner(n_x, n_z) = plant_zoh.Gamma * controller.C;
  loop.bottomLeftCorner(n_z, n_x) = controller.B * plant.C;
  loop.bottomRightCorner(n_z, n_z) = controller.A;
  return loop;
}

double spectral_radius(const Eigen::MatrixXd& matrix) {
  if (matrix.size() == 0) return 0.0;
  if (!matrix.allFinite()) return std::numeric_limits<double>::quiet_NaN();
  return matrix.eigenvalues().cwiseAbs().maxCoeff();
}

IndiLoopParams load_indi_loop_params(const config::ParamReader& root) {
  IndiLoopParams p;
  const config::ParamReader plant = root.child("plant");
  const config::ParamReader actuator = plant.child("actuator");
  const config::ParamReader controller = root.child("controller");
  const config::Spec gain_spec{.min = -1e6, .max = 1e6};
  p.F = plant.matrix("F", "state matrix F of ẋ = F x + G u (seed 000 eq. (1)), 1/s", p.F, -1, -1,
                     config::Spec{.unit = "1/s", .min = -1e6, .max = 1e6});
  if (p.F.rows() != p.F.cols()) plant.fail("F", "must be square");
  const int n = p.states();
  p.G = plant.matrix("G", "control effectiveness matrix G, n x n (seed 000 eq. (1)), 1/s",
                     Eigen::MatrixXd::Identity(n, n), n, n, gain_spec);
  if (p.G.fullPivLu().rank() < n) plant.fail("G", "must be invertible for INDI");
  p.actuator = actuator.text("model", "actuator model: first-order lag or ideal", "first_order",
                             {"first_order", "ideal"}) == "ideal"
                   ? ActuatorModel::ideal
                   : ActuatorModel::first_order;
  p.K_u = actuator.vector("K_u", "actuator bandwidth K_u per actuator, 1/s",
                          Eigen::VectorXd::Constant(n, 13.0), n,
                          config::Spec{.unit = "1/s", .min = 0.0, .max = 1e6, .min_open = true});
  p.K_x = controller.vector("K_x", "outer-loop gain K_x per state (seed 000 eq. (15)), 1/s",
                            Eigen::VectorXd::Constant(n, 7.0), n,
                            config::Spec{.unit = "1/s", .min = -1e6, .max = 1e6});
  p.G_hat = controller.matrix(
      "G_hat", "the controller's effectiveness estimate Ĝ, n x n (seed 000 eq. (11)), 1/s", p.G, n,
      n, gain_spec);
  if (p.G_hat.fullPivLu().rank() < n) controller.fail("G_hat", "must be invertible");
  p.G_hat_scale =
      controller.vector("G_hat_scale", "multiplies the rows of Ĝ (seed 003's λ), dimensionless",
                        Eigen::VectorXd::Ones(n), n, gain_spec);
  if ((p.G_hat_scale.array() == 0.0).any()) controller.fail("G_hat_scale", "must be nonzero");
  const Nanoseconds period =
      controller.duration("period_s", "control period T, s", 10'000'000,
                          config::Spec{.unit = "s", .min = 0.0, .max = 10.0, .min_open = true});
  if (period <= 0) controller.fail("period_s", "rounds to 0 ns");
  // The co-simulation runs on integer ns, so the analysis uses the same rounded period.
  p.period_s = static_cast<double>(period) * 1e-9;
  p.actuator_unit_delay = controller.flag(
      "actuator_unit_delay",
      "u_0 = u(t_k−1) instead of u(t_k): the dashed unit delay of seed 000 Fig. 1", false);
  p.derivative_unit_delay = controller.flag(
      "derivative_unit_delay",
      "ẋ_0 = (x(t_k−1) − x(t_k−2))/T instead of (x(t_k) − x(t_k−1))/T (seed 000 Fig. 3)", false);
  p.feedback_delay_samples = static_cast<int>(controller.integer(
      "feedback_delay_samples",
      "samples by which both feedback signals u and ẋ are older still (seed 003)", 0,
      config::Spec{.unit = "samples", .min = 0, .max = 100000}));
  p.exact_derivative =
      controller.text("derivative",
                      "the feedback derivative: backward difference, or exact ẋ = F x + G u",
                      "difference", {"difference", "exact"}) == "exact";
  if (p.exact_derivative && p.actuator != ActuatorModel::first_order)
    controller.fail("derivative", "exact needs plant.actuator.model first_order");
  return p;
}

Eigen::MatrixXd effectiveness_inverse(const IndiLoopParams& params) {
  return params.G_hat.inverse() * params.G_hat_scale.cwiseInverse().asDiagonal();
}

namespace {

void check_sizes(const IndiLoopParams& p) {
  const Eigen::Index n = p.F.rows();
  require(n > 0 && p.F.cols() == n, "INDI loop: F must be square and nonempty");
  require(p.G.rows() == n && p.G.cols() == n, "INDI loop: G must be n×n");
  require(p.G_hat.rows() == n && p.G_hat.cols() == n, "INDI loop: G_hat must be n×n");
  require(p.K_x.size() == n && p.G_hat_scale.size() == n, "INDI loop: K_x, G_hat_scale need n");
  require(p.actuator == ActuatorModel::ideal || p.K_u.size() == n, "INDI loop: K_u needs n");
  require(p.period_s > 0.0, "INDI loop: period must be positive");
  require(p.feedback_delay_samples >= 0, "INDI loop: feedback_delay_samples must be >= 0");
  require(!p.exact_derivative || p.actuator == ActuatorModel::first_order,
          "INDI loop: the exact derivative needs the first-order actuator (its measured u)");
}

// Ages (in samples) of the feedback the controller uses: the derivative's newest sample and u_meas
// (first-order actuator: u(t_k-age); ideal: the command of age + 1 steps ago, what was held on
// [t_k-age-1, t_k-age)).
int derivative_age(const IndiLoopParams& p) {
  return (p.derivative_unit_delay ? 1 : 0) + p.feedback_delay_samples;
}
int actuator_age(const IndiLoopParams& p) {
  return (p.actuator_unit_delay ? 1 : 0) + p.feedback_delay_samples;
}

// Lengths of the controller's delay lines, in samples: past states x(t_k-1) .. x(t_k-Lx) and past
// actuator values, u(t_k-1) .. u(t_k-Lu) measured (first-order actuator) or the past commands
// u_c(k-1) .. u_c(k-Lu) (ideal actuator, whose position is the command held).
int state_line_length(const IndiLoopParams& p) {
  return derivative_age(p) + (p.exact_derivative ? 0 : 1);
}
int actuator_line_length(const IndiLoopParams& p) {
  if (p.actuator == ActuatorModel::ideal) return actuator_age(p) + 1;
  return std::max(actuator_age(p), p.exact_derivative ? derivative_age(p) : 0);
}

}  // namespace

ContinuousLti indi_plant(const IndiLoopParams& p) {
  check_sizes(p);
  const Eigen::Index n = p.states();
  if (p.actuator == ActuatorModel::ideal) return {p.F, p.G, Eigen::MatrixXd::Identity(n, n)};
  // State [x; u]: eqs. (13), (14); both are measured.
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(2 * n, 2 * n);
  A.topLeftCorner(n, n) = p.F;
  A.topRightCorner(n, n) = p.G;
  A.bottomRightCorner(n, n) = -Eigen::MatrixXd(p.K_u.asDiagonal());
  Eigen::MatrixXd B = Eigen::MatrixXd::Zero(2 * n, n);
  B.bottomRows(n) = p.K_u.asDiagonal();
  return {A, B, Eigen::MatrixXd::Identity(2 * n, 2 * n)};
}

DiscreteLti indi_controller(const IndiLoopParams& p) {
  check_sizes(p);
  const Eigen::Index n = p.states();
  const bool ideal = p.actuator == ActuatorModel::ideal;
  const int x_line = state_line_length(p);
  const int u_line = actuator_line_length(p);
  const Eigen::Index n_y = ideal ? n : 2 * n;
  const Eigen::Index n_z = n * (x_line + u_line);
  // y = [x(t_k); u(t_k) if measured], z = [x(t_k-1) .. x(t_k-x_line); u line].
  const Eigen::Index u_line_start = n * x_line;
  const Eigen::MatrixXd W = effectiveness_inverse(p);
  const double inv_T = 1.0 / p.period_s;

  DiscreteLti c{Eigen::MatrixXd::Zero(n_z, n_z), Eigen::MatrixXd::Zero(n_z, n_y),
                Eigen::MatrixXd::Zero(n, n_z), Eigen::MatrixXd::Zero(n, n_y)};
  // u_c gets M times x or u of the given age: age 0 from the sample y, older ones from the lines.
  const auto add_state = [&](int age, const Eigen::MatrixXd& M) {
    if (age == 0)
      c.D.leftCols(n) += M;
    else
      c.C.middleCols(n * (age - 1), n) += M;
  };
  const auto add_actuator = [&](int age, const Eigen::MatrixXd& M) {
    if (age == 0)
      c.D.rightCols(n) += M;
    else
      c.C.middleCols(u_line_start + n * (age - 1), n) += M;
  };
  // Eq. (15): nu = K_x (0 - x(t_k)).
  add_state(0, -W * p.K_x.asDiagonal());
  // The derivative estimate enters with -Ghat^-1, eq. (11): backward difference or F x + G u.
  const int d = derivative_age(p);
  if (p.exact_derivative) {
    add_state(d, -W * p.F);
    add_actuator(d, -W * p.G);
  } else {
    add_state(d, -W * inv_T);
    add_state(d + 1, W * inv_T);
  }
  // u_meas: u(t_k-a) measured, or with an ideal actuator the command held on [t_k-a-1, t_k-a).
  add_actuator(ideal ? actuator_age(p) + 1 : actuator_age(p), Eigen::MatrixXd::Identity(n, n));
  // Delay lines shift by one sample per step.
  if (x_line > 0) c.B.topLeftCorner(n, n) = Eigen::MatrixXd::Identity(n, n);
  for (int age = 2; age <= x_line; ++age)
    c.A.block(n * (age - 1), n * (age - 2), n, n) = Eigen::MatrixXd::Identity(n, n);
  if (u_line > 0) {
    if (ideal) {
      // The line's newest entry is this step's command u_c(k).
      c.A.middleRows(u_line_start, n) = c.C;
      c.B.middleRows(u_line_start, n) = c.D;
    } else {
      c.B.block(u_line_start, n, n, n) = Eigen::MatrixXd::Identity(n, n);
    }
    for (int age = 2; age <= u_line; ++age)
      c.A.block(u_line_start + n * (age - 1), u_line_start + n * (age - 2), n, n) =
          Eigen::MatrixXd::Identity(n, n);
  }
  return c;
}

double indi_spectral_radius(const IndiLoopParams& params) {
  return spectral_radius(
      sampled_closed_loop(indi_plant(params), indi_controller(params), params.period_s));
}

Eigen::VectorXd indi_characteristic_polynomial(const IndiLoopParams& p) {
  check_sizes(p);
  require(p.states() == 1, "characteristic polynomial: the loop must be SISO");
  require(p.feedback_delay_samples == 0 && !p.exact_derivative,
          "characteristic polynomial: only the unit-delay variants of Fig. 3");
  const ContinuousLti plant = indi_plant(p);
  const ZohDiscretisation zoh = discretise_zoh(plant.A, plant.B, p.period_s);
  const double w = effectiveness_inverse(p)(0, 0);
  const double K_x = p.K_x(0);
  const double T = p.period_s;
  const int ad = p.actuator_unit_delay ? 1 : 0;
  const int dd = p.derivative_unit_delay ? 1 : 0;
  const int q = 1 + ad + dd;
  // Controller: U_c = z^-ad U_meas - w (K_x + z^-dd (1 - z^-1) / T) X; multiplied through by z^q.
  // Proportional and derivative terms times z^q: K_x z^q + (z - 1) z^ad / T.
  const Poly feedback =
      add(monomial(q, K_x), multiply(Poly{{-1.0 / T, 1.0 / T}}, monomial(ad, 1.0)));
  if (p.actuator == ActuatorModel::ideal) {
    // X = gamma / (z - a) U_c, U_meas = z^-(1+ad) U_c: (z^q - z^dd)(z - a) + w gamma feedback = 0.
    const double a = zoh.Phi(0, 0);
    const double gamma = zoh.Gamma(0, 0);
    const Poly open = multiply(add(monomial(q, 1.0), monomial(dd, -1.0)), Poly{{-a, 1.0}});
    return descending(add(open, w * gamma * feedback));
  }
  // Plant [x; u] with Phi = [[a, phi12]; [0, b]], Gamma = [g1; g2]:
  // X = ((z - b) g1 + phi12 g2) / D_p U_c, U = (z - a) g2 / D_p U_c, D_p = (z - a)(z - b).
  // z^q D_p - z^(1+dd) N_u + w feedback N_x = 0.
  const double a = zoh.Phi(0, 0);
  const double b = zoh.Phi(1, 1);
  const double phi12 = zoh.Phi(0, 1);
  const double g1 = zoh.Gamma(0, 0);
  const double g2 = zoh.Gamma(1, 0);
  const Poly D_p = multiply(Poly{{-a, 1.0}}, Poly{{-b, 1.0}});
  const Poly N_x{{-b * g1 + phi12 * g2, g1}};
  const Poly N_u{{-a * g2, g2}};
  const Poly characteristic =
      add(add(multiply(monomial(q, 1.0), D_p), multiply(monomial(1 + dd, -1.0), N_u)),
          w * multiply(feedback, N_x));
  return descending(characteristic);
}

Eigen::VectorXcd polynomial_roots(const Eigen::VectorXd& coefficients) {
  require(coefficients.size() >= 1 && coefficients(0) != 0.0,
          "polynomial_roots: leading coefficient must be nonzero");
  const Eigen::Index degree = coefficients.size() - 1;
  if (degree == 0) return Eigen::VectorXcd(0);
  // Companion matrix: its eigenvalues are the roots.
  Eigen::MatrixXd companion = Eigen::MatrixXd::Zero(degree, degree);
  companion.row(0) = -coefficients.tail(degree).transpose() / coefficients(0);
  companion.bottomLeftCorner(degree - 1, degree - 1).setIdentity();
  return companion.eigenvalues();
}

bool jury_stable(const Eigen::VectorXd& coefficients) {
  require(coefficients.size() >= 1 && coefficients(0) != 0.0,
          "jury_stable: leading coefficient must be nonzero");
  // Each pair of rows of Jury's table reduces the degree by one: with p*(z) = z^n p(1/z), the next
  // row is (a_n p(z) - a_0 p*(z)) / z, and every root is inside the unit circle iff |a_0| < |a_n|
  // holds at every reduction (Jury 1964; the Schur-Cohn recursion).
  Eigen::VectorXd row = coefficients;  // highest power first
  while (row.size() > 1) {
    const double leading = row(0);
    const double constant = row(row.size() - 1);
    if (!(std::abs(constant) < std::abs(leading))) return false;
    const Eigen::VectorXd reduced = (leading * row - constant * row.reverse()).head(row.size() - 1);
    row = reduced / reduced.cwiseAbs().maxCoeff();  // rescaled against over- and underflow
  }
  return true;
}

}  // namespace indisim::analysis
