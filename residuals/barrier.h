#ifndef CDSP_RESIDUALS_BARRIER_H_
#define CDSP_RESIDUALS_BARRIER_H_

namespace cdsp::internal {

/// The barrier both triangle-quality terms are made of (the angle barrier
/// and the hinge barrier): w ψ(t), ψ(t) = (1 − t)² / t below t = 1 and 0
/// from there on. It is C¹ at t = 1 and rises without bound as t → 0.
inline double BarrierValue(double weight, double t) {
  return t < 1 ? weight * (1 - t) * (1 - t) / t : 0;
}

/// w ψ'(t), ψ'(t) = (t² − 1) / t² below t = 1, 0 from there on.
inline double BarrierSlope(double weight, double t) {
  return t < 1 ? weight * (t * t - 1) / (t * t) : 0;
}

}  // namespace cdsp::internal

#endif  // CDSP_RESIDUALS_BARRIER_H_
