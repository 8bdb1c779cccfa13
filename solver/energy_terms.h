#ifndef CDSP_SOLVER_ENERGY_TERMS_H_
#define CDSP_SOLVER_ENERGY_TERMS_H_

// The terms of cdsp's energy, each behind one interface: what a term adds
// to a problem, how its weight is made free of the mesh's size, and how its
// blocks follow a new reference shape. ShapeEnergy keeps them in one list
// (EnergyTermList); docs/architecture.md has the recipe for a new one.

#include <ceres/problem.h>

#include <atomic>
#include <memory>
#include <vector>

#include "cdsp/core/mesh.h"

namespace cdsp {

class ShapeEnergy;
struct ShapeEnergyOptions;

/// What a term's blocks are built or moved against.
struct TermSetting {
  TermSetting(const ShapeEnergy& energy, const Mesh& reference)
      : energy(energy), reference(reference) {}

  const ShapeEnergy& energy;
  /// The shape whose angles, lengths, areas and positions the term keeps
  /// (the mesh, or a later shape during metric evolution).
  const Mesh& reference;
  /// The term's k (EnergyTerm::Weight).
  double weight = 0;
  /// What multiplies the metric term's weight (the reconstruction's
  /// continuation).
  double metric_scale = 1;
  /// false: no per-face fold guards (the caller guards the whole mesh).
  bool per_face_guards = true;
  /// Where the fold guards count their refusals.
  std::shared_ptr<std::atomic<int>> guard_refusals;
};

/// One term's residual blocks in one problem, and what moving them to a new
/// reference takes.
class TermBlocks {
 public:
  virtual ~TermBlocks() = default;

  /// Whether MoveTo can follow `setting.reference` without other blocks.
  virtual bool CanMoveTo(const TermSetting& setting) const;
  /// Moves the blocks' reference to `setting.reference`, as if AddTo had
  /// been given it. When `cost_change` is set, adds to it how the term's
  /// cost (½ Σ of squared residuals) changed at the reference's own
  /// positions. Terms that keep no reference do nothing.
  virtual void MoveTo(const TermSetting& setting, double* cost_change);

  std::vector<ceres::ResidualBlockId> ids;
};

/// One term of the energy.
class EnergyTerm {
 public:
  /// The option that weighs a term: a member of ShapeEnergyOptions, its
  /// name in the option table (flag, JSON key, Python keyword) and help.
  struct WeightOption {
    const char* name = nullptr;  ///< null: the term has no weight
    double ShapeEnergyOptions::*member = nullptr;
    const char* help = "";
  };

  virtual ~EnergyTerm() = default;

  /// The name reports and EnergyBlocks use.
  virtual const char* name() const = 0;
  /// false for terms whose residuals are zero or fail (the fold guard):
  /// reports leave them out.
  virtual bool carries_energy() const { return true; }
  /// Its weight's option; the option table lists it among the energy's.
  virtual WeightOption weight_option() const { return {}; }
  /// The term's k in E = ½ Σ k E_term: its option's weight over Divisor,
  /// which makes it free of the mesh's size and resolution (0 without a
  /// weight option or a positive divisor); the barriers add no blocks at 0.
  double Weight(const ShapeEnergy& energy) const;
  /// What the weight is divided by: 1, or the mesh's area, its faces, …
  virtual double Divisor(const ShapeEnergy&) const { return 1; }
  /// Adds the term's residual blocks over `x` (3 doubles per vertex).
  virtual std::unique_ptr<TermBlocks> AddTo(const TermSetting& setting,
                                            ceres::Problem& problem,
                                            double* x) const = 0;
};

/// The energy's terms, in the order their blocks enter a problem:
/// curvature (Eq. 5), metric (Eq. 6 or 7), angle barrier, fold guard, hinge
/// barrier, displacement (Eq. 8).
const std::vector<std::shared_ptr<const EnergyTerm>>& EnergyTermList();

}  // namespace cdsp

#endif  // CDSP_SOLVER_ENERGY_TERMS_H_
