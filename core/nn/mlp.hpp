#pragma once
// A multilayer perceptron over one flat parameter vector: each layer's weight (out × in,
// column-major) and bias are Eigen::Map views into it, so parameters, gradients, Adam
// moments and EWC's Fisher/anchors are all plain vectors of the same length.
// Batches are matrices of features × samples; forward and backward are GEMMs.
#include <Eigen/Dense>
#include <optional>
#include <string>
#include <vector>

#include "core/common/rng.hpp"
#include "core/nn/gemm.hpp"

namespace otec {

enum class Activation { relu, tanh };

// Whether backward adds its gradient to the vector given, or writes it there (the floats of
// adding to zeros, without zeroing first).
enum class GradientWrite { add, overwrite };
Activation parse_activation(const std::string& name);

struct DenseLayer {
  Eigen::Index in = 0, out = 0;
  Eigen::Index weight_offset = 0, bias_offset = 0;
};

// The architecture: sizes and where each layer lives in the flat vector.
class MlpShape {
 public:
  MlpShape(int inputs, const std::vector<int>& hidden, int outputs, Activation activation);
  const std::vector<DenseLayer>& layers() const { return layers_; }
  Eigen::Index parameter_count() const { return parameter_count_; }
  Eigen::Index inputs() const { return layers_.front().in; }
  Eigen::Index outputs() const { return layers_.back().out; }
  Activation activation() const { return activation_; }
  Eigen::Index widest() const;

 private:
  std::vector<DenseLayer> layers_;
  Eigen::Index parameter_count_ = 0;
  Activation activation_;
};

// Activations kept from forward for backward; allocated once for up to `max_batch` samples.
template <typename Scalar>
struct MlpWorkspace {
  using Matrix = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
  MlpWorkspace(const MlpShape& shape, Eigen::Index max_batch);
  std::vector<Matrix> activations;  // per layer: out × max_batch (last = network output)
  std::vector<Matrix> deltas;       // per layer: out × max_batch
  GemmScratch gemm_scratch;         // the transposes of the input-gradient product
  Eigen::Index batch = 0;           // samples in the last forward
};

// A workspace kept between calls and grown to the widest batch asked for: the evaluations,
// which run after every update on batches of every regime's length.
template <typename Scalar>
class GrowingWorkspace {
 public:
  MlpWorkspace<Scalar>& at_least(const MlpShape& shape, Eigen::Index batch) {
    if (!workspace_ || workspace_->activations.front().cols() < batch) workspace_.emplace(shape, batch);
    return *workspace_;
  }

 private:
  std::optional<MlpWorkspace<Scalar>> workspace_;
};

template <typename Scalar>
class Mlp {
 public:
  using Matrix = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
  using Vector = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;
  using ConstMatrixRef = Eigen::Ref<const Matrix>;

  explicit Mlp(MlpShape shape) : shape_(std::move(shape)) {}
  const MlpShape& shape() const { return shape_; }

  // Output (outputs × batch) is a block of ws.activations.back().
  auto forward(const Scalar* params, const ConstMatrixRef& input, MlpWorkspace<Scalar>& ws) const
      -> decltype(ws.activations.back().leftCols(0));

  // Adds d(loss)/d(params) to `grads` (or writes it, by `write`), given d(loss)/d(output) for
  // the last forward's batch.
  void backward(const Scalar* params, const ConstMatrixRef& input, const ConstMatrixRef& d_output,
                MlpWorkspace<Scalar>& ws, Scalar* grads, GradientWrite write = GradientWrite::add) const;

  // Adds Σ over samples of the squared per-sample gradient (the diagonal empirical Fisher
  // of EWC) to `squared_grads`: for a dense layer (Δ∘Δ)(A∘A)ᵀ, one extra GEMM.
  void backward_squared(const Scalar* params, const ConstMatrixRef& input, const ConstMatrixRef& d_output,
                        MlpWorkspace<Scalar>& ws, Scalar* squared_grads) const;

  // Adds Σ over samples of the absolute per-sample gradient (MAS's importance) to
  // `absolute_grads`: for a dense layer |Δ||A|ᵀ, since |δ_i·a_j| = |δ_i|·|a_j| per sample.
  void backward_absolute(const Scalar* params, const ConstMatrixRef& input, const ConstMatrixRef& d_output,
                         MlpWorkspace<Scalar>& ws, Scalar* absolute_grads) const;

  // d(loss)/d(input) alone (no parameter gradient), given d(loss)/d(output) for the last
  // forward's batch: what SAC's actor loss needs of a critic, ∂Q/∂a. Uses ws.deltas.
  void backward_input(const Scalar* params, const ConstMatrixRef& d_output, MlpWorkspace<Scalar>& ws,
                      Eigen::Ref<Matrix> d_input) const;

  // Orthogonal weights (as torch.nn.init.orthogonal_) scaled by gains[layer]; zero biases.
  void init_orthogonal(Scalar* params, const std::vector<double>& gains, Rng& rng) const;
  // Glorot-uniform weights, U(−l, l) with l = √(6/(in + out)) (Keras's Dense default); zero biases.
  void init_glorot_uniform(Scalar* params, Rng& rng) const;

 private:
  enum class PerSample { summed, squared, absolute };  // what backpropagate adds per parameter
  template <PerSample What>
  void backpropagate(const Scalar* params, const ConstMatrixRef& input, const ConstMatrixRef& d_output,
                     MlpWorkspace<Scalar>& ws, Scalar* out, GradientWrite write = GradientWrite::add) const;
  void delta_below(const Scalar* params, std::size_t l, MlpWorkspace<Scalar>& ws) const;
  MlpShape shape_;
};

extern template struct MlpWorkspace<float>;
extern template struct MlpWorkspace<double>;
extern template class Mlp<float>;
extern template class Mlp<double>;

}  // namespace otec
