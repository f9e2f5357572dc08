// SPDX-License-Identifier: LGPL-2.1-or-later
// Mirror images of a discrete field under the scene's symmetries: on the
// quarter disc without gravity these are the diagonal x = y, the mid-plane
// and their product. The image of the interpolant of a smooth vector field u
// (and pressure p) must equal the interpolant of S u(S X + b), p(S X + b);
// the image of the image is the field itself. With gravity only the diagonal
// is left. Run on one and two ranks (the mirrored points live elsewhere).
#include "test_tools.h"

#include <buckle/core/electrode_loads.h>
#include <buckle/core/scene.h>
#include <buckle/fe/problem.h>
#include <buckle/fe/symmetry_images.h>

#include <deal.II/base/function.h>
#include <deal.II/numerics/vector_tools.h>

namespace
{
  // A field with no symmetry of its own.
  double
  field(const dealii::Point<3> &X, const unsigned int c)
  {
    const double x = X[0] / 30, y = X[1] / 30, z = X[2];
    switch (c)
      {
        case 0:
          return x + 2 * y * y + 0.1 * z;
        case 1:
          return 3 * x * y * z - y;
        case 2:
          return x * x * x + y + z * z;
        default:
          return 1 + x - 2 * y + z;
      }
  }

  class Field : public dealii::Function<3>
  {
  public:
    Field()
      : dealii::Function<3>(4)
    {}
    double
    value(const dealii::Point<3> &X, const unsigned int c) const override
    {
      return field(X, c);
    }
  };

  // S u(S X + b), p(S X + b).
  class Image : public dealii::Function<3>
  {
  public:
    Image(const buckle::Symmetry &s)
      : dealii::Function<3>(4)
      , s(s)
    {}
    double
    value(const dealii::Point<3> &X, const unsigned int c) const override
    {
      const dealii::Point<3> Y(s.reflection * X + s.shift);
      if (c == 3)
        return field(Y, 3);
      double v = 0;
      for (unsigned int d = 0; d < 3; ++d)
        v += s.reflection[c][d] * field(Y, d);
      return v;
    }

  private:
    buckle::Symmetry s;
  };

  void
  check(const double gravity)
  {
    std::ostream                       &out = buckle_test::output();
    const buckle_test::SmallDiscProblem disc(
      "subsection Loads\n set Gravity = " + std::to_string(gravity) + "\nend\n");
    buckle::Problem &problem = *disc.problem;
    const auto      &scene   = disc.scene;

    buckle::BlockVector x = problem.make_vector();
    dealii::VectorTools::interpolate(problem.mapping, problem.dof_handler, Field(), x);
    problem.constraints.distribute(x); // held boundary values
    const buckle::SymmetryImages images(problem, scene->symmetries());
    out << "gravity " << gravity << ": " << images.size() << " symmetries" << std::endl;
    for (unsigned int k = 0; k < images.size(); ++k)
      {
        const buckle::BlockVector image = images.image(x, k);
        buckle::BlockVector       exact = problem.make_vector();
        dealii::VectorTools::interpolate(problem.mapping,
                                         problem.dof_handler,
                                         Image(scene->symmetries()[k]),
                                         exact);
        problem.constraints.distribute(exact);
        buckle::BlockVector d = image;
        d -= exact;
        buckle::BlockVector back = images.image(image, k);
        back -= x;
        buckle::BlockVector change = image;
        change -= x;
        const double error = d.l2_norm() / exact.l2_norm();
        out << "  " << images.name(k) << ": |image - exact| / |exact| "
            << (error < 1e-10 ? "< 1e-10" : "= " + buckle_test::round(error, 2))
            << ", |image - field| / |field| = "
            << buckle_test::round(change.l2_norm() / x.l2_norm(), 3)
            << ", image of the image is the field: "
            << (back.l2_norm() < 1e-10 * x.l2_norm() ? "yes" : "no") << std::endl;
      }
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  check(0.0);
  check(0.01);
}
