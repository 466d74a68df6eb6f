#pragma once
/// \file
/// Direct assembly of the reduced stiffness Tᵀ K T (u_full = T q, fem/constraints.hpp) into the
/// upper triangle of a compressed-column matrix with 64-bit indices: the layout CHOLMOD
/// factorizes without a copy. No triplets and no full matrix are formed. An element whose dofs
/// are all independent adds its matrix as is; an element touching eliminated dofs adds
/// Teᵀ Ke Te, with Te its rows of T (clamped dofs drop out, RBE2 face dofs move onto the
/// reference node).
///
/// Two stages (docs/architecture.md, "FE modelling", factor once / solve many): the pattern
/// (ReducedPattern) depends on the topology and the elimination only and is built once; the values
/// are re-assembled per pose. Values are assembled in parallel over element colours: elements of
/// one colour share no reduced dof, so threads write disjoint entries without locks, and the sum
/// order is fixed (results are bitwise reproducible whatever the thread count).
#include <cstdint>
#include <vector>

#include "fem/constraints.hpp"
#include "fem/dof_map.hpp"
#include "fem/model.hpp"

namespace stiffx::fem {

/// The symbolic part of the reduced assembly.
struct ReducedPattern {
  int n = 0;  ///< reduced dofs
  /// Elements in assembly order: beams, connectors, superelements, solids (a connector without a
  /// spring has no dofs). Per element e: its sorted, distinct reduced dofs red_dofs[red_ptr[e] …
  /// red_ptr[e+1]).
  std::vector<std::int64_t> red_ptr;
  std::vector<int> red_dofs;
  std::vector<unsigned char> transformed;  ///< element touches an eliminated dof (Teᵀ Ke Te)
  /// Elements by colour: colour k holds by_group[group_ptr[k] … group_ptr[k+1]). The last
  /// group is assembled serially (elements that found no free colour, e.g. the many elements of
  /// one RBE2 face, which all touch its reference node).
  std::vector<int> group_ptr;
  std::vector<int> by_group;
  UpperMatrix K;  ///< the pattern, values zero until assemble_reduced_values
  int n_beams = 0, n_connectors = 0, n_superelements = 0, n_solids = 0;
  double seconds = 0;  ///< wall time of build_reduced_pattern
  /// What the pattern was built from: every element's nodes, the dofs per node, and the
  /// pattern of T (its values not). build_reduced_pattern keeps a pattern whose key is the same
  /// (a pose sweep: the same topology and slave choice at every pose).
  std::vector<std::int64_t> key;
  bool reused = false;  ///< the last build_reduced_pattern kept the pattern
};

/// Builds the pattern of Tᵀ K T for `model` under `reduction`, or keeps `pattern` when it was
/// built from the same element nodes, dofs per node and pattern of T (ReducedPattern::key). Uses
/// `n_threads` threads (0: one below 4000 elements, else the hardware concurrency, at most 8).
void build_reduced_pattern(const Model& model, const DofMap& dofs, const Reduction& reduction,
                           ReducedPattern& pattern, int n_threads = 0);

/// Assembles the values of Tᵀ K T into pattern.K (overwriting them). The model must have the
/// topology the pattern was built for. Throws BadElement / InputError from the elements (the
/// first one, whichever thread hit it). Returns the wall time [s].
double assemble_reduced_values(const Model& model, const DofMap& dofs, const Reduction& reduction,
                               ReducedPattern& pattern, int n_threads = 0);

/// ‖A‖∞ of the symmetric matrix whose upper triangle is `U` (max absolute row sum).
double symmetric_inf_norm(const UpperMatrix& U);

/// Y = A X for the symmetric A whose upper triangle is `U`.
MatX symmetric_product(const UpperMatrix& U, const MatX& X);

/// The full symmetric matrix (both triangles, 32-bit indices) of the upper triangle `U`.
SparseMatrix full_from_upper(const UpperMatrix& U);

/// Upper triangle of a symmetric matrix given with both triangles (or only the upper).
UpperMatrix upper_of(const SparseMatrix& A);

}  // namespace stiffx::fem
