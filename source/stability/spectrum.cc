// SPDX-License-Identifier: LGPL-2.1-or-later
#include <buckle/stability/spectrum.h>

#include <deal.II/lac/exceptions.h>

#include <petscksp.h>

#include <slepceps.h>

#include <algorithm>
#include <numeric>

namespace buckle
{
  using namespace dealii;

  namespace Spectrum
  {
    void
    check(const PetscErrorCode error)
    {
      AssertThrow(error == 0, ExcPETScError(error));
    }

    PetscInt
    negative_pivots(const Mat A)
    {
      Mat F;
      check(MatGetFactor(A, MATSOLVERMUMPS, MAT_FACTOR_CHOLESKY, &F));
      // The inertia on every rank, without ScaLAPACK on the root node.
      check(MatMumpsSetIcntl(F, 13, 1));
      check(MatMumpsSetIcntl(F, 7, 5)); // METIS ordering
      MatFactorInfo info;
      check(MatFactorInfoInitialize(&info));
      check(MatCholeskyFactorSymbolic(F, A, nullptr, &info));
      check(MatCholeskyFactorNumeric(F, A, &info));
      // The negative pivots only: asking for the zero ones would need MUMPS's
      // null pivot detection (ICNTL(24)), which changes the factorisation.
      PetscInt negative = 0;
      check(MatGetInertia(F, &negative, nullptr, nullptr));
      check(MatDestroy(&F));
      return negative;
    }

    namespace
    {
      /** Eigenpairs of A v = lambda M v, in SLEPc's order. */
      struct Eigenpairs
      {
        std::vector<double>              values, errors;
        std::vector<std::vector<double>> vectors;
      };

      /**
       * An eigensolver for the @p wanted eigenpairs nearest to @p target (real
       * part): Krylov-Schur with shift-and-invert, the shifted matrix
       * factorised by MUMPS (LDL^T).
       */
      EPS
      make_solver(const Mat          A,
                  const Mat          M,
                  const double       target,
                  const unsigned int wanted,
                  const double       tolerance)
      {
        MPI_Comm comm;
        check(PetscObjectGetComm(reinterpret_cast<PetscObject>(A), &comm));
        EPS eps;
        check(EPSCreate(comm, &eps));
        check(EPSSetOperators(eps, A, M));
        check(EPSSetProblemType(eps, EPS_GHEP));
        check(EPSSetType(eps, EPSKRYLOVSCHUR));
        check(EPSSetTarget(eps, target));
        check(EPSSetWhichEigenpairs(eps, EPS_TARGET_REAL));
        check(EPSSetDimensions(eps, wanted, PETSC_DEFAULT, PETSC_DEFAULT));
        check(EPSSetTolerances(eps, tolerance, 500));
        ST st;
        check(EPSGetST(eps, &st));
        check(STSetType(st, STSINVERT));
        KSP ksp;
        check(STGetKSP(st, &ksp));
        check(KSPSetType(ksp, KSPPREONLY));
        PC pc;
        check(KSPGetPC(ksp, &pc));
        check(PCSetType(pc, PCCHOLESKY));
        check(PCFactorSetMatSolverType(pc, MATSOLVERMUMPS));
        // METIS ordering for the shifted matrix's factorisation too, and its
        // inertia available (factor_inertia()).
        check(PetscOptionsSetValue(nullptr, "-st_mat_mumps_icntl_7", "5"));
        check(PetscOptionsSetValue(nullptr, "-st_mat_mumps_icntl_13", "1"));
        return eps;
      }

      /** Set @p eps up: the negative pivots of its factorisation of A - target M. */
      PetscInt
      factor_inertia(const EPS eps)
      {
        check(EPSSetUp(eps));
        ST st;
        check(EPSGetST(eps, &st));
        KSP ksp;
        check(STGetKSP(st, &ksp));
        PC pc;
        check(KSPGetPC(ksp, &pc));
        Mat F;
        check(PCFactorGetMatrix(pc, &F));
        PetscInt negative = 0;
        check(MatGetInertia(F, &negative, nullptr, nullptr));
        return negative;
      }

      /** Solve with @p eps (then destroyed) for @p wanted pairs of A (its vectors' layout). */
      Eigenpairs
      solve(EPS eps, const Mat A, const unsigned int wanted)
      {
        check(EPSSolve(eps));
        PetscInt n_converged;
        check(EPSGetConverged(eps, &n_converged));
        Vec v;
        check(MatCreateVecs(A, &v, nullptr));
        PetscInt n_local;
        check(VecGetLocalSize(v, &n_local));
        Eigenpairs pairs;
        for (PetscInt i = 0; i < std::min<PetscInt>(n_converged, wanted); ++i)
          {
            PetscScalar lambda, lambda_i;
            check(EPSGetEigenpair(eps, i, &lambda, &lambda_i, v, nullptr));
            PetscReal error;
            check(EPSComputeError(eps, i, EPS_ERROR_RELATIVE, &error));
            const PetscScalar *values;
            check(VecGetArrayRead(v, &values));
            pairs.vectors.emplace_back(values, values + n_local);
            check(VecRestoreArrayRead(v, &values));
            pairs.values.push_back(lambda);
            pairs.errors.push_back(error);
          }
        check(VecDestroy(&v));
        check(EPSDestroy(&eps));
        return pairs;
      }

