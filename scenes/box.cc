// SPDX-License-Identifier: LGPL-2.1-or-later
#include <buckle/core/parameter_tools.h>
#include <buckle/core/scene.h>

#include <deal.II/base/parsed_function.h>
#include <deal.II/base/utilities.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/lac/vector.h>

#include <array>
#include <cmath>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>

namespace buckle
{
  /**
   * Verification scene: the block [0,Lx] x [0,Ly] x [0,Lz] on a uniform mesh,
   * each face clamped, a symmetry plane (normal displacement zero), free, or
   * loaded by a traction given as an expression of the (mounted) coordinates;
   * a body force expression; and optionally the exact (u, p) for error norms.
   * Boundary ids 0..5 are the faces xmin, xmax, ymin, ymax, zmin, zmax.
   */
  class BoxScene : public Scene
  {
  public:
    /**
     * Bind the entries of subsection 'Box' and declare its expression
     * subsections (deal.II's ParsedFunction, which reads them itself from
     * @p prm when the scene is set up).
     */
    void
    add_parameters(dealii::ParameterHandler &prm) override;

    /** Check the sizes and the face conditions, and read and probe the expressions. */
    void
    set_up() override;

    std::string
    description() const override;
    void
    create_coarse_mesh(dealii::Triangulation<3> &tria) const override;
    double
    n_coarse_cells() const override;
    std::string
    subsection() const override;
    std::vector<DirichletCondition>
    dirichlet_conditions() const override;
    bool
    is_loaded_boundary(dealii::types::boundary_id id) const override;
    dealii::Tensor<1, 3>
    mounted_body_force(const dealii::Point<3> &X) const override;
    dealii::Tensor<1, 3>
    mounted_surface_traction(const dealii::Point<3>    &X,
                             dealii::types::boundary_id id) const override;
    unsigned int
    mounted_region(const dealii::Point<3> &X) const override;
    dealii::Point<3>
    mounted_central_point() const override;
    bool
    mounted_on_midline(const dealii::Point<3> &X, double &coordinate) const override;
    void
    check_resolution(unsigned int global_refinements) const override;
    const dealii::Function<3> *
    exact_solution() const override;

  protected:
    /** The corner (0, 0, 0), where the three symmetry planes a prestretched box needs meet. */
    dealii::Point<3>
    prestretch_fixed_point() const override
    {
      return dealii::Point<3>();
    }

  private:
    /** A ParsedFunction with @p n_components read from subsection Box/@p name, probed. */
    std::unique_ptr<dealii::Functions::ParsedFunction<3>>
    parse_function(const std::string &name, unsigned int n_components) const;

    dealii::ParameterHandler                                            *parameters = nullptr;
    std::string                                                          size_entry;
    std::string                                                          subdivisions_entry;
    bool                                                                 compare_exact = false;
    dealii::Point<3>                                                     size;
    std::array<unsigned int, 3>                                          subdivisions;
    std::array<std::string, 6>                                           condition;
    std::array<std::unique_ptr<dealii::Functions::ParsedFunction<3>>, 6> traction;
    std::unique_ptr<dealii::Functions::ParsedFunction<3>>                body;
    std::unique_ptr<dealii::Functions::ParsedFunction<3>>                exact;
  };
} // namespace buckle

namespace buckle
{
  using namespace dealii;

  namespace
  {
    const std::string                section    = "Box";
    const std::array<std::string, 6> face_names = {
      {"xmin", "xmax", "ymin", "ymax", "zmin", "zmax"}};
  } // namespace

