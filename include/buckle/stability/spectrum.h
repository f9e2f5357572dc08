// SPDX-License-Identifier: LGPL-2.1-or-later
#pragma once

#include <buckle/stability/stability.h>

#include <deal.II/lac/sparse_matrix.h>

#include <petscmat.h>

#include <functional>
#include <vector>

namespace buckle
{
  /**
   * The spectral core of a stability analysis, on PETSc matrices of any
   * communicator (SPEC 4b): the index of a symmetric saddle-point matrix
   * [K -B^T; -B 0] from the inertia of its LDL^T (MUMPS) factorisation
   * (negative pivots minus pressure unknowns), and the softest eigenpairs
   * of K v = lambda M v on ker B by SLEPc's Krylov-Schur with
   * shift-and-invert. Stability (3D) and FourierStability (each Fourier
   * mode of the axisymmetric model) build the matrices; this computes.
   */
  namespace Spectrum
  {
    /** Throw if a PETSc or SLEPc call failed. */
    void
    check(PetscErrorCode error);

    /** What the analysis of one matrix pair found. */
    struct Result
    {
      int                 index           = -1;
      unsigned int        negative_pivots = 0;
      bool                all_pairs       = true; // all the index's eigenpairs computed
      std::vector<double> eigenvalues;            // ascending
      std::vector<double> residuals;              // relative
      // The eigenvectors: this rank's entries, in the matrices' row order.
      std::vector<std::vector<double>> vectors;
      unsigned int                     negative_eigenvalues = 0;
    };

    /** The number of negative pivots of an LDL^T (MUMPS) factorisation of @p A. */
    PetscInt
    negative_pivots(Mat A);

    /**
     * The index of @p A (with @p pressure_unknowns pressure unknowns) and the
     * eigenpairs of A v = lambda M v that @p parameters asks for: all the
     * unstable ones (while at most 'Unstable eigenpairs') and 'Eigenvalues'
     * more nearest 'Shift', or the 'Eigenvalues' lowest (Parameters::lowest).
     * No eigenpairs if 'Eigenvalues' is 0 and the index too; only then is
     * @p mass, which makes M (destroyed here), not called.
     */
    Result
    analyse(Mat                          A,
            const std::function<Mat()>  &mass,
            unsigned int                 pressure_unknowns,
            const Stability::Parameters &parameters);

    /**
     * A sequential PETSc copy of @p matrix (symmetric), its rows and columns
     * for which @p keep is false dropped (their entries zero).
     */
    Mat
    sequential_copy(const dealii::SparseMatrix<double> &matrix, const std::vector<bool> &keep);
  } // namespace Spectrum
} // namespace buckle
