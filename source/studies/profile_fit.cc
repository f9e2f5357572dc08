// SPDX-License-Identifier: LGPL-2.1-or-later
#include <buckle/core/parameter_tools.h>
#include <buckle/core/scene.h>
#include <buckle/fe/load_parameter.h>
#include <buckle/fe/solution_measures.h>
#include <buckle/studies/profile_fit.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/utilities.h>
#include <deal.II/lac/full_matrix.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <memory>
#include <sstream>

namespace buckle
{
  using namespace dealii;

  namespace
  {
    /** @p field as a number (strtod: "nan" and "inf" parse, and are refused later). */
    bool
    parse_number(const std::string &field, double &value)
    {
      const std::string trimmed = Utilities::trim(field);
      char             *end     = nullptr;
      value                     = std::strtod(trimmed.c_str(), &end);
      return !trimmed.empty() && end == trimmed.c_str() + trimmed.size();
    }

    double
    norm(const std::vector<double> &r)
    {
      double sum = 0;
      for (const double v : r)
        sum += v * v;
      return std::sqrt(sum);
    }
  } // namespace

  MeasuredProfile
  MeasuredProfile::read(const std::string &file,
                        const double       scale,
                        const unsigned int least_points)
  {
    std::ifstream in(file);
    if (!in)
      throw InputError("profile file '" + file + "': cannot be opened");
    MeasuredProfile profile;
    profile.file = file;
    std::string  line;
    unsigned int row = 0, content_lines = 0;
    while (std::getline(in, line))
      {
        ++row;
        line.erase(std::min(line.find('#'), line.size()));
        if (Utilities::trim(line).empty())
          continue;
        ++content_lines;
        const std::vector<std::string> fields = Utilities::split_string_list(line, ',');
        double                         x = 0, w = 0;
        const bool                     numbers =
          fields.size() == 2 && parse_number(fields[0], x) && parse_number(fields[1], w);
        if (!numbers && content_lines == 1 && !fields.empty() && !parse_number(fields[0], x))
          continue; // the header
        const std::string where = "profile file '" + file + "', row " + std::to_string(row);
        if (!numbers)
          throw InputError(where + ": expected two numbers 'position,deflection', found '" +
                           Utilities::trim(line) + "'");
        if (!std::isfinite(x) || !std::isfinite(w))
          throw InputError(where + ": a value is not finite ('" + Utilities::trim(line) + "')");
        profile.position.push_back(scale * x);
        profile.deflection.push_back(scale * w);
      }
    if (profile.position.size() < least_points)
      throw InputError("profile file '" + file + "': " + std::to_string(profile.position.size()) +
                       (profile.position.size() == 1 ? " data row" : " data rows") +
                       ", fewer than the " + std::to_string(least_points) + " values fitted to it");
    return profile;
  }

  /** The defaults: those the entries declare. */
  ProfileFit::Parameters::Parameters()
  {
    ParameterTools::take_defaults(*this);
  }

