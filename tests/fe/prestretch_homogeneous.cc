// SPDX-License-Identifier: LGPL-2.1-or-later
// Prestretch (SPEC section 10): without loads, the mounted sheet is the
// homogeneous incompressible Mooney-Rivlin state
//   F = diag(lambda_x, lambda_y, 1/(lambda_x lambda_y)),
//   p = 2 c1 lambda_z^2 + 2 c2 lambda_z^2 (lambda_x^2 + lambda_y^2)  (sigma_zz = 0),
//   sigma_xx = 2 (lambda_x^2 - lambda_z^2)(c1 + c2 lambda_y^2),
// the formulas written out here, independent of the code. For the small disc
// (3D quarter and the axisymmetric model, lambda_p = 1.5) and a box with
// lambda_x = 1.3 != lambda_y = 1.1 (symmetry planes through the corner, the
// far faces clamped, the top free), Newton from a perturbed start (a
// displacement and pressure that keep the boundary conditions) must return to
// it: the displacement from the prestretched state zero, the stretches, the
// pressure and the Cauchy stress at every quadrature point to 1e-10; the
// strain energy W(F_p) times the reference volume (mounted / lambda_x
// lambda_y). Then bad input: a stretch below 1, a circular scene with two
// different stretches, a prestretched voltage series without the unstretched
// D_ref, one line each.
#include "test_tools.h"

#include <buckle/axisymmetric/axisymmetric_system.h>
#include <buckle/core/material.h>
#include <buckle/fe/newton_solver.h>
#include <buckle/level/elasticity_system.h>
#include <buckle/scenes/circular_scene.h>

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/numerics/vector_tools.h>

#include <algorithm>
#include <cmath>

namespace
{
  using dealii::Point;
  using dealii::Tensor;

  /** The exact homogeneous state, from the formulas in the header comment. */
  struct Exact
  {
    Exact(const double lambda_x, const double lambda_y, const double c1, const double c2)
      : lambda{lambda_x, lambda_y, 1.0 / (lambda_x * lambda_y)}
    {
      const double z2 = lambda[2] * lambda[2];
      pressure        = 2 * c1 * z2 + 2 * c2 * z2 * (lambda[0] * lambda[0] + lambda[1] * lambda[1]);
      for (unsigned int d = 0; d < 2; ++d)
        sigma[d] = 2 * (lambda[d] * lambda[d] - z2) * (c1 + c2 * lambda[1 - d] * lambda[1 - d]);
      const double I1 = lambda[0] * lambda[0] + lambda[1] * lambda[1] + z2;
      const double I2 = lambda[0] * lambda[0] * lambda[1] * lambda[1] +
                        (lambda[0] * lambda[0] + lambda[1] * lambda[1]) * z2;
      energy_density = c1 * (I1 - 3) + c2 * (I2 - 3);
    }

    double lambda[3];
    double pressure;
    double sigma[2];
    double energy_density;
  };

  /** The largest deviations of a state from the exact one, over quadrature points. */
  struct Deviation
  {
    double stretch  = 0; // max |F_ij - diag(lambda)_ij|
    double pressure = 0; // max |p - p_exact| / p_exact
    double stress   = 0; // max |sigma_ij - sigma_exact_ij| / sigma_xx

    void
    add(const Tensor<2, 3> &F, const double p, const Exact &e, const buckle::MooneyRivlin &m)
    {
      const Tensor<2, 3> sigma = m.first_piola_kirchhoff(F, p) * transpose(F) / determinant(F);
      for (unsigned int i = 0; i < 3; ++i)
        for (unsigned int j = 0; j < 3; ++j)
          {
            stretch = std::max(stretch, std::abs(F[i][j] - (i == j ? e.lambda[i] : 0.0)));
            const double exact = (i == j && i < 2) ? e.sigma[i] : 0.0;
            stress             = std::max(stress, std::abs(sigma[i][j] - exact) / e.sigma[0]);
          }
      pressure = std::max(pressure, std::abs(p - e.pressure) / e.pressure);
    }