      /** The @p wanted eigenpairs nearest to @p target, by make_solver(). */
      Eigenpairs
      eigenpairs(const Mat          A,
                 const Mat          M,
                 const double       target,
                 const unsigned int wanted,
                 const double       tolerance)
      {
        return solve(make_solver(A, M, target, wanted, tolerance), A, wanted);
      }
    } // namespace

    Result
    analyse(const Mat                    A,
            const std::function<Mat()>  &mass,
            const unsigned int           pressure_unknowns,
            const Stability::Parameters &parameters)
    {
      Result result;
      // With eigenpairs nearest 0 wanted anyway, the inertia comes from the
      // eigensolver's own factorisation of A (one factorisation, not two).
      const bool shared =
        parameters.n_eigenvalues > 0 && parameters.shift == 0 && !parameters.lowest;
      Mat M = shared ? mass() : nullptr;
      EPS eps =
        shared ? make_solver(A, M, 0, parameters.n_eigenvalues, parameters.tolerance) : nullptr;
      result.negative_pivots = shared ? factor_inertia(eps) : negative_pivots(A);
      result.index           = static_cast<int>(result.negative_pivots) - int(pressure_unknowns);

      const unsigned int unstable = std::max(0, result.index);
      result.all_pairs            = !parameters.lowest && unstable <= parameters.max_unstable_pairs;
      const unsigned int wanted   = (result.all_pairs ? unstable : 0) + parameters.n_eigenvalues;
      if (wanted == 0)
        return result;
      if (!shared)
        M = mass();

      Eigenpairs pairs;
      if (shared)
        {
          check(EPSSetDimensions(eps, wanted, PETSC_DEFAULT, PETSC_DEFAULT));
          pairs = solve(eps, A, wanted);
        }
      else if (!(parameters.lowest && unstable > 0))
        pairs = eigenpairs(A, M, parameters.shift, wanted, parameters.tolerance);
      unsigned int negative = 0;
      double       lowest   = 0;
      for (const auto &pair : pairs.values)
        {
          negative += pair < 0;
          lowest = std::min(lowest, pair);
        }
      if ((result.all_pairs || parameters.lowest) && negative < unstable)
        {
          // Not all unstable directions are among the eigenvalues nearest to
          // the shift: target below the lowest eigenvalue instead (the
          // inertia of A - sigma M counts the eigenvalues below sigma).
          double sigma = 2 * std::min(lowest, parameters.lowest ? -1e-4 : -1e-12);
          for (unsigned int k = 0; k < 30; ++k, sigma *= 2)
            {
              Mat shifted;
              check(MatDuplicate(A, MAT_COPY_VALUES, &shifted));
              check(MatAXPY(shifted, -sigma, M, SUBSET_NONZERO_PATTERN));
              const PetscInt below = negative_pivots(shifted) - PetscInt(pressure_unknowns);
              check(MatDestroy(&shifted));
              if (below <= 0)
                break;
            }
          pairs = eigenpairs(A, M, sigma, wanted, parameters.tolerance);
        }
      std::vector<unsigned int> order(pairs.values.size());
      std::iota(order.begin(), order.end(), 0);
      std::sort(order.begin(), order.end(), [&](const auto a, const auto b) {
        return pairs.values[a] < pairs.values[b];
      });
      for (const auto i : order)
        {
          result.eigenvalues.push_back(pairs.values[i]);
          result.residuals.push_back(pairs.errors[i]);
          result.vectors.push_back(std::move(pairs.vectors[i]));
          result.negative_eigenvalues += pairs.values[i] < 0;
        }
      check(MatDestroy(&M));
      return result;
    }

    Mat
    sequential_copy(const SparseMatrix<double> &matrix, const std::vector<bool> &keep)
    {
      const PetscInt        n    = matrix.m();
      const auto            kept = [&](const auto i) { return keep.empty() || keep[i]; };
      std::vector<PetscInt> row_lengths(n);
      for (PetscInt i = 0; i < n; ++i)
        row_lengths[i] = matrix.get_row_length(i);
      Mat A;
      check(MatCreateSeqAIJ(PETSC_COMM_SELF, n, n, 0, row_lengths.data(), &A));
      std::vector<PetscInt>    columns;
      std::vector<PetscScalar> values;
      for (PetscInt i = 0; i < n; ++i)
        {
          if (!kept(i))
            continue;
          columns.clear();
          values.clear();
          for (auto it = matrix.begin(i); it != matrix.end(i); ++it)
            if (kept(it->column()))
              {
                columns.push_back(it->column());
                values.push_back(it->value());
              }
          check(
            MatSetValues(A, 1, &i, columns.size(), columns.data(), values.data(), INSERT_VALUES));
        }
      check(MatAssemblyBegin(A, MAT_FINAL_ASSEMBLY));
      check(MatAssemblyEnd(A, MAT_FINAL_ASSEMBLY));
      check(MatSetOption(A, MAT_SYMMETRIC, PETSC_TRUE));
      return A;
    }
  } // namespace Spectrum
} // namespace buckle
