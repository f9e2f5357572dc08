// SPDX-License-Identifier: LGPL-2.1-or-later
#include <buckle/app/driver.h>
#include <buckle/app/threshold_study.h>
#include <buckle/app/wavenumber_study.h>
#include <buckle/output/run_report.h>
#include <buckle/run/run_context.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/utilities.h>

namespace buckle
{
  using namespace dealii;

  Driver::Driver(MPI_Comm comm, ParameterHandler &prm, std::ostream &log)
    : configuration(prm, comm)
    , comm(comm)
    , prm(prm)
    , pcout(log, Utilities::MPI::this_mpi_process(comm) == 0)
  {}

  RunSummary
  Driver::run()
  {
    Configuration &config = configuration;
    config.check();
    Timer wall;
    if (config.prestretch_thresholds.enabled)
      {
        TimerOutput none(pcout, TimerOutput::never, TimerOutput::wall_times);
        RunSummary  summary   = ThresholdStudy(config, pcout).run();
        summary.linear_solver = "direct (axisymmetric model)";
        complete_summary(summary, none, wall.wall_time());
        return summary;
      }
    if (config.wavenumber_selection.enabled)
      {
        TimerOutput none(pcout, TimerOutput::never, TimerOutput::wall_times);
        RunSummary  summary   = WavenumberStudy(config, pcout).run();
        summary.linear_solver = config.model().linear_solver(config);
        complete_summary(summary, none, wall.wall_time());
        return summary;
      }
    TimerOutput timer(pcout, TimerOutput::summary, TimerOutput::wall_times);
    RunSummary  summary;
    summary.scene         = config.run.scene;
    summary.model         = config.run.model;
    summary.linear_solver = config.model().linear_solver(config);
    summary.n_ranks       = Utilities::MPI::n_mpi_processes(comm);
    for (unsigned int d = 0; d < 3; ++d)
      summary.prestretch[d] = config.scene().prestretch().stretch(d);
#ifdef BUCKLE_USE_PETSC
    summary.back_end = "PETSc";
#else
    summary.back_end = "Trilinos";
#endif

    const MooneyRivlin material(config.material);
    report_setup(material);
    OutputWriter writer(config.output, comm, config.run.output_directory);
    writer.start(prm);
    const NewtonSolver newton(config.newton, pcout);
    RunContext         context{comm, pcout, timer, writer, summary, material, newton};
    try
      {
        config.model().run(config, context);
      }
    catch (const ConvergenceFailure &e)
      {
        summary.exit_reason = std::string("failed: ") + e.what();
        complete_summary(summary, timer, wall.wall_time());
        throw;
      }
    complete_summary(summary, timer, wall.wall_time());
    report_results(summary, pcout);
    return summary;
  }

  void
  Driver::report_setup(const MooneyRivlin &material) const
  {
    const Configuration &config = configuration;
    pcout << "buckle: scene '" << config.run.scene << "' on "
          << Utilities::MPI::n_mpi_processes(comm) << " MPI rank(s)\n"
          << "  " << config.scene().description() << "\n"
          << "  material: c1 = " << config.material.c1 << ", c2 = " << config.material.c2 << "\n  "
          << config.scene().prestretch().description() << " (pressure "
          << config.scene().prestretch().pressure(material) << ")\n";
    if (const ElectrodeLoads *electrode_loads = config.scene().electrode_loads())
      pcout << "  loads: " << electrode_loads->summary() << "\n";
    pcout << "  model: " << config.run.model
          << "\n  linear solver: " << config.model().linear_solver(config)
          << "\n  output: " << config.run.output_directory << std::endl;
  }

  void
  Driver::complete_summary(RunSummary        &summary,
                           const TimerOutput &timer,
                           const double       wall_time) const
  {
    Utilities::System::MemoryStats stats;
    Utilities::System::get_memory_stats(stats);
    summary.peak_memory_mib = Utilities::MPI::max(stats.VmHWM / 1024.0, comm);
    summary.timings         = timer.get_summary_data(TimerOutput::total_wall_time);
    summary.wall_time       = wall_time;
    if (Utilities::MPI::this_mpi_process(comm) == 0)
      summary.write_json(configuration.run.output_directory + "/summary.json");
  }
} // namespace buckle
