// SPDX-License-Identifier: LGPL-2.1-or-later
// The geometric multigrid for the displacement block (DisplacementMultigrid)
// as the preconditioner of CG on the block A = J(0, 0) (MatrixFreeJacobian::
// vmult_displacement, equal to the assembled block), on the small
// disc (quarter: two mirror planes, one element layer) refined once and
// twice, at a small smooth displacement with the stress-free pressure p0: CG
// reaches 1e-8 within the bound with the column smoother (20 and 21
// iterations measured) and the count hardly grows under refinement; point
// Jacobi takes three times as many (60, 62: the thin sheet's elements are
// flat, and a point smoother leaves the strong couplings through the
// thickness to its iterations); with the smoother switched off (the coarse
// correction alone) CG fails or needs more than the bound. A sector
// of angle pi/3 (mirror planes not coordinate planes) is refused. Run on two
// ranks (the iteration counts depend on the partition, so only the bounds are
// printed).
#include "test_tools.h"

#include <buckle/core/material.h>
#include <buckle/solvers/displacement_multigrid.h>
#include <buckle/solvers/matrix_free_operator.h>

#include <deal.II/base/function.h>
#include <deal.II/base/logstream.h>
#include <deal.II/lac/solver_cg.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/numerics/vector_tools.h>

#include <cmath>
#include <cstdlib>
#include <iostream>

namespace
{
  using buckle::BlockVector;
  using dealii::Point;

  /** A small smooth displacement (gradients of about 0.01) and the stress-free pressure p0. */
  class State : public dealii::Function<3>
  {
  public:
    explicit State(const double p0)
      : dealii::Function<3>(4)
      , p0(p0)
    {}

    double
    value(const Point<3> &X, const unsigned int c) const override
    {
      const double r2 = X[0] * X[0] + X[1] * X[1];
      const double a  = 0.1;
      switch (c)
        {
          case 0:
            return a * 0.3 * std::sin(0.1 * X[0]) * std::cos(0.05 * X[1]) + 0.02 * X[0] * X[2];
          case 1:
            return a * 0.2 * std::sin(0.08 * X[1]) * (1 + 0.1 * X[2]);
          case 2:
            return a * (3.0 * std::exp(-r2 / 300.0) + 0.05 * X[2]);
          default:
            return p0;
        }
    }

  private:
    double p0;
  };

  /** A smooth right-hand side for the displacement block (constrained entries zero). */
  class Load : public dealii::Function<3>
  {
  public:
    Load()
      : dealii::Function<3>(4)
    {}

    double
    value(const Point<3> &X, const unsigned int c) const override
    {
      return c == 3 ? 0.0 : std::cos(0.1 * X[0] + 0.2 * c) * std::sin(0.07 * X[1] + 1.0) + 0.1 * c;
    }
  };

  /** The CG iterations on A with the multigrid (smoother on or off); 0 if not converged. */
  /** A = J(0, 0), matrix-free (equal to the assembled block to round-off). */
  struct DisplacementBlock
  {
    const buckle::MatrixFreeJacobian &jacobian;

    void
    vmult(buckle::LA::MPI::Vector &dst, const buckle::LA::MPI::Vector &src) const
    {
      jacobian.vmult_displacement(dst, src);
    }
  };

  /** The iterations CG may take. */
  constexpr unsigned int max_iterations = 100;

  using Relaxation = buckle::DisplacementMultigrid::Relaxation;