  void
  ProfileFit::Parameters::add_parameters(ParameterHandler &prm)
  {
    ParameterTools::Section section(prm, "Fit");
    section.add(
      "Gravity profile",
      gravity_file,
      "",
      Patterns::Anything(),
      "The profile measured at 0 V: a CSV file of rows 'position,deflection' along a diameter "
      "(position the distance from the centre, negative on the other half; deflection the "
      "mid-surface's u_z, in the program's sign: gravity pulls toward negative z), an "
      "optional header line, '#' comments; a path relative to the working "
      "directory. Empty: no fit. Otherwise, before the first solution is recorded, rho_g "
      "(and the stretch factor, if 'fit') is fitted to it with no electric load, then tau_n "
      "and tau_t to 'Reference profile' with rho_g held, by least squares over the profile "
      "points; the loads of subsection 'Loads' are the starting guesses, and the fitted loads "
      "replace them for the rest of the run (the first solution, a voltage series, a "
      "search). Writes fit.csv (every Gauss-Newton iterate) and fit_profiles.csv (data and "
      "model at each point).");
    section.add("Reference profile",
                reference_file,
                "",
                Patterns::Anything(),
                "The profile measured at the reference voltage (subsection 'Voltage', "
                "'Reference voltage'), in the format of 'Gravity profile'; needed with "
                "it.");
    section.add("Units",
                units,
                "D0",
                Patterns::Selection("D0|mm"),
                "The unit of both columns of the profile files: D0 (the sheet thickness, "
                "the program's unit) or mm (converted with 'Thickness').");
    section.add("Thickness",
                thickness_mm,
                "1",
                Patterns::Double(0.0),
                "The sheet thickness D0 in mm, with Units = mm.");
    section.add("Stretch factor",
                stretch_entry,
                "1",
                Patterns::Anything(),
                "The measured positions are multiplied by this before they are compared "
                "with the model (the paper stretched them by 4.2 %, 1.042, so that the "
                "ends of the laser path meet the clamp). 'fit' fits it with rho_g to the "
                "0 V profile (starting from 1) and holds it for the reference profile.");
    section.add("Fit tangential traction",
                fit_tangential,
                "true",
                Patterns::Bool(),
                "true: fit tau_n and tau_t to the reference profile (kappa follows, at "
                "the fringe width of subsection 'Loads'). false: fit tau_n alone, tau_t "
                "following it at the kappa of subsection 'Loads', for profiles that "
                "cannot tell the two apart (the fit reports their correlation: near 1 in "
                "magnitude, they cannot).");
    section.add("Tolerance",
                tolerance,
                "1e-4",
                Patterns::Double(0.0, 1.0),
                "A stage of the fit has converged on a mesh when a Gauss-Newton step "
                "changes every fitted value by less than this, relative.");
    section.add("Maximum iterations",
                max_iterations,
                "20",
                Patterns::Integer(1),
                "Most Gauss-Newton iterations of one stage on one mesh; more, and the run "
                "stops.");
  }

  void
  ProfileFit::Parameters::check()
  {
    const std::string factor = Utilities::trim(stretch_entry);
    fit_stretch              = factor == "fit";
    stretch                  = 1;
    ParameterTools::require(fit_stretch || (parse_number(factor, stretch) &&
                                            std::isfinite(stretch) && stretch > 0),
                            "Fit",
                            "Stretch factor",
                            "'" + factor + "' is neither a positive number nor 'fit'");
    ParameterTools::require(reference_file.empty() || !gravity_file.empty(),
                            "Fit",
                            "Gravity profile",
                            "a reference profile is fitted after the 0 V one; give both");
    ParameterTools::require(gravity_file.empty() || !reference_file.empty(),
                            "Fit",
                            "Reference profile",
                            "the fit needs the profile at the reference voltage too");
    ParameterTools::require(units == "D0" || thickness_mm > 0,
                            "Fit",
                            "Thickness",
                            "must be positive for profiles in mm");
    if (enabled())
      {
        const double scale = units == "mm" ? 1 / thickness_mm : 1.0;
        gravity            = MeasuredProfile::read(gravity_file, scale, fit_stretch ? 2 : 1);
        reference          = MeasuredProfile::read(reference_file, scale, fit_tangential ? 2 : 1);
      }
  }

  /** The values a stage fits, their starting guesses' loads, and the data. */
  struct ProfileFit::Unknowns
  {
    std::string              stage;
    std::vector<std::string> names; // of rho_g, stretch, tau_n, tau_t
    const MeasuredProfile   *data = nullptr;
    ElectrodeLoads           base;        // the loads the unknowns do not change
    double                   stretch = 1; // when it is not fitted

    ElectrodeLoads
    loads(const std::vector<double> &theta) const
    {
      ElectrodeLoads l = base;
      for (unsigned int k = 0; k < names.size(); ++k)
        if (names[k] == "rho_g")
          l.rho_g = theta[k];
        else if (names[k] == "tau_n")
          l.tau_n = theta[k];
        else if (names[k] == "tau_t")
          l.tau_t = theta[k];
      if (std::find(names.begin(), names.end(), "tau_t") == names.end())
        l.tau_t = l.fringe_width > 0 ?
                    base.kappa * ElectrodeLoads::thickness * l.tau_n / l.fringe_width :
                    0.0; // follows tau_n at the given kappa
      else if (l.tau_n > 0)
        l.kappa = l.fringe_width * l.tau_t / (ElectrodeLoads::thickness * l.tau_n);
      return l;
    }

