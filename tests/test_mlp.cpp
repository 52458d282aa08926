// The MLP's hand-written backward pass against finite differences, the per-sample squared
// gradients against a brute-force loop, and the orthogonal initialization.
#include <catch2/catch.hpp>

#include "core/nn/mlp.hpp"

using namespace otec;

namespace {

Eigen::MatrixXd random_matrix(Eigen::Index rows, Eigen::Index cols, Rng& rng) {
  Eigen::MatrixXd m(rows, cols);
  for (Eigen::Index i = 0; i < m.size(); ++i) m.data()[i] = rng.normal();
  return m;
}

// Loss = Σ C ∘ net(X), so d loss / d output = C.
double weighted_output(const Mlp<double>& net, const Eigen::VectorXd& params, const Eigen::MatrixXd& x,
                       const Eigen::MatrixXd& c) {
  MlpWorkspace<double> ws(net.shape(), x.cols());
  return (net.forward(params.data(), x, ws).array() * c.array()).sum();
}

double max_relative_error(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  double worst = 0;
  for (Eigen::Index i = 0; i < a.size(); ++i) {
    const double scale = std::max({std::abs(a[i]), std::abs(b[i]), 1e-6});
    worst = std::max(worst, std::abs(a[i] - b[i]) / scale);
  }
  return worst;
}

}  // namespace

TEST_CASE("MLP backward matches central finite differences", "[nn][gradient]") {
  const Activation activation = GENERATE(Activation::relu, Activation::tanh);
  const Mlp<double> net(MlpShape(4, {7, 5}, 3, activation));
  Rng rng(7);
  Eigen::VectorXd params(net.shape().parameter_count());
  net.init_orthogonal(params.data(), {1.4, 1.4, 0.8}, rng);
  for (const auto& layer : net.shape().layers()) {
    for (Eigen::Index k = 0; k < layer.out; ++k) params[layer.bias_offset + k] = 0.3 * rng.normal();
  }
  const Eigen::MatrixXd x = random_matrix(4, 6, rng);
  const Eigen::MatrixXd c = random_matrix(3, 6, rng);

  MlpWorkspace<double> ws(net.shape(), 6);
  net.forward(params.data(), x, ws);
  Eigen::VectorXd analytic = Eigen::VectorXd::Zero(params.size());
  net.backward(params.data(), x, c, ws, analytic.data());

  Eigen::VectorXd numeric(params.size());
  const double h = 1e-6;
  for (Eigen::Index i = 0; i < params.size(); ++i) {
    Eigen::VectorXd p = params;
    p[i] += h;
    const double up = weighted_output(net, p, x, c);
    p[i] -= 2 * h;
    numeric[i] = (up - weighted_output(net, p, x, c)) / (2 * h);
  }
  CHECK(max_relative_error(analytic, numeric) < 1e-5);
}

TEST_CASE("backward_squared sums squared per-sample gradients (one GEMM per layer)", "[nn][fisher]") {
  const Mlp<double> net(MlpShape(4, {6, 6}, 3, Activation::relu));
  Rng rng(3);
  Eigen::VectorXd params(net.shape().parameter_count());
  net.init_orthogonal(params.data(), {1.4, 1.4, 1.0}, rng);
  const Eigen::MatrixXd x = random_matrix(4, 5, rng);
  const Eigen::MatrixXd d = random_matrix(3, 5, rng);

  Eigen::VectorXd brute = Eigen::VectorXd::Zero(params.size());
  for (Eigen::Index i = 0; i < x.cols(); ++i) {
    MlpWorkspace<double> one(net.shape(), 1);
    net.forward(params.data(), x.col(i), one);
    Eigen::VectorXd g = Eigen::VectorXd::Zero(params.size());
    net.backward(params.data(), x.col(i), d.col(i), one, g.data());
    brute += g.cwiseAbs2();
  }
  MlpWorkspace<double> ws(net.shape(), 5);
  net.forward(params.data(), x, ws);
  Eigen::VectorXd batched = Eigen::VectorXd::Zero(params.size());
  net.backward_squared(params.data(), x, d, ws, batched.data());
  CHECK(max_relative_error(batched, brute) < 1e-12);
}

TEST_CASE("orthogonal init: WᵀW = gain²·I for square and tall layers, WWᵀ for wide, zero biases", "[nn][init]") {
  const Mlp<double> net(MlpShape(4, {8, 8}, 3, Activation::relu));
  Rng rng(11);
  Eigen::VectorXd params = Eigen::VectorXd::Constant(net.shape().parameter_count(), 9.0);
  const double gain = std::sqrt(2.0);
  net.init_orthogonal(params.data(), {gain, gain, 0.01}, rng);
  const auto& layers = net.shape().layers();
  auto weight = [&](std::size_t l) {
    return Eigen::Map<const Eigen::MatrixXd>(params.data() + layers[l].weight_offset, layers[l].out, layers[l].in);
  };
  CHECK((weight(0).transpose() * weight(0) - 2.0 * Eigen::MatrixXd::Identity(4, 4)).cwiseAbs().maxCoeff() < 1e-12);
  CHECK((weight(1).transpose() * weight(1) - 2.0 * Eigen::MatrixXd::Identity(8, 8)).cwiseAbs().maxCoeff() < 1e-12);
  CHECK((weight(2) * weight(2).transpose() - 1e-4 * Eigen::MatrixXd::Identity(3, 3)).cwiseAbs().maxCoeff() < 1e-15);
  for (const auto& layer : layers) {
    CHECK(Eigen::Map<const Eigen::VectorXd>(params.data() + layer.bias_offset, layer.out).isZero());
  }
  // The same seed draws the same weights; another seed others.
  Eigen::VectorXd again(params.size()), other(params.size());
  Rng same(11), different(12);
  net.init_orthogonal(again.data(), {gain, gain, 0.01}, same);
  net.init_orthogonal(other.data(), {gain, gain, 0.01}, different);
  CHECK(again == params);
  CHECK(other != params);
}
