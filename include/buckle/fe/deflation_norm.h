// SPDX-License-Identifier: LGPL-2.1-or-later
#pragma once

#include <buckle/core/parameter_tools.h>
#include <buckle/fe/problem.h>

#include <deal.II/base/parameter_handler.h>

#include <string>

namespace buckle
{
  /**
   * The norm deflation measures distances in: over the displacement only,
   * either the Euclidean norm of its coefficients or the L2 / H1 norm on the
   * reference domain (through the displacement mass / stiffness matrix M, so
   * |v|^2 = v^T M v). Optionally normalised to a root-mean-square value (by
   * the number of coefficients or the reference volume), so that a distance
   * reads in units of the thickness whatever the mesh and domain size: the
   * repulsion range of 1/|u - u_i|^q against the shift alpha then does not
   * depend on the resolution.
   */
  class DeflationNorm
  {
  public:
    struct Parameters
    {
      Parameters();

      std::string type;
      bool        normalise;

      /**
       * Entries of subsection 'Deflation', in the subsection @p prm is in
       * (its owner, SolutionSearch, enters it).
       */
      /** Declare this component's entries, each bound to its member (ParameterTools::Section). */
      void
      add_parameters(ParameterTools::Section &section);
    };

    /** Assemble the norm's matrix on @p problem's current mesh. */
    DeflationNorm(const Parameters &parameters, const Problem &problem);

    /** (a, b) over the displacement blocks. */
    double
    inner(const BlockVector &a, const BlockVector &b) const;

    /** b = M a (displacement block; the pressure block is zero). */
    void
    riesz(const BlockVector &a, BlockVector &b) const;

    /** The norm's matrix (block (0, 0); empty for the Euclidean norm), unscaled. */
    const LA::MPI::BlockSparseMatrix &
    gram_matrix() const
    {
      return matrix;
    }

    /** A line for the log. */
    std::string
    description() const;

  private:
    Parameters                 parameters;
    double                     scale = 1; // 1 / (n_u or |Omega_0|) if normalised
    LA::MPI::BlockSparseMatrix matrix;    // block (0, 0) used; empty for the Euclidean norm
  };
} // namespace buckle