    double
    stretch_of(const std::vector<double> &theta) const
    {
      for (unsigned int k = 0; k < names.size(); ++k)
        if (names[k] == "stretch")
          return theta[k];
      return stretch;
    }
  };

  /** A level, its state and the loads that state is in equilibrium with. */
  struct ProfileFit::Model
  {
    Level         &level;
    BlockVector   &x;
    ElectrodeLoads loads;
    double         radius            = 0; // the largest reference coordinate on the midline
    double         line_y            = 0; // the midline's y
    unsigned int   newton_iterations = 0;
    unsigned int   evaluations       = 0;

    Model(Level &level, BlockVector &x, const ElectrodeLoads &loads, const Scene &scene)
      : level(level)
      , x(x)
      , loads(loads)
      , line_y(scene.central_point()[1])
    {
      const auto profile =
        SolutionMeasures::midline_profile(level.problem, level.problem.make_ghosted(x));
      radius =
        Utilities::MPI::max(profile.empty() ? 0.0 : profile.back().coordinate, level.problem.comm);
    }

    Point<3>
    on_line(const double s) const
    {
      return Point<3>(s, line_y, 0.5 * ElectrodeLoads::thickness);
    }
  };

  ProfileFit::ProfileFit(const Parameters         &parameters,
                         Scene                    &scene,
                         const ElectrodeLoads     &given,
                         const NewtonSolver       &newton,
                         const ConditionalOStream &log)
    : parameters(parameters)
    , scene(scene)
    , given(given)
    , newton(newton)
    , log(log)
  {}

  bool
  ProfileFit::solve(Model &model, const ElectrodeLoads &loads) const
  {
    unsigned int solves = 0;
    const bool   done   = solve_along_loads(model.level.system,
                                        scene,
                                        newton,
                                        log,
                                        model.x,
                                        model.loads,
                                        loads,
                                        model.newton_iterations,
                                        solves);
    model.evaluations += solves;
    return done;
  }

  std::vector<double>
  ProfileFit::deflections(const Unknowns                   &unknowns,
                          Model                            &model,
                          const std::vector<double>        &theta,
                          std::vector<std::vector<double>> *jacobian) const
  {
    const Problem         &problem = model.level.problem;
    const BlockVector      g       = problem.make_ghosted(model.x);
    const MeasuredProfile &data    = *unknowns.data;
    const double           stretch = unknowns.stretch_of(theta);
    const unsigned int     n       = data.position.size();
    // The reference point X whose deformed position is the stretched
    // measured one: X = x - u_x(X), by fixed-point iteration (|du_x/dX| << 1).
    std::vector<double> lab(n), X(n), w(n, 0.0), slope(n, 0.0);
    for (unsigned int i = 0; i < n; ++i)
      lab[i] = X[i] = std::min(stretch * std::abs(data.position[i]), model.radius);
    for (unsigned int i = 0; i < n; ++i)
      for (unsigned int k = 0; k < 50 && X[i] < model.radius; ++k)
        {
          const Vector<double> u = SolutionMeasures::field_value(problem, g, model.on_line(X[i]));
          const double         next = std::clamp(lab[i] - u[0], 0.0, model.radius);
          w[i]                      = u[2];
          if (std::abs(next - X[i]) <= 1e-12 * model.radius)
            break;
          X[i] = next;
        }
    if (!jacobian)
      return w;

    // dw/dx at the fixed lab position, u_z'/(1 + u_x'), by central differences.
    const double h = 1e-3 * ElectrodeLoads::thickness;
    for (unsigned int i = 0; i < n; ++i)
      if (X[i] < model.radius)
        {
          const double         a = std::max(X[i] - h, 0.0), b = std::min(X[i] + h, model.radius);
          const Vector<double> ua = SolutionMeasures::field_value(problem, g, model.on_line(a));
          const Vector<double> ub = SolutionMeasures::field_value(problem, g, model.on_line(b));
          slope[i]                = (ub[2] - ua[2]) / (b - a + ub[0] - ua[0]);
        }
    // Each load unknown's sensitivity: J du/dp = dF_ext/dp (F = F_int - F_ext,
    // the loads dead and linear in p).
    jacobian->assign(n, std::vector<double>(theta.size(), 0.0));
    ElasticitySystem &system = model.level.system;
    system.evaluate(model.x, 1.0, true);
    for (unsigned int k = 0; k < theta.size(); ++k)
      {
        if (unknowns.names[k] == "stretch")
          {
            for (unsigned int i = 0; i < n; ++i)
              (*jacobian)[i][k] = slope[i] * std::abs(data.position[i]);
            continue;
          }
        std::vector<double> plus = theta;
        plus[k] += 1;
        scene.set_electrode_loads(unknowns.loads(plus));
        system.update_external_force();
        BlockVector dF = system.external_force();
        scene.set_electrode_loads(model.loads);
        system.update_external_force();
        dF -= system.external_force();
        BlockVector S(dF);
        S = 0;
        system.solve_linear(dF, S);
        const BlockVector Sg = problem.make_ghosted(S);
        for (unsigned int i = 0; i < n; ++i)
          if (X[i] < model.radius)
            {
              const Vector<double> s =
                SolutionMeasures::field_value(problem, Sg, model.on_line(X[i]));
              (*jacobian)[i][k] = s[2] - slope[i] * s[0];
            }
      }
    return w;
  }

