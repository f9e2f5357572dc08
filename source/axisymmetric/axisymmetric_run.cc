// SPDX-License-Identifier: LGPL-2.1-or-later
#include <buckle/axisymmetric/axisymmetric_branch.h>
#include <buckle/axisymmetric/axisymmetric_run.h>
#include <buckle/axisymmetric/axisymmetric_system.h>
#include <buckle/core/electrode_loads.h>
#include <buckle/scenes/circular_scene.h>

#include <algorithm>
#include <iomanip>
#include <sstream>

namespace buckle
{
  using namespace dealii;

  AxisymmetricRun::AxisymmetricRun(CircularScene                      &scene,
                                   const MooneyRivlin                 &material,
                                   const Configuration                &config,
                                   const FourierStability::Parameters &fourier,
                                   const NewtonSolver                 &newton,
                                   const ConditionalOStream           &log)
    : scene(scene)
    , material(material)
    , config(config)
    , fourier(fourier)
    , newton(newton)
    , log(log)
  {}

  SolutionRecord
  AxisymmetricRun::measure(const AxisymmetricSystem &system, const BlockVector &x) const
  {
    SolutionRecord r;
    r.energy             = system.energy(x, 1.0);
    r.central_deflection = system.point_value(x, 0, 0.5 * ElectrodeLoads::thickness, 1);
    r.max_deflection     = system.max_deflection(x);
    std::vector<Point<3>> ripple_points;
    double                ripple_length = 0;
    if (scene.ripple_path(1, ripple_points, ripple_length))
      r.ripples = 0; // an axisymmetric state has none
    return r;
  }

  BlockVector
  AxisymmetricRun::follow_load_path(AxisymmetricSystem &system,
                                    OutputWriter       &writer,
                                    RunSummary         &summary,
                                    double             &residual) const
  {
    system.setup(config.discretisation.global_refinements);
    log << "  axisymmetric model: meridian mesh " << system.n_cells() << " cells (level "
        << config.discretisation.global_refinements << "), " << system.n_dofs() << " DoFs (Q"
        << config.discretisation.degree << "-Q" << config.discretisation.degree - 1
        << "), direct solver (UMFPACK) on every rank; Pi is that of the full disc" << std::endl;
    RunSummary::Mesh mesh;
    mesh.level   = config.discretisation.global_refinements;
    mesh.n_dofs  = system.n_dofs();
    mesh.n_cells = system.n_cells();
    summary.meshes.push_back(mesh);

    const LoadPath    path(config.load_path, newton, log);
    const BlockVector reference = system.reference_state(scene.prestretch().pressure(material));
    BlockVector       state     = reference;
    double            last_load = 0;
    log << "Load path on the meridian mesh:" << std::endl;
    const NewtonResult result =
      path.run(system, reference, state, last_load, [&](const LoadStep &s) {
        summary.load_path.push_back(s);
        writer.write_load_path(summary.load_path);
      });
    summary.load_steps             = summary.load_path.size();
    summary.newton_iterations      = result.iterations;
    summary.fine_newton_iterations = result.iterations;
    summary.n_dofs                 = system.n_dofs();
    summary.n_cells                = system.n_cells();
    log << "  reached full load in " << summary.load_steps << " load steps, " << result.iterations
        << " Newton iterations" << std::endl;
    residual = result.residual;
    return state;
  }

  void
  AxisymmetricRun::run(OutputWriter &writer, TimerOutput &timer, RunSummary &summary) const
  {
    summary.domain           = scene.domain_label();
    summary.full_disc_factor = 1; // the meridian's Pi is that of the full disc
    AxisymmetricSystem system(scene, material, config.discretisation.degree, timer);
    double             residual = 0;
    const BlockVector  state    = follow_load_path(system, writer, summary, residual);
    SolutionRecord     first    = measure(system, state);
    first.newton_iterations     = summary.newton_iterations;
    first.residual              = residual;
    first.found_by              = "load path (axisymmetric)";
    std::unique_ptr<FourierStability> analysis;
    if (config.stability.enabled)
      {
        analysis = std::make_unique<FourierStability>(system,
                                                      material,
                                                      config.stability,
                                                      fourier,
                                                      scene.simulated_domain(),
                                                      log,
                                                      scene.symmetry_order());
        analyse(*analysis, state, first, true, writer, summary);
      }
    else
      log << "  stability: not analysed (Stability/Enabled = false)" << std::endl;
    first.minimum_energy = true;
    summary.solutions    = {first};
    summary.solution     = first;
    writer.write_solution_table(summary.solutions);
    writer.write_profile("profile-0000.csv", system.midline_profile(state));
    if (writer.writes_vtu())
      writer.write_file("meridian_0000.vtu", system.vtu(state));
    if (config.branches.enabled)
      follow_branch(system, state, writer, summary);
    if (config.voltage.enabled())
      run_voltage_series(system, analysis.get(), state, writer, summary);
  }

