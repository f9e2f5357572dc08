// SPDX-License-Identifier: LGPL-2.1-or-later
// The Fourier-mode stability of the axisymmetric model, checked two ways.
// (1) Its m = 0 mode is the axisymmetric model's own Hessian: at the small
// disc's equilibrium, the index and the lowest eigenvalues of the m = 0
// second variation (assembled by FourierStability in its own (a, c, b, q)
// space, b constrained) equal those of the axisymmetric system's Jacobian
// with its displacement mass (2 pi R dR dZ), to round-off.
// (2) On a small annulus (quarter disc, stable under gravity), the lowest 3D
// eigenvalues are the Fourier eigenvalues of the even m (those a quarter
// admits), mode by mode: the two sorted lists agree to within the 3D mesh's
// azimuthal resolution, and each 3D eigenvalue is paired with the Fourier
// wavenumber whose eigenvalue it matches.
#include "test_tools.h"

#include <buckle/axisymmetric/axisymmetric_system.h>
#include <buckle/axisymmetric/fourier_stability.h>
#include <buckle/core/material.h>
#include <buckle/fe/load_path.h>
#include <buckle/fe/newton_solver.h>
#include <buckle/scenes/circular_scene.h>
#include <buckle/stability/spectrum.h>

#include <deal.II/base/function.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/base/timer.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/numerics/matrix_tools.h>

#include <cmath>

namespace
{
  /** 2 pi R, the axisymmetric volume weight. */
  class Hoop : public dealii::Function<2>
  {
  public:
    double
    value(const dealii::Point<2> &X, const unsigned int) const override
    {
      return 2 * M_PI * X[0];
    }
  };

  void
  m0_against_hessian(std::ostream &out)
  {
    buckle_test::Input                      input(buckle_test::small_disc());
    auto                                   &disc = *input.config.scene().circular();
    const buckle::MooneyRivlin              material(input.config.material);
    const buckle::NewtonSolver::Parameters &newton_parameters = input.config.newton;
    const buckle::LoadPath::Parameters     &path_parameters   = input.config.load_path;
    std::ostringstream                      sink;
    const dealii::ConditionalOStream        log(sink, false);
    const buckle::NewtonSolver              newton(newton_parameters, log);
    dealii::TimerOutput timer(sink, dealii::TimerOutput::never, dealii::TimerOutput::wall_times);
    buckle::AxisymmetricSystem system(disc, material, 2, timer);
    system.setup(0);
    const buckle::BlockVector reference = system.reference_state(material.reference_pressure());
    buckle::BlockVector       x         = reference;
    double                    last      = 0;
    buckle::LoadPath(path_parameters, newton, log)
      .run(system, reference, x, last, [](const auto &) {});

    buckle::Stability::Parameters stability;
    stability.n_eigenvalues = 4;
    buckle::FourierStability::Parameters fourier;
    fourier.max_wavenumber = 0;
    const buckle::FourierStability analysis(system, material, stability, fourier, "quarter", log);
    const auto                     m0 = analysis.analyse(x).modes.at(0);

    // The axisymmetric Jacobian at x and the displacement mass with 2 pi R.
    system.evaluate(x, 1.0, true);
    const auto                    &dofs = system.dofs();
    dealii::DynamicSparsityPattern dsp(dofs.n_dofs());
    dealii::DoFTools::make_sparsity_pattern(dofs, dsp);
    dealii::SparsityPattern sparsity;
    sparsity.copy_from(dsp);
    dealii::SparseMatrix<double> mass(sparsity);
    const Hoop                   hoop;
    dealii::MatrixCreator::create_mass_matrix(dofs, dealii::QGauss<2>(3), mass, &hoop);
    dealii::AffineConstraints<double>
                           constraints; // those of the system: u_r = 0 on the axis, clamp
    const dealii::IndexSet pressure = dealii::DoFTools::extract_dofs(
      dofs, dofs.get_fe().component_mask(dealii::FEValuesExtractors::Scalar(2)));
    std::vector<bool> keep(dofs.n_dofs());
    const auto       &J = system.jacobian_matrix();
    for (unsigned int i = 0; i < keep.size(); ++i)
      // A constrained row of the Jacobian has its diagonal entry only.
      keep[i] = !pressure.is_element(i) && J.get_row_length(i) > 1;
    Mat        A = buckle::Spectrum::sequential_copy(J, {});
    const auto s = buckle::Spectrum::analyse(
      A,
      [&]() { return buckle::Spectrum::sequential_copy(mass, keep); },
      pressure.n_elements(),
      stability);
    buckle::Spectrum::check(MatDestroy(&A));

    out << "small disc, m = 0 against the axisymmetric Hessian: index " << m0.index << " / "
        << s.index << ", lowest eigenvalues";
    double worst = 0;
    for (unsigned int k = 0; k < s.eigenvalues.size(); ++k)
      {
        out << ' ' << buckle_test::round(m0.eigenvalues.at(k), 6) << " / "
            << buckle_test::round(s.eigenvalues[k], 6);
        worst =
          std::max(worst,
                   std::abs(m0.eigenvalues[k] - s.eigenvalues[k]) / std::abs(s.eigenvalues[k]));
      }
    out << "; equal to 1e-8: "
        << (m0.index == s.index && s.eigenvalues.size() == 4 && worst < 1e-8 ? "yes" : "NO")
        << std::endl;
  }

  void
  annulus_against_3d(std::ostream &out)
  {
    const std::string annulus = buckle_test::buckling_annulus(R"(
subsection Loads
  set Gravity         = 0.01
  set Normal traction = 0.1
end
subsection Deflation
  set Enabled = false
end
subsection Stability
  set Eigenvalues        = 6
  set Maximum wavenumber = 16
end
)");
    const auto        three_d = buckle_test::run(annulus);
    const auto        axi     = buckle_test::run(annulus + "set Model = axisymmetric\n");
    // The Fourier eigenvalues of the admitted (even) m, ascending.
    std::vector<std::pair<double, unsigned int>> fourier;
    for (const auto &m : axi.fourier_modes)
      for (const double lambda : m.eigenvalues)
        if (m.weight > 0)
          fourier.emplace_back(lambda, m.wavenumber);
    std::sort(fourier.begin(), fourier.end());
    const auto &lowest = three_d.solution.eigenvalues;
    out << "small annulus, quarter disc: 3D index " << three_d.solution.index << ", Fourier index "
        << axi.solution.index << std::endl;
    double worst = 0;
    for (unsigned int k = 0; k < lowest.size(); ++k)
      {
        const double gap = std::abs(lowest[k] - fourier.at(k).first) / std::abs(fourier[k].first);
        worst            = std::max(worst, gap);
        out << "  eigenvalue " << k << ": 3D " << buckle_test::round(lowest[k], 3) << ", Fourier "
            << buckle_test::round(fourier[k].first, 3) << " (m " << fourier[k].second << ")"
            << std::endl;
      }
    out << "  the lowest " << lowest.size()
        << " agree within 1 %: " << (lowest.size() == 6 && worst < 0.01 ? "yes" : "NO")
        << std::endl;
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  std::ostream                            &out = buckle_test::output();
  m0_against_hessian(out);
  annulus_against_3d(out);
}
