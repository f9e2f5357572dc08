// SPDX-License-Identifier: LGPL-2.1-or-later
#include <buckle/core/parameter_tools.h>
#include <buckle/fe/deflation_norm.h>
#include <buckle/level/level.h>
#include <buckle/solvers/petsc_matrix_copy.h>
#include <buckle/stability/spectrum.h>
#include <buckle/stability/stability.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/timer.h>
#include <deal.II/lac/exceptions.h>

#include <petscmat.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <numeric>

namespace buckle
{
  using namespace dealii;

  /** The defaults: those the entries declare. */
  Stability::Parameters::Parameters()
  {
    ParameterTools::take_defaults(*this);
  }

  void
  Stability::Parameters::add_parameters(ParameterHandler &prm)
  {
    ParameterTools::Section section(prm, "Stability");
    section.add("Enabled",
                enabled,
                "true",
                Patterns::Bool(),
                "Analyse every solution: its index (the number of unstable directions, "
                "exact, from the inertia of an LDL^T factorisation of the Jacobian) and "
                "its softest eigenpairs; both go into solutions.csv and summary.json.");
    section.add("Eigenvalues",
                n_eigenvalues,
                "1",
                Patterns::Integer(0, 200),
                "How many eigenvalues of K v = lambda M v on the incompressible space "
                "(M the displacement mass on the reference domain) to compute beyond "
                "the index: the index's negative ones and this many more nearest to "
                "'Shift'. 0: the index only.");
    section.add("Unstable eigenpairs",
                max_unstable_pairs,
                "16",
                Patterns::Integer(0),
                "All the unstable eigenpairs (the index's) are computed while the index "
                "is at most this; above it only the 'Eigenvalues' nearest 'Shift' (the "
                "index stays exact; solutions.csv's smallest_eigenvalue is then the "
                "lowest of those, and branches.csv's is nan). Deeply unstable states, "
                "such as a flat sheet far beyond its buckling load, have dozens of "
                "unstable pairs, each costly to converge.");
    section.add("Shift",
                shift,
                "0",
                Patterns::Double(),
                "The shift-and-invert target: the eigenvalues nearest to it are "
                "computed (0: the softest, stable or not).");
    section.add("Tolerance",
                tolerance,
                "1e-8",
                Patterns::Double(0.0, 1.0),
                "Relative residual to which the eigenpairs are converged.");
    section.add("Write modes",
                write_modes,
                "false",
                Patterns::Bool(),
                "Write the computed eigenvectors of every solution as VTU "
                "(mode-SSSS-K, S the solution, K the mode by ascending eigenvalue).");
  }


  double
  Stability::Result::smallest() const
  {
    return eigenvalues.empty() ? std::numeric_limits<double>::quiet_NaN() : eigenvalues.front();
  }

  bool
  Stability::Result::consistent() const
  {
    return index >= 0 && negative_eigenvalues == static_cast<unsigned int>(index);
  }

  Stability::Stability(const Parameters &parameters, const ConditionalOStream &log)
    : parameters(parameters)
    , log(log)
  {}


  Stability::Result
  Stability::analyse(Level &level, const BlockVector &x) const
  {
    Result result;
    if (!parameters.enabled)
      return result;
    Timer          timer;
    const Problem &problem = level.problem;
    level.system.assemble_jacobian_matrix(x);
    const ContiguousNumbering numbering(problem);
    const std::size_t         entries = problem.use_monolithic_matrix ?
                                          problem.monolithic_jacobian.n_nonzero_elements() :
                                          problem.block_jacobian.n_nonzero_elements();
    PetscMatrixCopy           jacobian;
    jacobian.build(numbering,
                   entries / Utilities::MPI::n_mpi_processes(problem.comm),
                   [&](const auto &f) { for_each_jacobian_entry(problem, numbering, f); });
    Mat A = jacobian.release();

    result.computed          = true;
    result.pressure_unknowns = problem.dofs_per_block[Problem::p_block];
    // The displacement mass, zero on the constrained DoFs (their eigenvalues
    // are then infinite and never computed).
    const auto mass = [&]() {
      DeflationNorm::Parameters l2;
      l2.type      = "L2";
      l2.normalise = false;
      const DeflationNorm norm(l2, problem);
      const auto         &m = norm.gram_matrix().block(0, 0);
      PetscMatrixCopy     copy;
      copy.build(numbering,
                 m.n_nonzero_elements() / Utilities::MPI::n_mpi_processes(problem.comm),
                 [&](const auto &f) {
                   const types::global_dof_index none[2] = {0, 0};
                   IndexSet                      rows    = problem.owned_partitioning[0];
                   IndexSet                      constrained(rows.size());
                   for (const auto r : rows)
                     if (problem.constraints.is_constrained(r))
                       constrained.add_index(r);
                   rows.subtract_set(constrained);
                   for_each_in_rows(
                     m,
                     rows,
                     none,
                     numbering,
                     [&](const types::global_dof_index c) {
                       return !problem.constraints.is_constrained(c);
                     },
                     f);
                 });
      return copy.release();
    };
    const Spectrum::Result spectrum =
      Spectrum::analyse(A, mass, result.pressure_unknowns, parameters);
    check_petsc(MatDestroy(&A));
    result.negative_pivots      = spectrum.negative_pivots;
    result.index                = spectrum.index;
    result.eigenvalues          = spectrum.eigenvalues;
    result.residuals            = spectrum.residuals;
    result.negative_eigenvalues = spectrum.negative_eigenvalues;
    const bool all_pairs        = spectrum.all_pairs;
    for (const auto &values : spectrum.vectors)
      {
        BlockVector  mode = problem.make_vector();
        unsigned int k    = 0;
        for (const auto j : problem.owned_dofs)
          mode(j) = values[k++];
        mode.compress(VectorOperation::insert);
        // The eigenvector lives on the unconstrained DoFs (zero on the
        // others); the constraints give the rest, as a sector's mirror face
        // needs (u . n = 0 ties u_x to u_y there).
        problem.constraints.distribute(mode);
        result.modes.push_back(std::move(mode));
      }

    log << "    stability: index " << result.index << " (" << result.negative_pivots
        << " negative pivots - " << result.pressure_unknowns << " pressure unknowns";
    if (result.zero_pivots > 0)
      log << ", " << result.zero_pivots << " zero pivots: singular";
    log << ")";
    if (!result.eigenvalues.empty())
      {
        log << ", eigenvalues";
        for (const double lambda : result.eigenvalues)
          log << ' ' << std::setprecision(4) << lambda;
        const double worst = *std::max_element(result.residuals.begin(), result.residuals.end());
        log << " (residuals <= " << std::setprecision(2) << worst << ")";
        if (parameters.lowest)
          log << " (the " << parameters.n_eigenvalues << " lowest)";
        else if (!all_pairs)
          log << " (the " << parameters.n_eigenvalues << " nearest " << parameters.shift << ")";
        else if (!result.consistent())
          log << "; WARNING: " << result.negative_eigenvalues
              << " negative eigenvalues computed against the index " << result.index;
      }
    log << ", " << std::setprecision(3) << timer.wall_time() << " s" << std::endl;
    return result;
  }
} // namespace buckle