  void
  AxisymmetricRun::analyse(const FourierStability &analysis,
                           const BlockVector      &x,
                           SolutionRecord         &record,
                           const bool              table,
                           OutputWriter           &writer,
                           RunSummary             &summary) const
  {
    const FourierStability::Result result = analysis.analyse(x);
    record.index                          = result.domain.index;
    record.eigenvalues                    = result.domain.eigenvalues;
    record.eigenvalue_residuals           = result.domain.residuals;
    if (!table)
      return;
    summary.fourier_modes = result.modes;
    std::ostringstream csv;
    csv << "wavenumber,weight,index,negative_pivots,pressure_unknowns,eigenvalues\n";
    for (const auto &m : result.modes)
      {
        csv << m.wavenumber << ',' << m.weight << ',' << m.index << ',' << m.negative_pivots << ','
            << m.pressure_unknowns << ',' << std::setprecision(10);
        for (unsigned int k = 0; k < m.eigenvalues.size(); ++k)
          csv << (k > 0 ? " " : "") << m.eigenvalues[k];
        csv << '\n';
      }
    writer.write_file("fourier_spectrum.csv", csv.str());
  }

  void
  AxisymmetricRun::follow_branch(AxisymmetricSystem &system,
                                 const BlockVector  &first,
                                 OutputWriter       &writer,
                                 RunSummary         &summary) const
  {
    // Always analysed along the branch, with an eigenvalue per mode at least
    // (the crossing one names the critical wavenumber).
    Stability::Parameters stability = config.stability;
    stability.enabled               = true;
    stability.n_eigenvalues         = std::max(1u, stability.n_eigenvalues);
    const FourierStability analysis(
      system, material, stability, fourier, scene.simulated_domain(), log, scene.symmetry_order());
    const BranchFollower::Parameters &parameters = config.branches;
    const bool                        factor     = parameters.parameter == "load factor";
    std::unique_ptr<LoadParameter>    parameter;
    if (!factor)
      parameter = std::make_unique<LoadParameter>(parameters.parameter, scene, config.loads);
    const double         start = factor ? 1.0 : parameter->given_value();
    AxisymmetricBranch   problem(system, scene, parameter.get(), analysis, config.newton);
    const BranchFollower follower(parameters, log);
    log << "Following the axisymmetric branch in " << parameters.parameter << " from " << start
        << " within [" << parameters.minimum << ", " << parameters.maximum << "]:" << std::endl;
    std::string            table = BranchFollower::csv_header(parameters.parameter);
    BranchFollower::Result result =
      follower.run(problem, first, start, [&](const BranchFollower::Point &p, const BlockVector &) {
        table += BranchFollower::csv_row(p);
        writer.write_file("branches.csv", table);
      });
    if (parameter)
      parameter->set(start, system);
    summary.branches = std::move(result);
  }

  void
  AxisymmetricRun::run_voltage_series(AxisymmetricSystem     &system,
                                      const FourierStability *analysis,
                                      const BlockVector      &first,
                                      OutputWriter           &writer,
                                      RunSummary             &summary) const
  {
    std::string table    = VoltageSeries::csv_header();
    const auto  on_point = [&](const VoltageSeries::Point &p, const BlockVector &x) {
      SolutionRecord r    = measure(system, x);
      r.id                = summary.voltage_series.size();
      r.newton_iterations = p.newton_iterations;
      r.found_by          = "voltage " + Utilities::to_string(p.voltage);
      if (analysis)
        analyse(*analysis, x, r, false, writer, summary);
      summary.voltage_series.push_back({p, r});
      std::ostringstream number;
      number << std::setw(4) << std::setfill('0') << r.id;
      writer.write_profile("profile-voltage-" + number.str() + ".csv", system.midline_profile(x));
      if (writer.writes_vtu())
        writer.write_file("meridian-voltage_" + number.str() + ".vtu", system.vtu(x));
      table += VoltageSeries::csv_row(p, r);
      writer.write_file("voltage_series.csv", table);
      log << VoltageSeries::describe(p, r) << std::endl;
    };
    VoltageSeries series(
      config.voltage,
      system,
      [&](const BlockVector &x) { return system.thickness(x); },
      scene,
      config.loads,
      newton,
      log);
    series.run(first, on_point);
  }
} // namespace buckle
