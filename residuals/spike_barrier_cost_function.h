#ifndef CDSP_RESIDUALS_SPIKE_BARRIER_COST_FUNCTION_H_
#define CDSP_RESIDUALS_SPIKE_BARRIER_COST_FUNCTION_H_

#include <ceres/ceres.h>

#include <memory>
#include <vector>

namespace cdsp {

/// Keeps a vertex from being flung out of its one-ring (not the paper's):
/// a smooth barrier on how much more its spokes stretch than its rim,
/// against the input,
///
///   x = mean over spokes of s_e − mean over rim edges of s_e,
///   s_e = log(|e| / L_e),  L_e the input's length (or a floor, below),
///   r = w ψ(t),  t = (log λ − x) / (log λ − log λ₀),
///   ψ(t) = (1 − t)² / t for t < 1, else 0,
///
/// so a vertex whose spokes stretch less than λ₀ times its rim costs
/// nothing, and the cost rises without bound as they near λ times it (the
/// evaluation fails at or beyond: Ceres refuses the step). Spokes and rim
/// point every way around the vertex, so any smooth deformation, however
/// large or uneven (a rescaling, a bend, a stretch along one direction),
/// keeps x near 0; a vertex pushed out or in by D edge lengths has x ≈
/// log D. The metric term cannot see that: its reference moves on with the
/// shape in every outer iteration, while this term keeps the input's
/// lengths.
///
/// Parameter blocks: the vertex, then its neighbours (3 doubles each).
/// Jacobian: 1 × 3 per block, w ψ'(t) (−1 / (log λ − log λ₀)) ∂x, with
/// ∂s_pq/∂q = (q − p) / |q − p|² = −∂s_pq/∂p. Returns false when an edge
/// has zero length or t ≤ 0.
class SpikeBarrierCostFunction : public ceres::CostFunction {
 public:
  /// An edge between parameter blocks `a` and `b` with its input length
  /// `length` (positive) and its share of x (1/spokes or −1/rim edges).
  struct Edge {
    int a, b;
    double length, coefficient;
  };
  /// `onset` λ₀ and `limit` λ with 1 < λ₀ < λ.
  SpikeBarrierCostFunction(int num_blocks, std::vector<Edge> edges,
                           double onset, double limit, double weight);
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;

  /// x at `parameters` (for tests and reports); NaN for a zero-length edge.
  double Excess(double const* const* parameters) const;

 private:
  std::vector<Edge> edges_;
  double log_limit_, log_range_, weight_;
};

/// The spike barrier of vertex `v` with neighbours `ring` (the parameter
/// blocks after v's, in that order) and `rim` (pairs of vertices, edges
/// opposite v in its faces), each edge's input length from `length(p, q)`.
/// Returns null when an edge has zero length.
template <typename Length>
std::unique_ptr<SpikeBarrierCostFunction> MakeSpikeBarrier(
    int v, const std::vector<int>& ring,
    const std::vector<std::pair<int, int>>& rim, const Length& length,
    double onset, double limit, double weight);

/// The numeric twin (central differences of the same residual).
std::unique_ptr<ceres::CostFunction> NumericTwinOf(
    std::shared_ptr<const SpikeBarrierCostFunction> analytic);

template <typename Length>
std::unique_ptr<SpikeBarrierCostFunction> MakeSpikeBarrier(
    int v, const std::vector<int>& ring,
    const std::vector<std::pair<int, int>>& rim, const Length& length,
    double onset, double limit, double weight) {
  auto block = [&](int vertex) {
    if (vertex == v) return 0;
    for (std::size_t k = 0; k < ring.size(); ++k)
      if (ring[k] == vertex) return static_cast<int>(k) + 1;
    return -1;
  };
  std::vector<SpikeBarrierCostFunction::Edge> edges;
  for (int u : ring)
    edges.push_back({0, block(u), length(v, u), 1.0 / ring.size()});
  for (const auto& [p, q] : rim)
    edges.push_back({block(p), block(q), length(p, q), -1.0 / rim.size()});
  for (const auto& e : edges)
    if (!(e.length > 0) || e.a < 0 || e.b < 0) return nullptr;
  return std::make_unique<SpikeBarrierCostFunction>(
      static_cast<int>(ring.size()) + 1, std::move(edges), onset, limit,
      weight);
}

}  // namespace cdsp

#endif  // CDSP_RESIDUALS_SPIKE_BARRIER_COST_FUNCTION_H_