  namespace
  {
    /** The fit's residual: the model's deflections @p w minus the measured ones. */
    std::vector<double>
    misfit(const std::vector<double> &w, const MeasuredProfile &data, const unsigned int n)
    {
      std::vector<double> r(n);
      for (unsigned int i = 0; i < n; ++i)
        r[i] = w[i] - data.deflection[i];
      return r;
    }

    /** Log an accepted Gauss-Newton iterate (values, rms residual, model solves); pass it on. */
    struct IterateReport
    {
      const ConditionalOStream                               &log;
      const std::string                                      &stage;
      const std::vector<std::string>                         &names;
      const unsigned int                                      level;
      const unsigned int                                      p;
      const unsigned int                                      n;
      const std::vector<double>                              &theta;
      const std::vector<double>                              &r;
      ProfileFit::Iterate                                    &iterate;
      const std::function<void(const ProfileFit::Iterate &)> &on_iterate;

      void
      operator()(const unsigned int it, const unsigned int evaluations) const
      {
        iterate.iteration    = it;
        iterate.evaluations  = evaluations;
        iterate.values       = theta;
        iterate.rms_residual = norm(r) / std::sqrt(double(n));
        log << "  fit " << stage << ", mesh level " << level << ", iteration " << it << ":";
        for (unsigned int k = 0; k < p; ++k)
          log << ' ' << names[k] << " = " << std::setprecision(8) << theta[k];
        log << ", rms residual " << std::setprecision(4) << iterate.rms_residual << " ("
            << iterate.evaluations << " model solves)" << std::endl;
        on_iterate(iterate);
      }
    };

    /** Gauss-Newton's normal equations: add J^T J to @p A and -J^T r to @p b. */
    void
    normal_equations(const std::vector<std::vector<double>> &J,
                     const std::vector<double>              &r,
                     const unsigned int                      n,
                     const unsigned int                      p,
                     FullMatrix<double>                     &A,
                     Vector<double>                         &b)
    {
      for (unsigned int i = 0; i < n; ++i)
        for (unsigned int j = 0; j < p; ++j)
          {
            b[j] -= J[i][j] * r[i];
            for (unsigned int k = 0; k < p; ++k)
              A(j, k) += J[i][j] * J[i][k];
          }
    }

    /** The Levenberg-Marquardt step of damping @p damping; its largest relative change. */
    Vector<double>
    damped_step(const FullMatrix<double>  &A,
                const Vector<double>      &b,
                const std::vector<double> &theta,
                const unsigned int         p,
                const double               damping,
                double                    &largest)
    {
      FullMatrix<double> M(A);
      for (unsigned int j = 0; j < p; ++j)
        M(j, j) += damping * A(j, j);
      M.gauss_jordan();
      Vector<double> delta(p);
      M.vmult(delta, b);
      largest = 0;
      for (unsigned int j = 0; j < p; ++j)
        largest = std::max(largest, std::abs(delta[j]) / std::abs(theta[j]));
      return delta;
    }