  void
  BoxScene::add_parameters(ParameterHandler &prm)
  {
    parameters = &prm;
    ParameterTools::Section entries(prm, section);
    entries.add("Size",
                size_entry,
                "1, 1, 1",
                Patterns::List(Patterns::Double(0.0), 3, 3),
                "Edge lengths Lx, Ly, Lz of the block [0,Lx] x [0,Ly] x [0,Lz] as mounted (with "
                "a prestretch the stress-free block is Lx/lambda_x x Ly/lambda_y x Lz, "
                "held at the corner (0, 0, 0), and the expressions below are of the "
                "mounted coordinates).");
    entries.add("Subdivisions",
                subdivisions_entry,
                "2, 2, 2",
                Patterns::List(Patterns::Integer(1, 1024), 3, 3),
                "Coarse cells along x, y and z.");
    for (unsigned int f = 0; f < 6; ++f)
      {
        entries.add("Face " + face_names[f],
                    condition[f],
                    "free",
                    Patterns::Selection("clamped|symmetry|free|traction"),
                    "Condition on the face " + face_names[f] +
                      ": clamped (u = 0), symmetry (normal displacement 0, "
                      "no shear traction), free, or traction (see the "
                      "subsection 'Traction on " +
                      face_names[f] + "').");
        prm.enter_subsection("Traction on " + face_names[f]);
        Functions::ParsedFunction<3>::declare_parameters(prm, 3);
        prm.leave_subsection();
      }
    prm.enter_subsection("Body force");
    Functions::ParsedFunction<3>::declare_parameters(prm, 3);
    prm.leave_subsection();
    entries.add("Compare with exact solution",
                compare_exact,
                "false",
                Patterns::Bool(),
                "If true, print the L2 and H1 errors of u and the L2 error of p "
                "against the subsection 'Exact solution'.");
    prm.enter_subsection("Exact solution");
    Functions::ParsedFunction<3>::declare_parameters(prm, 4);
    prm.leave_subsection();
  }

  void
  BoxScene::set_up()
  {
    const auto l = Utilities::split_string_list(size_entry);
    const auto n = Utilities::split_string_list(subdivisions_entry);
    for (unsigned int d = 0; d < 3; ++d)
      {
        size[d]         = Utilities::string_to_double(l[d]);
        subdivisions[d] = Utilities::string_to_int(n[d]);
        ParameterTools::require(size[d] > 0, section, "Size", "lengths must be positive");
      }
    for (unsigned int f = 0; f < 6; ++f)
      traction[f] = parse_function("Traction on " + face_names[f], 3);
    body = parse_function("Body force", 3);
    if (compare_exact)
      exact = parse_function("Exact solution", 4);

    bool held[3] = {false, false, false};
    for (unsigned int f = 0; f < 6; ++f)
      if (condition[f] == "clamped")
        held[0] = held[1] = held[2] = true;
      else if (condition[f] == "symmetry")
        held[f / 2] = true;
    ParameterTools::require(held[0] && held[1] && held[2],
                            section,
                            "Face xmin",
                            "the face conditions leave a rigid translation free; clamp a "
                            "face or set symmetry planes in all three directions");
  }

  std::unique_ptr<Functions::ParsedFunction<3>>
  BoxScene::parse_function(const std::string &name, const unsigned int n_components) const
  {
    ParameterHandler &prm = *parameters;
    prm.enter_subsection(section);
    // muparser reads an expression only when it is first evaluated (and
    // deal.II then prints the parser's complaint to std::cerr): evaluate each
    // one at the corners and the centre of the block here, quietly, so that
    // a bad or non-finite expression is an input error before anything runs.
    std::vector<Point<3>> probes = {size * 0.5};
    for (unsigned int v = 0; v < 8; ++v)
      probes.emplace_back((v & 1) * size[0], ((v >> 1) & 1) * size[1], ((v >> 2) & 1) * size[2]);
    auto f = std::make_unique<Functions::ParsedFunction<3>>(n_components);
    prm.enter_subsection(name);
    std::ostringstream quiet;
    std::streambuf    *cerr_buffer = std::cerr.rdbuf(quiet.rdbuf());
    try
      {
        f->parse_parameters(prm);
        Vector<double> values(n_components);
        for (const auto &X : probes)
          {
            f->vector_value(X, values);
            for (unsigned int c = 0; c < n_components; ++c)
              if (!std::isfinite(values[c]))
                {
                  std::ostringstream where;
                  where << "Function expression: component " << c << " is not finite at (" << X
                        << ")";
                  throw InputError(where.str());
                }
          }
      }
    catch (const ExceptionBase &e)
      {
        std::cerr.rdbuf(cerr_buffer);
        prm.leave_subsection();
        prm.leave_subsection();
        std::ostringstream info;
        e.print_info(info);
        std::istringstream words(info.str());
        std::string        text, word;
        while (words >> word)
          text += (text.empty() ? "" : " ") + word;
        throw InputError(section + "/" + name + ": " + text);
      }
    catch (const InputError &e)
      {
        std::cerr.rdbuf(cerr_buffer);
        prm.leave_subsection();
        prm.leave_subsection();
        throw InputError(section + "/" + name + "/" + e.what());
      }
    std::cerr.rdbuf(cerr_buffer);
    prm.leave_subsection();
    prm.leave_subsection();
    return f;
  }