  unsigned int
  cg_iterations(const unsigned int refinements,
                const unsigned int smoother_degree,
                const Relaxation   relaxation)
  {
    buckle_test::SmallDiscProblem disc;
    buckle::Problem              &problem = *disc.problem;
    problem.use_monolithic_matrix         = false;
    problem.make_mesh(refinements);
    problem.setup_system();
    const buckle::MooneyRivlin material(disc.input.config.material);

    BlockVector state = problem.make_vector();
    dealii::VectorTools::interpolate(problem.mapping,
                                     problem.dof_handler,
                                     State(material.reference_pressure()),
                                     state);
    problem.constraints.distribute(state);
    const BlockVector ghosted = problem.make_ghosted(state);

    buckle::MatrixFreeJacobian jacobian(problem, material);
    jacobian.reinit();
    jacobian.set_state(ghosted);
    buckle::DisplacementMultigrid::Parameters parameters;
    parameters.smoother_degree = smoother_degree;
    parameters.relaxation      = relaxation;
    buckle::DisplacementMultigrid multigrid(problem, material, jacobian, parameters);
    multigrid.reinit();
    multigrid.set_state(ghosted);

    BlockVector rhs = problem.make_vector();
    dealii::VectorTools::interpolate(problem.mapping, problem.dof_handler, Load(), rhs);
    problem.constraints.set_zero(rhs);
    BlockVector           x = problem.make_vector();
    dealii::SolverControl control(max_iterations, 1e-8 * rhs.block(0).l2_norm(), false, false);
    dealii::SolverCG<buckle::LA::MPI::Vector> cg(control);
    try
      {
        cg.solve(DisplacementBlock{jacobian}, x.block(0), rhs.block(0), multigrid);
      }
    catch (const dealii::SolverControl::NoConvergence &)
      {
        return 0;
      }
    if (getenv("BUCKLE_TEST_VERBOSE"))
      std::cerr << "refinement " << refinements << " degree " << smoother_degree << " "
                << (relaxation == Relaxation::column_jacobi ? "column" : "point") << ": "
                << control.last_step() << " CG iterations" << std::endl;
    return control.last_step();
  }

  std::string
  yes_no(const bool b)
  {
    return b ? "yes" : "NO";
  }

  /** Whether setting up the multigrid on a sector of angle pi/3 throws. */
  bool
  sector_refused()
  {
    buckle_test::SmallDiscProblem disc(
      "subsection Disc\n  set Domain = sector\n  set Symmetry order = 3\nend\n");
    buckle::Problem           &problem = *disc.problem;
    const buckle::MooneyRivlin material(disc.input.config.material);
    buckle::MatrixFreeJacobian jacobian(problem, material);
    jacobian.reinit();
    buckle::DisplacementMultigrid multigrid(problem, material, jacobian, {});
    try
      {
        multigrid.reinit();
      }
    catch (const dealii::ExceptionBase &e)
      {
        return std::string(e.what()).find("coordinate-aligned mirror planes") != std::string::npos;
      }
    return false;
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  std::ostream                            &out    = buckle_test::output();
  const unsigned int                       bound  = 30;
  const unsigned int                       once   = cg_iterations(1, 4, Relaxation::column_jacobi);
  const unsigned int                       twice  = cg_iterations(2, 4, Relaxation::column_jacobi);
  const unsigned int                       off    = cg_iterations(1, 0, Relaxation::column_jacobi);
  const unsigned int                       point1 = cg_iterations(1, 4, Relaxation::point_jacobi);
  const unsigned int                       point2 = cg_iterations(2, 4, Relaxation::point_jacobi);
  out << "refinement 1: CG + multigrid (column smoother) at most " << bound
      << " iterations: " << yes_no(once > 0 && once <= bound) << std::endl;
  out << "refinement 2: CG + multigrid (column smoother) at most " << bound
      << " iterations: " << yes_no(twice > 0 && twice <= bound) << std::endl;
  out << "refinement 2 at most 1.15 x refinement 1: " << yes_no(twice <= 1.15 * once) << std::endl;
  out << "refinement 1 without smoothing not within " << bound << ": "
      << yes_no(off == 0 || off > bound) << std::endl;
  out << "point Jacobi converges within " << 80 << " at refinements 1, 2: "
      << yes_no(point1 > 0 && point1 <= 80 && point2 > 0 && point2 <= 80) << std::endl;
  out << "the column smoother takes at most half point Jacobi's iterations: "
      << yes_no(2 * once <= point1 && 2 * twice <= point2) << std::endl;
  out << "sector pi/3 refused: " << yes_no(sector_refused()) << std::endl;
}