    /** The trial values: @p delta added to @p trial; @p positive stays true if all are positive. */
    void
    add_step(const Vector<double> &delta,
             const unsigned int    p,
             std::vector<double>  &trial,
             bool                 &positive)
    {
      for (unsigned int j = 0; j < p; ++j)
        {
          trial[j] += delta[j];
          positive = positive && trial[j] > 0;
        }
    }

    /** The stage's estimates with standard errors, their correlation and the rms residual. */
    void
    estimate_errors(const std::vector<std::vector<double>> &J,
                    const std::vector<double>              &r,
                    const std::vector<std::string>         &names,
                    const std::vector<double>              &theta,
                    const unsigned int                      n,
                    const unsigned int                      p,
                    ProfileFit::Stage                      &stage)
    {
      // Standard errors: the covariance s^2 (J^T J)^-1, s^2 = |r|^2 / (n - p).
      FullMatrix<double> A(p, p);
      for (unsigned int i = 0; i < n; ++i)
        for (unsigned int j = 0; j < p; ++j)
          for (unsigned int k = 0; k < p; ++k)
            A(j, k) += J[i][j] * J[i][k];
      A.gauss_jordan();
      const double s2 = n > p ? std::pow(norm(r), 2) / (n - p) : 0.0;
      stage.estimates.clear();
      for (unsigned int j = 0; j < p; ++j)
        stage.estimates.push_back({names[j], theta[j], std::sqrt(s2 * A(j, j))});
      stage.correlation  = p == 2 ? A(0, 1) / std::sqrt(A(0, 0) * A(1, 1)) : 0.0;
      stage.rms_residual = norm(r) / std::sqrt(double(n));
    }
  } // namespace

  void
  ProfileFit::fit(const Unknowns                             &unknowns,
                  Model                                      &model,
                  std::vector<double>                        &theta,
                  Stage                                      &stage,
                  const std::function<void(const Iterate &)> &on_iterate) const
  {
    const unsigned int     p = theta.size(), level = model.level.refinements();
    const MeasuredProfile &data         = *unknowns.data;
    const unsigned int     n            = data.position.size();
    const unsigned int     evaluations0 = model.evaluations;
    const auto             failure      = [&](const std::string &what) {
      return ConvergenceFailure("the fit of the " + unknowns.stage + " profile on mesh level " +
                                std::to_string(level) + ": " + what);
    };
    if (!solve(model, unknowns.loads(theta)))
      throw failure("Newton failed at the starting values");
    std::vector<std::vector<double>> J;
    std::vector<double>              r = misfit(deflections(unknowns, model, theta, &J), data, n);
    Iterate                          iterate{unknowns.stage, level, 0, 0, theta, 0};
    const IterateReport              report{
      log, unknowns.stage, unknowns.names, level, p, n, theta, r, iterate, on_iterate};
    report(0, model.evaluations - evaluations0);
    double mu = 0; // Levenberg-Marquardt damping, relative to diag(J^T J)
    for (unsigned int it = 1;; ++it)
      {
        FullMatrix<double> A(p, p);
        Vector<double>     b(p);
        normal_equations(J, r, n, p, A, b);
        double gauss_newton = 0;
        damped_step(A, b, theta, p, 0.0, gauss_newton);
        if (gauss_newton < parameters.tolerance)
          break; // converged: the undamped step changes no value by more
        if (it > parameters.max_iterations)
          throw failure("not converged in " + std::to_string(parameters.max_iterations) +
                        " iterations");
        bool accepted = false;
        for (unsigned int attempt = 0; attempt < 12 && !accepted; ++attempt)
          {
            double               largest  = 0;
            const Vector<double> delta    = damped_step(A, b, theta, p, mu, largest);
            std::vector<double>  trial    = theta;
            bool                 positive = true;
            add_step(delta, p, trial, positive);
            const BlockVector    saved = model.x;
            const ElectrodeLoads loads = model.loads;
            if (positive && solve(model, unknowns.loads(trial)))
              {
                std::vector<std::vector<double>> J_trial;
                const std::vector<double>        r_trial =
                  misfit(deflections(unknowns, model, trial, &J_trial), data, n);
                if (norm(r_trial) <= norm(r))
                  {
                    theta = trial, r = r_trial, J = J_trial;
                    mu       = mu < 1e-6 ? 0.0 : mu / 10;
                    accepted = true;
                    continue;
                  }
              }
            model.x     = saved;
            model.loads = loads;
            mu          = std::max(10 * mu, 1e-3);
          }
        // No step down the residual, even short ones: at its minimum to the
        // precision of the model if the Gauss-Newton step is already small.
        if (!accepted && gauss_newton > 100 * parameters.tolerance)
          throw failure("no step decreases the residual");
        if (!accepted)
          {
            log << "  fit " << unknowns.stage << ": no step decreases the residual; at its "
                << "minimum" << std::endl;
            break;
          }
        report(it, model.evaluations - evaluations0);
        ++stage.iterations;
      }
    stage.evaluations += model.evaluations - evaluations0;

    estimate_errors(J, r, unknowns.names, theta, n, p, stage);
    stage.data  = data;
    stage.model = deflections(unknowns, model, theta, nullptr);
  }

