// SPDX-License-Identifier: LGPL-2.1-or-later
#include <buckle/core/atomic_file.h>
#include <buckle/output/run_summary.h>

#include <cmath>
#include <iomanip>
#include <sstream>

namespace buckle
{
  namespace
  {
    /** A small JSON writer: objects and arrays by hand, numbers at full precision. */
    class Json
    {
    public:
      std::string
      text() const
      {
        return out.str();
      }

      Json &
      open(const char bracket)
      {
        separate();
        out << bracket;
        first = true;
        return *this;
      }

      Json &
      close(const char bracket)
      {
        out << bracket;
        first = false;
        return *this;
      }

      Json &
      key(const std::string &name)
      {
        separate();
        quote(name);
        out << ": ";
        first = true; // the value follows without a comma
        return *this;
      }

      Json &
      value(const double x)
      {
        separate();
        if (std::isfinite(x))
          out << std::setprecision(17) << x;
        else
          out << "null";
        return *this;
      }

      Json &
      value(const std::string &s)
      {
        separate();
        quote(s);
        return *this;
      }

      Json &
      value(const bool b)
      {
        separate();
        out << (b ? "true" : "false");
        return *this;
      }

      template <typename T>
      Json &
      entry(const std::string &name, const T &x)
      {
        key(name);
        if constexpr (std::is_same_v<T, bool> || std::is_same_v<T, std::string>)
          return value(x);
        else if constexpr (std::is_convertible_v<T, std::string>)
          return value(std::string(x));
        else
          return value(static_cast<double>(x));
      }

    private:
      void
      separate()
      {
        if (!first)
          out << ", ";
        first = false;
      }

      void
      quote(const std::string &s)
      {
        out << '"';
        for (const char c : s)
          if (c == '"' || c == '\\')
            out << '\\' << c;
          else if (c == '\n')
            out << "\\n";
          else if (static_cast<unsigned char>(c) < 0x20)
            out << ' ';
          else
            out << c;
        out << '"';
      }

      std::ostringstream out;
      bool               first = true;
    };

    void
    write_newton_steps(Json &json, const std::vector<NewtonStep> &steps)
    {
      json.key("newton_steps").open('[');
      for (const auto &s : steps)
        json.open('{')
          .entry("residual", s.residual)
          .entry("step_length", s.step_length)
          .entry("linear_iterations", s.linear_iterations)
          .entry("min_J", s.min_J)
          .entry("seconds", s.seconds)
          .entry("solve_seconds", s.solve_seconds)
          .entry("setup_seconds", s.setup_seconds)
          .entry("assembly_seconds", s.assembly_seconds)
          .entry("line_search_seconds", s.line_search_seconds)
          .entry("evaluations", s.evaluations)
          .entry("jacobian_evaluations", s.jacobians)
          .entry("linear_tolerance", s.linear_tolerance)
          .close('}');
      json.close(']');
    }

    /** The "meshes" array: each mesh, its linear solver and Newton steps. */
    void
    write_meshes(Json &json, const std::vector<RunSummary::Mesh> &meshes)
    {
      json.key("meshes").open('[');
      for (const auto &m : meshes)
        {
          json.open('{').entry("level", m.level).entry("dofs", m.n_dofs).entry("cells", m.n_cells);
          json.entry("linear_solver", m.linear_solver)
            .entry("solver_reason", m.solver_reason)
            .entry("solver_fallback", m.fallback);
          write_newton_steps(json, m.newton_steps);
          json.close('}');
        }
      json.close(']');
    }

    void
    write_solution(Json &json, const SolutionRecord &r)
    {
      json.open('{')
        .entry("id", r.id)
        .entry("energy", r.energy.total())
        .entry("strain_energy", r.energy.strain)
        .entry("gravity_potential", r.energy.gravity)
        .entry("traction_potential", r.energy.traction)
        .entry("central_deflection", r.central_deflection)
        .entry("max_deflection", r.max_deflection)
        .entry("newton_iterations", r.newton_iterations)
        .entry("residual", r.residual)
        .entry("found_by", r.found_by)
        .entry("shift", r.shift);
      if (r.ripples >= 0)
        json.entry("ripples", r.ripples)
          .entry("wavelength", r.wavelength)
          .entry("ripple_amplitude", r.ripple_amplitude);
      if (r.index >= 0)
        {
          json.entry("index", r.index).key("eigenvalues").open('[');
          for (const double lambda : r.eigenvalues)
            json.value(lambda);
          json.close(']').key("eigenvalue_residuals").open('[');
          for (const double e : r.eigenvalue_residuals)
            json.value(e);
          json.close(']');
        }
      json.entry("minimum_energy", r.minimum_energy).close('}');
    }