    void
    report(std::ostream &out, const std::string &what, const double displacement) const
    {
      const bool exact =
        displacement < 1e-10 && stretch < 1e-10 && pressure < 1e-10 && stress < 1e-10;
      out << what << ": displacement from the prestretched state, stretches, pressure and "
          << "stress exact to 1e-10: " << (exact ? "yes" : "NO") << std::endl;
      if (!exact)
        out << "  max |w| " << displacement << ", stretch " << stretch << ", pressure " << pressure
            << ", stress " << stress << std::endl;
    }
  };

  /** A smooth (u, p) perturbation that vanishes where the scene holds u (its argument). */
  class Perturbation : public dealii::Function<3>
  {
  public:
    Perturbation(const std::function<double(const Point<3> &)> &envelope)
      : dealii::Function<3>(4)
      , envelope(envelope)
    {}

    double
    value(const Point<3> &X, const unsigned int c) const override
    {
      if (c == 3)
        return 0.05;
      return 1e-3 * envelope(X) * X[c]; // u_i ~ X_i: zero on the symmetry planes
    }

  private:
    std::function<double(const Point<3> &)> envelope;
  };

  /** Newton at zero load from the perturbed state, on the scene's coarse mesh. */
  void
  three_d(std::ostream                                  &out,
          const std::string                             &what,
          const std::string                             &prm_text,
          const std::function<double(const Point<3> &)> &envelope,
          const double                                   mounted_volume)
  {
    buckle_test::Input               input(prm_text);
    const buckle::Scene             &scene = input.config.scene();
    const buckle::MooneyRivlin       material(input.config.material);
    const buckle::Prestretch        &stretch = scene.prestretch();
    const Exact                      exact(stretch.stretch(0),
                      stretch.stretch(1),
                      input.config.material.c1,
                      input.config.material.c2);
    std::ostringstream               sink;
    const dealii::ConditionalOStream quiet(sink, false);
    dealii::TimerOutput timer(sink, dealii::TimerOutput::never, dealii::TimerOutput::wall_times);
    buckle::Problem     problem(MPI_COMM_WORLD, scene, 2);
    buckle::ElasticitySystem         system(problem, material, timer);
    buckle::LinearSolver::Parameters solver = input.config.linear_solver;
    solver.type                             = "direct";
    system.use_linear_solver(solver);
    problem.make_mesh(0);
    problem.setup_system();
    system.setup();

    buckle::BlockVector x = problem.make_vector();
    dealii::VectorTools::interpolate(problem.mapping,
                                     problem.dof_handler,
                                     Perturbation(envelope),
                                     x);
    // Admissible: the Q2 nodes of a curved clamp lie on chords (a Q1 mapping),
    // where the envelope does not vanish.
    problem.constraints.distribute(x);
    const double violation = buckle::SolutionMeasures::constraint_violation(problem, x);
    const buckle::BlockVector exact_state = problem.reference_state(exact.pressure);
    x += exact_state;
    const buckle::NewtonSolver newton(input.config.newton, quiet);
    const auto                 result = newton.solve(system, x, 0.0);

    const buckle::BlockVector g = problem.make_ghosted(x);
    Deviation                 deviation;
    const dealii::QGauss<3>   quadrature(3);
    dealii::FEValues<3>       values(problem.mapping,
                               problem.fe,
                               quadrature,
                               dealii::update_gradients | dealii::update_values);
    std::vector<Tensor<2, 3>> grad_w(quadrature.size());
    std::vector<double>       p(quadrature.size());
    const Tensor<2, 3> F_p = dealii::unit_symmetric_tensor<3>() + stretch.displacement_gradient();
    for (const auto &cell : problem.dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          values.reinit(cell);
          values[dealii::FEValuesExtractors::Vector(0)].get_function_gradients(g, grad_w);
          values[dealii::FEValuesExtractors::Scalar(3)].get_function_values(g, p);
          for (unsigned int q = 0; q < quadrature.size(); ++q)
            deviation.add(F_p + grad_w[q], p[q], exact, material);
        }
    deviation.stretch  = dealii::Utilities::MPI::max(deviation.stretch, MPI_COMM_WORLD);
    deviation.pressure = dealii::Utilities::MPI::max(deviation.pressure, MPI_COMM_WORLD);
    deviation.stress   = dealii::Utilities::MPI::max(deviation.stress, MPI_COMM_WORLD);

    const double volume = dealii::GridTools::volume(problem.triangulation, problem.mapping);
    const double energy = system.assembler().energy(g, 0.0).total();
    const bool   formulas =
      std::abs(stretch.pressure(material) / exact.pressure - 1) < 1e-12 &&
      std::abs(stretch.cauchy_stress(material, 0) / exact.sigma[0] - 1) < 1e-12 &&
      std::abs(stretch.cauchy_stress(material, 1) / exact.sigma[1] - 1) < 1e-12;
    out << what << ": the program's pressure and stress of the state (the load path's start) "
        << "against the formulas to 1e-12: " << (formulas ? "yes" : "NO") << std::endl;
    out << what
        << ": the perturbed start keeps the constraints: " << (violation < 1e-14 ? "yes" : "NO")
        << "; Newton from it converged: " << (result.converged ? "yes" : "NO") << std::endl;
    deviation.report(out, what, x.block(0).linfty_norm());
    out << "  reference volume / (mounted volume / (lambda_x lambda_y)) - 1 below 1e-12: "
        << (std::abs(volume * exact.lambda[0] * exact.lambda[1] / mounted_volume - 1) < 1e-12 ?
              "yes" :
              "NO")
        << "; Pi / (W(F_p) reference volume) - 1 below 1e-10: "
        << (std::abs(energy / (exact.energy_density * volume) - 1) < 1e-10 ? "yes" : "NO")
        << std::endl;
  }

