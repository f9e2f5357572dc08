#include <buckle/linear_solver.h>
#include <buckle/parameters.h>

#include <deal.II/base/utilities.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/lac/solver_cg.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/solver_gmres.h>
#include <deal.II/lac/trilinos_vector.h>

#include <Amesos.h>
#include <Amesos_BaseSolver.h>
#include <Epetra_LinearProblem.h>
#include <Epetra_MultiVector.h>
#include <Teuchos_ParameterList.hpp>

#include <map>

namespace buckle
{
  using namespace dealii;

  void
  LinearSolver::Parameters::declare_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Linear solver");
    prm.declare_entry("Type",
                      "direct",
                      Patterns::Selection("direct|iterative"),
                      "'direct': sparse LU of the whole Jacobian (robust, memory grows "
                      "fast); 'iterative': FGMRES with a block preconditioner (AMG with "
                      "rigid-body modes on the displacement block, pressure mass matrix "
                      "for the Schur complement).");
    prm.declare_entry("Direct solver",
                      "Amesos_Mumps",
                      Patterns::Selection("Amesos_Mumps|Amesos_Klu|Amesos_Lapack"),
                      "Trilinos Amesos package used by the direct solver.");
    prm.declare_entry("MUMPS ordering",
                      "metis",
                      Patterns::Selection("auto|metis|scotch|amd|pord"),
                      "Fill-reducing ordering of MUMPS (its ICNTL(7)); the other Amesos "
                      "solvers ignore it.");
    prm.declare_entry("Direct solver on coarse meshes",
                      "true",
                      Patterns::Bool(),
                      "With nested iteration, follow the load path on the coarse mesh "
                      "with the direct solver whatever 'Type' says (the flat, thin sheet "
                      "is too ill-conditioned for the iterative solver there); 'Type' "
                      "applies on the finer meshes.");
    prm.declare_entry("Relative tolerance",
                      "1e-3",
                      Patterns::Double(0.0, 1.0),
                      "Iterative solver: stop when the residual has dropped by this factor "
                      "(an inexact Newton step; Newton's own tolerance decides convergence).");
    prm.declare_entry("Maximum iterations",
                      "1000",
                      Patterns::Integer(1),
                      "Iterative solver: iteration limit per Newton step.");
    prm.declare_entry("Krylov restart",
                      "200",
                      Patterns::Integer(1),
                      "Iterative solver: FGMRES restart length.");
    prm.declare_entry("AMG smoother sweeps",
                      "2",
                      Patterns::Integer(1),
                      "Iterative solver: smoother sweeps per AMG level.");
    prm.declare_entry("AMG aggregation threshold",
                      "1e-4",
                      Patterns::Double(0.0, 1.0),
                      "Iterative solver: ML aggregation threshold.");
    prm.leave_subsection();
  }

  void
  LinearSolver::Parameters::parse_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Linear solver");
    type                  = prm.get("Type");
    direct_solver         = prm.get("Direct solver");
    mumps_ordering        = prm.get("MUMPS ordering");
    relative_tolerance    = prm.get_double("Relative tolerance");
    max_iterations        = prm.get_integer("Maximum iterations");
    krylov_restart        = prm.get_integer("Krylov restart");
    smoother_sweeps       = prm.get_integer("AMG smoother sweeps");
    aggregation_threshold = prm.get_double("AMG aggregation threshold");
    direct_on_coarse_meshes = prm.get_bool("Direct solver on coarse meshes");
    prm.leave_subsection();
  }

  LinearSolver::LinearSolver(const Parameters &parameters,
                             Problem &         problem,
                             const double      shear_modulus)
    : parameters(parameters)
    , problem(problem)
    , shear_modulus(shear_modulus)
  {}

  LinearSolver::~LinearSolver() = default;

  void
  LinearSolver::reset()
  {
    direct.reset();
    direct_problem.reset();
    amg.reset();
    mass_jacobi.reset();
    rigid_body_modes.reset();
  }

  void
  LinearSolver::build_rigid_body_modes()
  {
    // Translations and rotations of every locally owned displacement DoF, in
    // the row order of the displacement block.
    const auto &matrix  = problem.block_jacobian.block(0, 0).trilinos_matrix();
    rigid_body_modes        = std::make_unique<Epetra_MultiVector>(matrix.RowMap(), 6);

    std::map<types::global_dof_index, Point<3>> support;
    DoFTools::map_dofs_to_support_points(problem.mapping, problem.dof_handler, support);
    for (unsigned int d = 0; d < 3; ++d)
      {
        ComponentMask mask(4, false);
        mask.set(d, true);
        const IndexSet dofs = DoFTools::extract_dofs(problem.dof_handler, mask);
        for (const auto i : dofs)
          {
            const int local = matrix.RowMap().LID(static_cast<int>(i));
            Assert(local >= 0, ExcInternalError());
            const Point<3> &X = support.at(i);
            (*rigid_body_modes)[d][local] = 1.0;
            // rotations about x, y, z: omega x X
            const double rot[3][3] = {{0, -X[2], X[1]}, {X[2], 0, -X[0]}, {-X[1], X[0], 0}};
            for (unsigned int r = 0; r < 3; ++r)
              (*rigid_body_modes)[3 + r][local] = rot[r][d];
          }
      }
  }

  void
  LinearSolver::prepare()
  {
    if (parameters.is_direct())
      {
        if (!direct)
          {
            auto &matrix = const_cast<Epetra_CrsMatrix &>(
              problem.monolithic_jacobian.trilinos_matrix());
            direct_problem = std::make_unique<Epetra_LinearProblem>();
            direct_problem->SetOperator(&matrix);
            Amesos factory;
            direct.reset(factory.Create(parameters.direct_solver, *direct_problem));
            AssertThrow(direct, ExcMessage(parameters.direct_solver + " is not available"));
            Teuchos::ParameterList list;
            const std::map<std::string, int> ordering = {
              {"auto", 7}, {"metis", 5}, {"scotch", 3}, {"amd", 0}, {"pord", 4}};
            list.sublist("mumps").set("ICNTL(7)", ordering.at(parameters.mumps_ordering));
            direct->SetParameters(list);
            AssertThrow(direct->SymbolicFactorization() == 0,
                        ExcMessage("symbolic factorisation failed"));
          }
        // A singular or non-finite Jacobian is a failure of the iteration
        // (status 1), not of the program.
        if (direct->NumericFactorization() != 0)
          throw ConvergenceFailure("the direct solver's numeric factorisation failed "
                                   "(singular or non-finite Jacobian?)");
        return;
      }

    if (!rigid_body_modes)
      build_rigid_body_modes();

    LA::PreconditionAMG::AdditionalData data;
    data.elliptic              = true;
    data.higher_order_elements = true;
    data.smoother_sweeps       = parameters.smoother_sweeps;
    data.aggregation_threshold = parameters.aggregation_threshold;
    Teuchos::ParameterList              list;
    std::unique_ptr<Epetra_MultiVector> unused_modes;
    data.set_parameters(list, unused_modes, problem.block_jacobian.block(0, 0));
    list.set("PDE equations", 3);
    list.set("null space: type", "pre-computed");
    list.set("null space: dimension", rigid_body_modes->NumVectors());
    list.set("null space: vectors", rigid_body_modes->Values());
    amg = std::make_unique<LA::PreconditionAMG>();
    amg->initialize(problem.block_jacobian.block(0, 0), list);

    if (!mass_jacobi)
      {
        mass_jacobi = std::make_unique<LA::PreconditionJacobi>();
        mass_jacobi->initialize(problem.pressure_mass.block(1, 1));
      }
  }

  namespace
  {
    /**
     * Upper block-triangular preconditioner [[A, B^T], [0, S]]^{-1} with
     * A^{-1} ~ one AMG cycle and S^{-1} ~ -mu M_p^{-1} (inner CG on M_p).
     */
    class BlockPreconditioner
    {
    public:
      BlockPreconditioner(const LA::BlockSparseMatrix &  jacobian,
                          const LA::SparseMatrix &        mass,
                          const LA::PreconditionAMG &     amg,
                          const LA::PreconditionJacobi &  mass_jacobi,
                          const double                    shear_modulus)
        : jacobian(jacobian)
        , mass(mass)
        , amg(amg)
        , mass_jacobi(mass_jacobi)
        , shear_modulus(shear_modulus)
      {}

      void
      vmult(BlockVector &dst, const BlockVector &src) const
      {
        // pressure: S y_p = r_p with S ~ -M_p / mu
        {
          SolverControl              control(200, 1e-3 * src.block(1).l2_norm());
          SolverCG<LA::MPI::Vector>  cg(control);
          dst.block(1) = 0;
          try
            {
              cg.solve(mass, dst.block(1), src.block(1), mass_jacobi);
            }
          catch (const SolverControl::NoConvergence &)
            {}
          dst.block(1) *= -shear_modulus;
        }
        // displacement: A y_u = r_u - B^T y_p
        {
          LA::MPI::Vector rhs(src.block(0));
          LA::MPI::Vector tmp(src.block(0));
          jacobian.block(0, 1).vmult(tmp, dst.block(1));
          rhs -= tmp;
          amg.vmult(dst.block(0), rhs);
        }
      }

    private:
      const LA::BlockSparseMatrix & jacobian;
      const LA::SparseMatrix &      mass;
      const LA::PreconditionAMG &   amg;
      const LA::PreconditionJacobi &mass_jacobi;
      const double                  shear_modulus;
    };
  } // namespace

  unsigned int
  LinearSolver::solve(const BlockVector &b, BlockVector &x)
  {
    if (parameters.is_direct())
      {
        LA::MPI::Vector rhs(problem.owned_dofs, problem.comm);
        LA::MPI::Vector solution(problem.owned_dofs, problem.comm);
        for (const auto i : problem.owned_dofs)
          rhs[i] = b(i);
        rhs.compress(VectorOperation::insert);
        direct_problem->SetLHS(&solution.trilinos_vector());
        direct_problem->SetRHS(const_cast<Epetra_FEVector *>(&rhs.trilinos_vector()));
        if (direct->Solve() != 0)
          throw ConvergenceFailure("the direct solve failed");
        for (const auto i : problem.owned_dofs)
          x(i) = solution[i];
        x.compress(VectorOperation::insert);
        problem.constraints.distribute(x);
        return 1;
      }

    const double  target = parameters.relative_tolerance * b.l2_norm();
    SolverControl control(parameters.max_iterations, target);
    SolverFGMRES<BlockVector> solver(
      control, SolverFGMRES<BlockVector>::AdditionalData(parameters.krylov_restart));
    const BlockPreconditioner preconditioner(problem.block_jacobian,
                                             problem.pressure_mass.block(1, 1),
                                             *amg,
                                             *mass_jacobi,
                                             shear_modulus);
    x = 0;
    try
      {
        solver.solve(problem.block_jacobian, x, b, preconditioner);
      }
    catch (const SolverControl::NoConvergence &)
      {
        // Newton's line search judges the inexact direction.
      }
    problem.constraints.distribute(x);
    return control.last_step();
  }
} // namespace buckle