    void
    write_search(Json &json, const SearchStatistics &search)
    {
      json.key("search")
        .open('{')
        .entry("same", search.same)
        .entry("equivalent", search.equivalent)
        .entry("not_finished", search.not_finished)
        .entry("time_limited", search.sweep.time_limited)
        .key("deflated_solves")
        .open('[');
      for (const auto &s : search.sweep.solves)
        json.open('{')
          .entry("shift", s.shift)
          .entry("iterations", s.iterations)
          .entry("residual", s.residual)
          .entry("outcome", s.outcome)
          .entry("seconds", s.seconds)
          .entry("replayed", s.replayed)
          .entry("earlier_jacobians", s.earlier_jacobians)
          .close('}');
      json.close(']').close('}');
    }

    void
    write_branches(Json &json, const BranchResult &branches)
    {
      json.key("branches")
        .open('{')
        .entry("followed", branches.n_branches)
        .entry("points", branches.points.size())
        .key("special_points")
        .open('[');
      for (const auto &p : branches.special_points)
        json.open('{')
          .entry("type", p.type)
          .entry("branch", p.branch)
          .entry("parameter", p.parameter)
          .entry("parameter_low", std::min(p.parameter_bracket.first, p.parameter_bracket.second))
          .entry("parameter_high", std::max(p.parameter_bracket.first, p.parameter_bracket.second))
          .entry("index_before", p.index_before)
          .entry("index_after", p.index_after)
          .entry("wavenumber", p.wavenumber)
          .entry("wavelength", p.wavelength)
          .entry("located", p.located)
          .close('}');
      json.close(']').key("crossings").open('[');
      for (const auto &c : branches.crossings)
        json.open('{').entry("branch", c.branch).entry("energy", c.energy).close('}');
      json.close(']').close('}');
    }

    void
    write_voltage_series(Json &json, const std::vector<RunSummary::Voltage> &voltage_series)
    {
      json.key("voltage_series").open('[');
      for (const auto &v : voltage_series)
        {
          json.open('{')
            .entry("voltage", v.point.voltage)
            .entry("tau_n", v.point.tau_n)
            .entry("tau_t", v.point.tau_t)
            .entry("thickness", v.point.thickness)
            .entry("iterations", v.point.iterations)
            .entry("newton_iterations", v.point.newton_iterations)
            .entry("switches", v.point.switches)
            .key("solution");
          write_solution(json, v.measures);
          json.close('}');
        }
      json.close(']');
    }

    void
    write_wavenumber_selection(Json &json, const RunSummary::WavenumberSelection &selection)
    {
      json.key("wavenumber_selection")
        .open('{')
        .entry("critical_wavenumber", selection.critical_wavenumber)
        .entry("onset", selection.onset)
        .entry("load", selection.load)
        .entry("selected_k", selection.selected < 0 ? 0u : selection.rows[selection.selected].k)
        .key("rows")
        .open('[');
      for (const auto &r : selection.rows)
        json.open('{')
          .entry("k", r.k)
          .entry("wavelength", r.wavelength)
          .entry("onset", r.onset)
          .entry("bifurcation_wavenumber", r.bifurcation_wavenumber)
          .entry("energy_axisymmetric", r.energy_axisymmetric)
          .entry("energy", r.energy)
          .entry("gain", r.gain)
          .entry("ripple_amplitude", r.ripple_amplitude)
          .entry("index", r.index)
          .entry("crossings", r.crossings)
          .entry("status", r.status)
          .entry("branch", r.branch_notes)
          .entry("dofs", r.dofs)
          .entry("wall_time", r.wall_time)
          .entry("selected", r.selected)
          .close('}');
      json.close(']').close('}');
    }