  ProfileFit::Result
  ProfileFit::run(Level                                      *coarse,
                  BlockVector                                &coarse_state,
                  Level                                      &fine,
                  BlockVector                                &fine_state,
                  const std::function<void(const Iterate &)> &on_iterate)
  {
    std::unique_ptr<Model> coarse_model;
    if (coarse)
      coarse_model = std::make_unique<Model>(*coarse, coarse_state, given, scene);
    Model  fine_model(fine, fine_state, given, scene);
    Result result;

    Unknowns gravity;
    gravity.stage      = "gravity";
    gravity.names      = {"rho_g"};
    gravity.data       = &parameters.gravity;
    gravity.base       = given;
    gravity.base.tau_n = gravity.base.tau_t = 0;
    gravity.stretch                         = parameters.stretch;
    std::vector<double> theta{given.rho_g};
    if (parameters.fit_stretch)
      gravity.names.push_back("stretch"), theta.push_back(1.0);
    log << "Fitting rho_g" << (parameters.fit_stretch ? " and the stretch factor" : "")
        << " to the 0 V profile " << parameters.gravity.file << " ("
        << parameters.gravity.position.size() << " points):" << std::endl;
    // A stage: on the coarse mesh, then from its values on the final one.
    const auto stage = [&](const Unknowns &unknowns) {
      Stage done;
      done.name = unknowns.stage;
      if (coarse_model)
        fit(unknowns, *coarse_model, theta, done, on_iterate);
      fit(unknowns, fine_model, theta, done, on_iterate);
      result.stages.push_back(done);
    };
    stage(gravity);
    result.stretch = gravity.stretch_of(theta);

    Unknowns reference;
    reference.stage = "reference";
    reference.names = {"tau_n"};
    if (parameters.fit_tangential)
      reference.names.push_back("tau_t");
    reference.data       = &parameters.reference;
    reference.base       = given;
    reference.base.rho_g = theta[0];
    reference.stretch    = result.stretch;
    theta                = {given.tau_n};
    if (parameters.fit_tangential)
      theta.push_back(given.tau_t);
    log << "Fitting tau_n" << (parameters.fit_tangential ? " and tau_t" : " (kappa held)")
        << " to the reference voltage's profile " << parameters.reference.file << " ("
        << parameters.reference.position.size() << " points), rho_g = " << reference.base.rho_g
        << ":" << std::endl;
    stage(reference);
    result.loads = reference.loads(theta);

    // The coarse state at the final values too (a search starts from it).
    if (coarse_model && !solve(*coarse_model, result.loads))
      throw ConvergenceFailure("Newton failed on the coarse mesh at the fitted loads");
    scene.set_electrode_loads(result.loads);
    fine.system.update_external_force();
    result.newton_iterations =
      fine_model.newton_iterations + (coarse_model ? coarse_model->newton_iterations : 0);
    return result;
  }
} // namespace buckle
