#include "core/nn/mlp.hpp"

#include <algorithm>
#include <cmath>
#include <type_traits>

#include "core/common/errors.hpp"

namespace otec {

Activation parse_activation(const std::string& name) {
  if (name == "relu") return Activation::relu;
  if (name == "tanh") return Activation::tanh;
  throw InputError("network.activation: '" + name + "' is not relu or tanh");
}

MlpShape::MlpShape(int inputs, const std::vector<int>& hidden, int outputs, Activation activation)
    : activation_(activation) {
  Eigen::Index in = inputs;
  std::vector<int> widths = hidden;
  widths.push_back(outputs);
  for (int width : widths) {
    DenseLayer layer;
    layer.in = in;
    layer.out = width;
    layer.weight_offset = parameter_count_;
    layer.bias_offset = parameter_count_ + layer.in * layer.out;
    parameter_count_ = layer.bias_offset + layer.out;
    layers_.push_back(layer);
    in = width;
  }
}

Eigen::Index MlpShape::widest() const {
  Eigen::Index w = 0;
  for (const auto& l : layers_) w = std::max({w, l.in, l.out});
  return w;
}

template <typename Scalar>
MlpWorkspace<Scalar>::MlpWorkspace(const MlpShape& shape, Eigen::Index max_batch)
    : gemm_scratch(shape.widest(), max_batch) {
  for (const auto& layer : shape.layers()) {
    activations.emplace_back(Matrix::Zero(layer.out, max_batch));
    deltas.emplace_back(Matrix::Zero(layer.out, max_batch));
  }
}

namespace {

template <typename Scalar>
using ConstMap = Eigen::Map<const Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>>;
template <typename Scalar>
using Map = Eigen::Map<Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>>;
template <typename Scalar>
using ConstVectorMap = Eigen::Map<const Eigen::Matrix<Scalar, Eigen::Dynamic, 1>>;
template <typename Scalar>
using VectorMap = Eigen::Map<Eigen::Matrix<Scalar, Eigen::Dynamic, 1>>;

// The minibatch products: float through the kernels of core/nn/gemm (one fused chain per
// element, the same floats on every CPU), double — the finite-difference checks' precision —
// through Eigen.

// z = w·x + bias, clamped at zero when `relu`.
template <typename W, typename X, typename Z, typename Scalar>
void affine(const W& w, const X& x, const Scalar* bias, bool relu, Z& z, GemmScratch& scratch) {
  if constexpr (std::is_same_v<Scalar, float>) {
    product(w, x, z, {bias, relu}, &scratch);
  } else {
    z.noalias() = w * x;
    z.colwise() += ConstVectorMap<Scalar>(bias, z.rows());
    if (relu) z = z.cwiseMax(Scalar(0));
  }
}

// gw += delta·belowᵀ, or gw = 0 + delta·belowᵀ when overwriting.
template <typename D, typename B, typename G>
void weight_gradient(const D& delta, const B& below, G& gw, GradientWrite write) {
  if constexpr (std::is_same_v<typename D::Scalar, float>) {
    if (write == GradientWrite::overwrite) {
      product_transposed_rhs(delta, below, gw);
    } else {
      product_add_transposed_rhs(delta, below, gw);
    }
  } else {
    if (write == GradientWrite::overwrite) gw.setZero();
    gw.noalias() += delta * below.transpose();
  }
}

// previous = wᵀ·delta, zeroed where `active` (the ReLU's output) is not positive when given.
template <typename W, typename D, typename P, typename A>
void input_gradient(const W& w, const D& delta, P& previous, GemmScratch& scratch, const A* active) {
  using Scalar = typename W::Scalar;
  if constexpr (std::is_same_v<Scalar, float>) {
    product_transposed_lhs(w, delta, previous, scratch,
                           active == nullptr ? ReluGate{} : ReluGate{active->data(), active->outerStride()});
  } else {
    previous.noalias() = w.transpose() * delta;
    if (active != nullptr) previous = (active->array() > Scalar(0)).select(previous, Scalar(0));
  }
}

}  // namespace

template <typename Scalar>
auto Mlp<Scalar>::forward(const Scalar* params, const ConstMatrixRef& input, MlpWorkspace<Scalar>& ws) const
    -> decltype(ws.activations.back().leftCols(0)) {
  const Eigen::Index batch = input.cols();
  ws.batch = batch;
  const auto& layers = shape_.layers();
  for (std::size_t l = 0; l < layers.size(); ++l) {
    const DenseLayer& layer = layers[l];
    const ConstMap<Scalar> w(params + layer.weight_offset, layer.out, layer.in);
    const Scalar* b = params + layer.bias_offset;
    auto z = ws.activations[l].leftCols(batch);
    const bool hidden = l + 1 < layers.size();
    const bool relu = hidden && shape_.activation() == Activation::relu;
    if (l == 0) {
      affine(w, input, b, relu, z, ws.gemm_scratch);
    } else {
      affine(w, ws.activations[l - 1].leftCols(batch), b, relu, z, ws.gemm_scratch);
    }
    if (hidden && !relu) z = z.array().tanh();
  }
  return ws.activations.back().leftCols(batch);
}

template <typename Scalar>
template <typename Mlp<Scalar>::PerSample What>
void Mlp<Scalar>::backpropagate(const Scalar* params, const ConstMatrixRef& input, const ConstMatrixRef& d_output,
                                MlpWorkspace<Scalar>& ws, Scalar* out, GradientWrite write) const {
  const Eigen::Index batch = ws.batch;
  const auto& layers = shape_.layers();
  ws.deltas.back().leftCols(batch) = d_output;
  for (std::size_t l = layers.size(); l-- > 0;) {
    const DenseLayer& layer = layers[l];
    auto delta = ws.deltas[l].leftCols(batch);
    Map<Scalar> gw(out + layer.weight_offset, layer.out, layer.in);
    VectorMap<Scalar> gb(out + layer.bias_offset, layer.out);
    const auto below = [&]() -> Eigen::Ref<const Matrix> {
      if (l == 0) return input;
      return ws.activations[l - 1].leftCols(batch);
    };
    if constexpr (What == PerSample::squared) {
      gw.noalias() += delta.cwiseAbs2() * below().cwiseAbs2().transpose();
      gb += delta.cwiseAbs2().rowwise().sum();
    } else if constexpr (What == PerSample::absolute) {
      gw.noalias() += delta.cwiseAbs() * below().cwiseAbs().transpose();
      gb += delta.cwiseAbs().rowwise().sum();
    } else {
      weight_gradient(delta, below(), gw, write);
      if (write == GradientWrite::overwrite) gb.setZero();
      gb += delta.rowwise().sum();
    }
    if (l == 0) break;
    delta_below(params, l, ws);
  }
}

// ws.deltas[l − 1] from ws.deltas[l]: through layer l's weights and the activation below it.
template <typename Scalar>
void Mlp<Scalar>::delta_below(const Scalar* params, std::size_t l, MlpWorkspace<Scalar>& ws) const {
  const Eigen::Index batch = ws.batch;
  const DenseLayer& layer = shape_.layers()[l];
  const ConstMap<Scalar> w(params + layer.weight_offset, layer.out, layer.in);
  const auto delta = ws.deltas[l].leftCols(batch);
  auto previous = ws.deltas[l - 1].leftCols(batch);
  const auto a = ws.activations[l - 1].leftCols(batch);
  if (shape_.activation() == Activation::relu) {
    input_gradient(w, delta, previous, ws.gemm_scratch, &a);
  } else {
    input_gradient(w, delta, previous, ws.gemm_scratch, static_cast<const decltype(a)*>(nullptr));
    previous.array() *= Scalar(1) - a.array().square();
  }
}

template <typename Scalar>
void Mlp<Scalar>::backward(const Scalar* params, const ConstMatrixRef& input, const ConstMatrixRef& d_output,
                           MlpWorkspace<Scalar>& ws, Scalar* grads, GradientWrite write) const {
  backpropagate<PerSample::summed>(params, input, d_output, ws, grads, write);
}

template <typename Scalar>
void Mlp<Scalar>::backward_squared(const Scalar* params, const ConstMatrixRef& input, const ConstMatrixRef& d_output,
                                   MlpWorkspace<Scalar>& ws, Scalar* squared_grads) const {
  backpropagate<PerSample::squared>(params, input, d_output, ws, squared_grads);
}

template <typename Scalar>
void Mlp<Scalar>::backward_absolute(const Scalar* params, const ConstMatrixRef& input, const ConstMatrixRef& d_output,
                                    MlpWorkspace<Scalar>& ws, Scalar* absolute_grads) const {
  backpropagate<PerSample::absolute>(params, input, d_output, ws, absolute_grads);
}

template <typename Scalar>
void Mlp<Scalar>::backward_input(const Scalar* params, const ConstMatrixRef& d_output, MlpWorkspace<Scalar>& ws,
                                 Eigen::Ref<Matrix> d_input) const {
  const auto& layers = shape_.layers();
  ws.deltas.back().leftCols(ws.batch) = d_output;
  for (std::size_t l = layers.size() - 1; l > 0; --l) delta_below(params, l, ws);
  const DenseLayer& first = layers.front();
  const ConstMap<Scalar> w(params + first.weight_offset, first.out, first.in);
  const auto delta = ws.deltas.front().leftCols(ws.batch);
  input_gradient(w, delta, d_input, ws.gemm_scratch, static_cast<const decltype(delta)*>(nullptr));
}

template <typename Scalar>
void Mlp<Scalar>::init_glorot_uniform(Scalar* params, Rng& rng) const {
  for (const DenseLayer& layer : shape_.layers()) {
    const double limit = std::sqrt(6.0 / static_cast<double>(layer.in + layer.out));
    Map<Scalar> w(params + layer.weight_offset, layer.out, layer.in);
    for (Eigen::Index c = 0; c < layer.in; ++c) {
      for (Eigen::Index r = 0; r < layer.out; ++r) w(r, c) = static_cast<Scalar>(limit * (2.0 * rng.uniform() - 1.0));
    }
    VectorMap<Scalar>(params + layer.bias_offset, layer.out).setZero();
  }
}

template <typename Scalar>
void Mlp<Scalar>::init_orthogonal(Scalar* params, const std::vector<double>& gains, Rng& rng) const {
  const auto& layers = shape_.layers();
  for (std::size_t l = 0; l < layers.size(); ++l) {
    const DenseLayer& layer = layers[l];
    const Eigen::Index rows = layer.out, cols = layer.in;
    const bool transpose = rows < cols;
    const Eigen::Index tall = std::max(rows, cols), wide = std::min(rows, cols);
    Eigen::MatrixXd gaussian(tall, wide);
    // Row-major fill of the (rows × cols) matrix torch draws, then transposed when wide.
    Eigen::MatrixXd drawn(rows, cols);
    for (Eigen::Index r = 0; r < rows; ++r) {
      for (Eigen::Index c = 0; c < cols; ++c) drawn(r, c) = rng.normal();
    }
    gaussian = transpose ? Eigen::MatrixXd(drawn.transpose()) : drawn;
    const Eigen::HouseholderQR<Eigen::MatrixXd> qr(gaussian);
    Eigen::MatrixXd q = qr.householderQ() * Eigen::MatrixXd::Identity(tall, wide);
    const Eigen::MatrixXd r = qr.matrixQR().topRows(wide).template triangularView<Eigen::Upper>();
    for (Eigen::Index k = 0; k < wide; ++k) {
      if (r(k, k) < 0) q.col(k) *= -1.0;  // makes the factorization unique, as torch does
    }
    const Eigen::MatrixXd weight = (transpose ? Eigen::MatrixXd(q.transpose()) : q) * gains.at(l);
    Map<Scalar>(params + layer.weight_offset, rows, cols) = weight.cast<Scalar>();
    VectorMap<Scalar>(params + layer.bias_offset, layer.out).setZero();
  }
}

template struct MlpWorkspace<float>;
template struct MlpWorkspace<double>;
template class Mlp<float>;
template class Mlp<double>;

}  // namespace otec