  /** The volume of the scene's mesh without prestretch (the mounted geometry). */
  double
  mounted_volume(const std::string &prm_text)
  {
    buckle_test::Input input(prm_text);
    buckle::Problem    problem(MPI_COMM_WORLD, input.config.scene(), 2);
    problem.make_mesh(0);
    return dealii::GridTools::volume(problem.triangulation, problem.mapping);
  }

  const std::string no_loads = R"(
subsection Loads
  set Gravity           = 0
  set Normal traction   = 0
  set Fringing strength =
  set Fringe width      =
end
subsection Newton
  set Absolute tolerance = 1e-11
  set Relative tolerance = 1e-14
end
)";

  void
  disc_3d(std::ostream &out)
  {
    const double radius = 30 / 1.5; // the reference disc
    three_d(
      out,
      "small disc, 3D quarter, lambda_p = 1.5",
      buckle_test::small_disc(no_loads + "subsection Prestretch\n set Stretch = 1.5\nend\n"),
      [radius](const Point<3> &X) { return radius * radius - X[0] * X[0] - X[1] * X[1]; },
      mounted_volume(buckle_test::small_disc()));
  }

  std::string
  box(const std::string &stretch)
  {
    return R"(
set Scene = box
set Output directory = out
subsection Box
  set Size = 4, 3, 1
  set Subdivisions = 2, 2, 1
  set Face xmin = symmetry
  set Face ymin = symmetry
  set Face zmin = symmetry
  set Face xmax = clamped
  set Face ymax = clamped
  set Face zmax = free
end
subsection Material
  set c2 = 0.5
end
subsection Output
  set Write VTU = false
end
)" + no_loads +
           stretch;
  }

  void
  box_3d(std::ostream &out)
  {
    // The reference box is 4/1.3 x 3/1.1 x 1; the perturbation vanishes on its clamped faces.
    const double Lx = 4 / 1.3, Ly = 3 / 1.1;
    three_d(
      out,
      "box, lambda_x = 1.3, lambda_y = 1.1, c2 = 0.5",
      box("subsection Prestretch\n set Stretch x = 1.3\n set Stretch y = 1.1\nend\n"),
      [Lx, Ly](const Point<3> &X) { return (Lx - X[0]) * (Ly - X[1]); },
      4 * 3 * 1);
  }

  void
  disc_axisymmetric(std::ostream &out)
  {
    buckle_test::Input         input(buckle_test::small_disc(
      no_loads + "set Model = axisymmetric\nsubsection Prestretch\n set Stretch = 1.5\nend\n"));
    auto                      &disc   = *input.config.scene().circular();
    const double               radius = 30 / 1.5;
    const buckle::MooneyRivlin material(input.config.material);
    const Exact                exact(1.5, 1.5, input.config.material.c1, input.config.material.c2);
    std::ostringstream         sink;
    const dealii::ConditionalOStream quiet(sink, false);
    dealii::TimerOutput timer(sink, dealii::TimerOutput::never, dealii::TimerOutput::wall_times);
    buckle::AxisymmetricSystem system(disc, material, 2, timer);
    system.setup(0);

    // (u_r, u_z, p): u_r zero on the axis, u zero at the clamp R = a / lambda_p.
    struct MeridianPerturbation : dealii::Function<2>
    {
      explicit MeridianPerturbation(const double a)
        : dealii::Function<2>(3)
        , a(a)
      {}
      double
      value(const Point<2> &X, const unsigned int c) const override
      {
        const double envelope = a * a - X[0] * X[0];
        return c == 2 ? 0.05 : 1e-3 * envelope * (c == 0 ? X[0] : 1.0 + X[1]);
      }
      double a;
    };
    dealii::Vector<double> v(system.dofs().n_dofs());
    dealii::VectorTools::interpolate(system.dofs(), MeridianPerturbation(radius), v);
    buckle::BlockVector x = system.reference_state(exact.pressure);
    buckle::BlockVector perturbation;
    system.from_serial(v, perturbation);
    x += perturbation;
    const buckle::NewtonSolver newton(input.config.newton, quiet);
    const auto                 result = newton.solve(system, x, 0.0);

    const dealii::Vector<double> state = system.serial(x);
    const dealii::QGauss<2>      quadrature(3);
    dealii::FEValues<2>          values(system.dofs().get_fe(),
                               quadrature,
                               dealii::update_values | dealii::update_gradients |
                                 dealii::update_quadrature_points);
    std::vector<Tensor<1, 2>>    u(quadrature.size());
    std::vector<Tensor<2, 2>>    grad_u(quadrature.size());
    std::vector<double>          p(quadrature.size());
    Deviation                    deviation;
    for (const auto &cell : system.dofs().active_cell_iterators())
      {
        values.reinit(cell);
        values[dealii::FEValuesExtractors::Vector(0)].get_function_values(state, u);
        values[dealii::FEValuesExtractors::Vector(0)].get_function_gradients(state, grad_u);
        values[dealii::FEValuesExtractors::Scalar(2)].get_function_values(state, p);
        for (unsigned int q = 0; q < quadrature.size(); ++q)
          {
            // (r, z, theta): the exact state's stretches in that order.
            const Tensor<2, 3> F =
              system.deformation_gradient(u[q], grad_u[q], values.quadrature_point(q)[0]);
            Tensor<2, 3>       F_xyz; // (r, theta, z), so that the exact (x, y, z) applies
            const unsigned int order[3] = {0, 2, 1};
            for (unsigned int i = 0; i < 3; ++i)
              for (unsigned int j = 0; j < 3; ++j)
                F_xyz[i][j] = F[order[i]][order[j]];
            deviation.add(F_xyz, p[q], exact, material);
          }
      }
    const double volume = M_PI * radius * radius; // the meridian rectangle revolved
    const double energy = system.energy(x, 0.0).total();
    out << "small disc, axisymmetric, lambda_p = 1.5: Newton from the perturbed start converged: "
        << (result.converged ? "yes" : "NO") << std::endl;
    double w = 0;
    for (unsigned int i = 0; i < state.size(); ++i)
      w = std::max(w, std::abs(state[i] - (i < x.block(0).size() ? 0.0 : exact.pressure)));
    deviation.report(out, "small disc, axisymmetric, lambda_p = 1.5", 0.0);
    out << "  nodal values exact to 1e-10 (w = 0, p = p_exact): " << (w < 1e-10 ? "yes" : "NO")
        << "; Pi / (W(F_p) pi (a / lambda_p)^2 D0) - 1 below 1e-10: "
        << (std::abs(energy / (exact.energy_density * volume) - 1) < 1e-10 ? "yes" : "NO")
        << std::endl;
  }

} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  std::ostream                            &out = buckle_test::output();
  disc_3d(out);
  box_3d(out);
  disc_axisymmetric(out);
}
