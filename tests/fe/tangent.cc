// SPDX-License-Identifier: LGPL-2.1-or-later
// The consistent tangent against finite differences: (1) the material's
// dP/dF against central differences of P, P = dW/dF at p = 0, and the
// stress-free reference state; (2) the assembled Jacobian times random
// directions against central differences of the assembled residual on a
// small, distorted box state.
#include "test_tools.h"

#include <buckle/core/electrode_loads.h>
#include <buckle/core/scene.h>
#include <buckle/fe/assembler.h>

#include <random>

using namespace dealii;
using namespace buckle;

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  std::ostream                    &out = buckle_test::output();
  std::mt19937                     rng(42);
  std::uniform_real_distribution<> uniform(-1, 1);

  for (const auto &c : std::vector<std::pair<double, double>>{{1, 1}, {1, 0}, {0.7, 2.3}})
    {
      MooneyRivlin::Parameters mp;
      mp.c1 = c.first;
      mp.c2 = c.second;
      const MooneyRivlin material(mp);
      Tensor<2, 3>       F;
      for (unsigned int i = 0; i < 3; ++i)
        for (unsigned int j = 0; j < 3; ++j)
          F[i][j] = (i == j ? 1.0 : 0.0) + 0.3 * uniform(rng);
      const double p = 3.7;

      const Tensor<4, 3> A           = material.tangent(F, p);
      double             err_tangent = 0, err_energy = 0, scale = 0;
      const double       h = 1e-6;
      for (unsigned int k = 0; k < 3; ++k)
        for (unsigned int K = 0; K < 3; ++K)
          {
            Tensor<2, 3> Fp = F, Fm = F;
            Fp[k][K] += h;
            Fm[k][K] -= h;
            const Tensor<2, 3> dP =
              (material.first_piola_kirchhoff(Fp, p) - material.first_piola_kirchhoff(Fm, p)) /
              (2 * h);
            for (unsigned int i = 0; i < 3; ++i)
              for (unsigned int I = 0; I < 3; ++I)
                {
                  err_tangent = std::max(err_tangent, std::abs(dP[i][I] - A[i][I][k][K]));
                  scale       = std::max(scale, std::abs(A[i][I][k][K]));
                }
            const double dW = (material.strain_energy(Fp) - material.strain_energy(Fm)) / (2 * h);
            err_energy =
              std::max(err_energy, std::abs(dW - material.first_piola_kirchhoff(F, 0)[k][K]));
          }
      const double reference =
        material.first_piola_kirchhoff(unit_symmetric_tensor<3>(), material.reference_pressure())
          .norm();
      out << "c1 = " << c.first << ", c2 = " << c.second << ": tangent vs FD "
          << (err_tangent < 1e-7 * scale ? "OK" : "WRONG") << ", P = dW/dF "
          << (err_energy < 1e-7 * scale ? "OK" : "WRONG")
          << ", |P(I, p0)| = " << buckle_test::round(reference, 3) << std::endl;
    }

  // Assembled Jacobian on a box with gravity-like body force and a traction.
  const buckle_test::Input input(R"(
set Scene = box
subsection Material
  set c1 = 1
  set c2 = 0.5
end
subsection Box
  set Size = 2, 1, 0.5
  set Subdivisions = 2, 1, 1
  set Face xmin = clamped
  set Face xmax = traction
  set Face zmin = symmetry
  subsection Traction on xmax
    set Function expression = 0.1*y; 0; -0.2
  end
  subsection Body force
    set Function expression = 0; 0.05*x; -0.1
  end
end
)");
  const Scene             &scene = input.config.scene();
  const MooneyRivlin       material(input.config.material);
  Problem                  problem(MPI_COMM_WORLD, scene, 2);
  problem.make_mesh(0);
  problem.setup_system();
  const Assembler assembler(problem, material);

  buckle::BlockVector x = problem.reference_state(material.reference_pressure());
  for (const auto i : problem.owned_dofs)
    x(i) += (i < problem.dofs_per_block[0] ? 0.05 : 0.3) * uniform(rng);
  x.compress(VectorOperation::insert);
  problem.constraints.distribute(x);

  buckle::BlockVector residual = problem.make_vector();
  assembler.assemble_internal(problem.make_ghosted(x), &problem.monolithic_jacobian, residual);
  LA::MPI::Vector v(problem.owned_dofs, MPI_COMM_WORLD), Jv(v);

  double worst = 0;
  for (unsigned int trial = 0; trial < 3; ++trial)
    {
      buckle::BlockVector direction = problem.make_vector();
      for (const auto i : problem.owned_dofs)
        direction(i) = uniform(rng);
      direction.compress(VectorOperation::insert);
      problem.constraints.set_zero(direction);
      for (const auto i : problem.owned_dofs)
        v[i] = direction(i);
      v.compress(VectorOperation::insert);
      problem.monolithic_jacobian.vmult(Jv, v);

      const double        h  = 1e-6;
      buckle::BlockVector xp = x, xm = x, rp = residual, rm = residual;
      xp.add(h, direction);
      xm.add(-h, direction);
      assembler.assemble_internal<LA::MPI::SparseMatrix>(problem.make_ghosted(xp), nullptr, rp);
      assembler.assemble_internal<LA::MPI::SparseMatrix>(problem.make_ghosted(xm), nullptr, rm);
      double diff = 0, norm = 0;
      for (const auto i : problem.owned_dofs)
        if (!problem.constraints.is_constrained(i))
          {
            const double fd = (rp(i) - rm(i)) / (2 * h);
            diff            = std::max(diff, std::abs(fd - Jv[i]));
            norm            = std::max(norm, std::abs(Jv[i]));
          }
      worst = std::max(worst, diff / norm);
    }
  out << "assembled Jacobian vs FD of the residual: "
      << (worst < 1e-6 ? "OK" : "WRONG (" + std::to_string(worst) + ")") << std::endl;
}
