// SPDX-License-Identifier: LGPL-2.1-or-later
// The matrix-free Jacobian (MatrixFreeJacobian) against the assembled block
// Jacobian (Assembler::assemble_internal) on the small disc's coarse mesh, at
// a state with moderate gradients and a varying pressure, without and with a
// prestretch (lambda_p = 1.3): J x, A x_u (the displacement block) and
// B^T x_p for pseudo-random x, once with the constrained entries of x zero
// and once with them left in (the constrained rows are the assembled
// diagonal times the entry), both tangent storages. Each relative difference
// max ||J x - J_mf x|| / ||J x|| must be below 1e-12. Run on two ranks, where
// the operator's own DoF numbering differs from the problem's.
#include "test_tools.h"

#include <buckle/core/material.h>
#include <buckle/fe/assembler.h>
#include <buckle/solvers/matrix_free_operator.h>

#include <deal.II/base/function.h>
#include <deal.II/numerics/vector_tools.h>

#include <cmath>
#include <cstdint>

namespace
{
  using buckle::BlockVector;
  using buckle::MatrixFreeJacobian;
  using dealii::Point;

  /** A smooth displacement with gradients of about 0.1-0.3, and a pressure about p0. */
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
      switch (c)
        {
          case 0:
            return 0.8 * std::sin(0.15 * X[0] + 0.1 * X[1]) + 0.05 * X[0] * X[2];
          case 1:
            return 0.6 * std::cos(0.12 * X[1] - 0.07 * X[0]) * (1 + 0.1 * X[2]);
          case 2:
            return 2.0 * std::cos(0.09 * X[0]) * std::cos(0.11 * X[1]) + 0.1 * X[2];
          default:
            return p0 * (1 + 0.2 * std::sin(0.1 * X[0] - 0.13 * X[1] + X[2]));
        }
    }

  private:
    double p0;
  };

  /** A pseudo-random number in (-1, 1) of a global index (the same on any number of ranks). */
  double
  noise(const dealii::types::global_dof_index i, const unsigned int seed)
  {
    std::uint64_t h = i * 0x9E3779B97F4A7C15ull + seed * 0xBF58476D1CE4E5B9ull;
    h ^= h >> 31;
    h *= 0x94D049BB133111EBull;
    h ^= h >> 29;
    return double(h % 2000001) / 1000000.0 - 1.0;
  }

  /** An owned vector of the problem with noise entries; constrained ones zero if asked. */
  BlockVector
  random_vector(const buckle::Problem &problem,
                const unsigned int     seed,
                const bool             zero_constrained)
  {
    BlockVector x = problem.make_vector();
    for (unsigned int b = 0; b < 2; ++b)
      {
        const dealii::types::global_dof_index offset = b == 0 ? 0 : problem.dofs_per_block[0];
        for (const auto j : problem.owned_partitioning[b])
          x.block(b)(j) = noise(offset + j, seed);
        x.block(b).compress(dealii::VectorOperation::insert);
      }
    if (zero_constrained)
      problem.constraints.set_zero(x);
    return x;
  }

  template <typename VectorType>
  double
  relative_difference(const VectorType &reference, VectorType difference)
  {
    difference -= reference;
    return difference.l2_norm() / reference.l2_norm();
  }

  /** The largest relative differences of J x, A x_u and B^T x_p over a few vectors. */
  struct Differences
  {
    double full = 0, displacement = 0, coupling = 0;
  };

  Differences
  compare(const buckle::Problem &problem, const MatrixFreeJacobian &jacobian, const bool zero)
  {
    const auto &J = problem.block_jacobian;
    Differences d;
    for (unsigned int seed = 1; seed <= 3; ++seed)
      {
        const BlockVector x = random_vector(problem, seed, zero);
        BlockVector       y = problem.make_vector(), y_mf = problem.make_vector();
        J.vmult(y, x);
        jacobian.vmult(y_mf, x);
        d.full = std::max(d.full, relative_difference(y, y_mf));

        J.block(0, 0).vmult(y.block(0), x.block(0));
        jacobian.vmult_displacement(y_mf.block(0), x.block(0));
        d.displacement = std::max(d.displacement, relative_difference(y.block(0), y_mf.block(0)));

        J.block(0, 1).vmult(y.block(0), x.block(1));
        jacobian.vmult_pressure_coupling(y_mf.block(0), x.block(1));
        d.coupling = std::max(d.coupling, relative_difference(y.block(0), y_mf.block(0)));
      }
    return d;
  }

  std::string
  yes_no(const double difference)
  {
    return difference < 1e-12 ? "yes" : "NO";
  }

  void
  check(std::ostream &out, const std::string &what, const std::string &extra)
  {
    buckle_test::SmallDiscProblem disc(extra);
    buckle::Problem              &problem = *disc.problem;
    problem.use_block_matrix              = true;
    problem.setup_matrices();
    const buckle::MooneyRivlin material(disc.input.config.material);

    BlockVector state = problem.make_vector();
    dealii::VectorTools::interpolate(problem.mapping,
                                     problem.dof_handler,
                                     State(material.reference_pressure()),
                                     state);
    problem.constraints.distribute(state);
    const BlockVector ghosted  = problem.make_ghosted(state);
    BlockVector       residual = problem.make_vector();
    buckle::Assembler(problem, material)
      .assemble_internal(ghosted, &problem.block_jacobian, residual);

    out << what << ": " << problem.n_dofs() << " DoFs (" << problem.dofs_per_block[0] << " u, "
        << problem.dofs_per_block[1] << " p)" << std::endl;
    MatrixFreeJacobian jacobian(problem, material);
    jacobian.reinit();
    for (const auto storage : {MatrixFreeJacobian::TangentStorage::cached,
                               MatrixFreeJacobian::TangentStorage::recomputed})
      {
        jacobian.set_tangent_storage(storage);
        jacobian.set_state(ghosted);
        const std::string name =
          storage == MatrixFreeJacobian::TangentStorage::cached ? "cached" : "recomputed";
        for (const bool zero : {true, false})
          {
            const Differences d = compare(problem, jacobian, zero);
            out << "  " << name << " tangent, constrained entries " << (zero ? "zero" : "left in")
                << ": J x below 1e-12: " << yes_no(d.full) << ", A x_u: " << yes_no(d.displacement)
                << ", B^T x_p: " << yes_no(d.coupling) << std::endl;
          }
      }
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  std::ostream                            &out = buckle_test::output();
  check(out, "no prestretch", "");
  check(out, "prestretch 1.3", "subsection Prestretch\n  set Stretch = 1.3\nend\n");
}