  std::string
  BoxScene::description() const
  {
    std::ostringstream s;
    s << "box " << size[0] << " x " << size[1] << " x " << size[2] << ", coarse " << subdivisions[0]
      << " x " << subdivisions[1] << " x " << subdivisions[2] << " cells; faces:";
    for (unsigned int f = 0; f < 6; ++f)
      s << ' ' << face_names[f] << '=' << condition[f];
    return s.str();
  }

  double
  BoxScene::n_coarse_cells() const
  {
    return double(subdivisions[0]) * subdivisions[1] * subdivisions[2];
  }

  std::string
  BoxScene::subsection() const
  {
    return section;
  }

  void
  BoxScene::create_coarse_mesh(Triangulation<3> &tria) const
  {
    GridGenerator::subdivided_hyper_rectangle(tria,
                                              std::vector<unsigned int>(subdivisions.begin(),
                                                                        subdivisions.end()),
                                              Point<3>(),
                                              size,
                                              true);
  }

  std::vector<DirichletCondition>
  BoxScene::dirichlet_conditions() const
  {
    std::vector<DirichletCondition> d;
    for (unsigned int f = 0; f < 6; ++f)
      if (condition[f] == "clamped")
        d.push_back({types::boundary_id(f), {{true, true, true}}});
      else if (condition[f] == "symmetry")
        {
          std::array<bool, 3> mask = {{false, false, false}};
          mask[f / 2]              = true;
          d.push_back({types::boundary_id(f), mask});
        }
    return d;
  }

  bool
  BoxScene::is_loaded_boundary(const types::boundary_id id) const
  {
    return id < 6 && condition[id] == "traction";
  }

  Tensor<1, 3>
  BoxScene::mounted_body_force(const Point<3> &X) const
  {
    Tensor<1, 3> b;
    for (unsigned int d = 0; d < 3; ++d)
      b[d] = body->value(X, d);
    return b;
  }

  Tensor<1, 3>
  BoxScene::mounted_surface_traction(const Point<3> &X, const types::boundary_id id) const
  {
    Tensor<1, 3> t;
    for (unsigned int d = 0; d < 3; ++d)
      t[d] = traction[id]->value(X, d);
    return t;
  }

  unsigned int
  BoxScene::mounted_region(const Point<3> &) const
  {
    return 0;
  }

  Point<3>
  BoxScene::mounted_central_point() const
  {
    return Point<3>(0.5 * size[0], 0.5 * size[1], 0.5 * size[2]);
  }

  bool
  BoxScene::mounted_on_midline(const Point<3> &X, double &coordinate) const
  {
    if (std::abs(X[1]) > 1e-10 * size[1] || std::abs(X[2] - 0.5 * size[2]) > 1e-10 * size[2])
      return false;
    coordinate = X[0];
    return true;
  }

  void
  BoxScene::check_resolution(unsigned int) const
  {}

  const Function<3> *
  BoxScene::exact_solution() const
  {
    return exact.get();
  }
} // namespace buckle

namespace buckle
{
  namespace
  {
    const Scene::Registration registration(
      "box",
      "verification block with expression loads and an optional exact solution, subsection 'Box'",
      [](const ElectrodeLoads &) { return std::make_unique<BoxScene>(); });
  } // namespace
} // namespace buckle