    void
    write_fit(Json &json, const FitResult &fit)
    {
      json.key("fit").open('{').entry("stretch_factor", fit.stretch);
      json.entry("newton_iterations", fit.newton_iterations).key("stages").open('[');
      for (const auto &stage : fit.stages)
        {
          json.open('{')
            .entry("name", stage.name)
            .entry("profile", stage.data.file)
            .entry("points", stage.data.position.size())
            .entry("rms_residual", stage.rms_residual)
            .entry("correlation", stage.correlation)
            .entry("iterations", stage.iterations)
            .entry("evaluations", stage.evaluations)
            .key("estimates")
            .open('{');
          for (const auto &e : stage.estimates)
            json.key(e.name)
              .open('{')
              .entry("value", e.value)
              .entry("standard_error", e.standard_error)
              .close('}');
          json.close('}').close('}');
        }
      json.close(']')
        .entry("kappa", fit.loads.kappa)
        .entry("fringe_width", fit.loads.fringe_width)
        .close('}');
    }
    void
    write_thresholds(Json &json, const std::vector<ThresholdRow> &rows)
    {
      json.key("prestretch_thresholds").open('[');
      for (const auto &r : rows)
        json.open('{')
          .entry("lambda_p", r.lambda)
          .entry("primary", r.primary)
          .entry("tau_c", r.tau_c)
          .entry("V_c", r.V_c)
          .entry("D_c", r.D_c)
          .entry("w_c", r.w_c)
          .entry("tau_w", r.tau_w)
          .entry("V_w", r.V_w)
          .entry("D_w", r.D_w)
          .entry("m_w", r.m_w)
          .entry("status", r.status)
          .entry("wall_time", r.wall_time)
          .close('}');
      json.close(']');
    }

  } // namespace

  void
  RunSummary::write_json(const std::string &path) const
  {
    Json json;
    json.open('{')
      .entry("exit_reason", exit_reason)
      .entry("scene", scene)
      .entry("model", model)
      .entry("domain", domain)
      .entry("full_disc_factor", full_disc_factor);
    json.key("prestretch").open('[');
    for (const double lambda : prestretch)
      json.value(lambda);
    json.close(']')
      .entry("back_end", back_end)
      .entry("linear_solver", linear_solver)
      .entry("ranks", n_ranks)
      .entry("dofs", n_dofs)
      .entry("cells", n_cells)
      .entry("load_steps", load_steps)
      .entry("newton_iterations", newton_iterations)
      .entry("final_mesh_newton_iterations", fine_newton_iterations)
      .entry("wall_time", wall_time)
      .entry("peak_memory_per_rank_mib", peak_memory_mib);
    json.key("load_path").open('[');
    for (const auto &s : load_path)
      json.open('{')
        .entry("step", s.step)
        .entry("load", s.load)
        .entry("converged", s.converged)
        .entry("newton_iterations", s.newton_iterations)
        .entry("residual", s.residual)
        .close('}');
    json.close(']');
    write_meshes(json, meshes);
    if (!solutions.empty())
      {
        json.key("solution");
        write_solution(json, solution);
      }
    json.key("solutions").open('[');
    for (const auto &r : solutions)
      write_solution(json, r);
    json.close(']');
    if (errors)
      json.key("errors")
        .open('{')
        .entry("u_L2", errors->u_L2)
        .entry("u_H1", errors->u_H1)
        .entry("p_L2", errors->p_L2)
        .close('}');
    if (search)
      write_search(json, *search);
    if (!fourier_modes.empty())
      {
        json.key("fourier_modes").open('[');
        for (const auto &m : fourier_modes)
          {
            json.open('{')
              .entry("wavenumber", m.wavenumber)
              .entry("weight", m.weight)
              .entry("index", m.index)
              .key("eigenvalues")
              .open('[');
            for (const double lambda : m.eigenvalues)
              json.value(lambda);
            json.close(']').close('}');
          }
        json.close(']');
      }
    if (branches)
      write_branches(json, *branches);
    if (!voltage_series.empty())
      write_voltage_series(json, voltage_series);
    if (fit)
      write_fit(json, *fit);
    if (wavenumber_selection)
      write_wavenumber_selection(json, *wavenumber_selection);
    if (!thresholds.empty())
      write_thresholds(json, thresholds);
    json.key("timings").open('{');
    for (const auto &[section, seconds] : timings)
      json.entry(section, seconds);
    json.close('}').close('}');
    write_atomically(path, json.text() + "\n");
  }
} // namespace buckle
