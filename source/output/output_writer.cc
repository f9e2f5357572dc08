// SPDX-License-Identifier: LGPL-2.1-or-later
#include <buckle/core/atomic_file.h>
#include <buckle/core/parameter_tools.h>
#include <buckle/core/scene.h>
#include <buckle/output/output_writer.h>

#include <deal.II/base/mpi.h>
#include <deal.II/numerics/data_out.h>
#include <deal.II/numerics/data_postprocessor.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

namespace buckle
{
  using namespace dealii;

  namespace
  {
    /** det(F_p + Grad w) at every output point (w the displacement from the prestretched state). */
    class JacobianDeterminant : public DataPostprocessorScalar<3>
    {
    public:
      explicit JacobianDeterminant(const Prestretch &stretch)
        : DataPostprocessorScalar<3>("J", update_gradients)
        , F_p(unit_symmetric_tensor<3>() + stretch.displacement_gradient())
      {}

      void
      evaluate_vector_field(const DataPostprocessorInputs::Vector<3> &inputs,
                            std::vector<Vector<double>>              &computed) const override
      {
        for (unsigned int q = 0; q < inputs.solution_gradients.size(); ++q)
          {
            Tensor<2, 3> F = F_p;
            for (unsigned int d = 0; d < 3; ++d)
              F[d] += inputs.solution_gradients[q][d];
            computed[q](0) = determinant(F);
          }
      }

    private:
      const Tensor<2, 3> F_p;
    };

    /**
     * u_p + w, the displacement from the stress-free reference (the mesh's
     * coordinates) to the current shape, for a prestretched sheet: warped
     * by it, the mesh shows the sheet as it is.
     */
    class TotalDisplacement : public DataPostprocessorVector<3>
    {
    public:
      explicit TotalDisplacement(const Prestretch &stretch)
        : DataPostprocessorVector<3>("total_displacement", update_values | update_quadrature_points)
        , stretch(stretch)
      {}

      void
      evaluate_vector_field(const DataPostprocessorInputs::Vector<3> &inputs,
                            std::vector<Vector<double>>              &computed) const override
      {
        for (unsigned int q = 0; q < inputs.solution_values.size(); ++q)
          {
            const Tensor<1, 3> u_p = stretch.displacement(inputs.evaluation_points[q]);
            for (unsigned int d = 0; d < 3; ++d)
              computed[q](d) = inputs.solution_values[q](d) + u_p[d];
          }
      }

    private:
      const Prestretch &stretch;
    };

    /** @p x as CSV text; a non-finite value is left empty (a missing value). */
    std::string
    csv(const double x)
    {
      if (!std::isfinite(x))
        return std::string();
      std::ostringstream s;
      s << std::setprecision(12) << x;
      return s.str();
    }

    /** @p text as one CSV field: quoted (quotes doubled) if it holds a comma or a quote. */
    std::string
    csv(const std::string &text)
    {
      if (text.find_first_of(",\"\n") == std::string::npos)
        return text;
      std::string quoted = "\"";
      for (const char c : text)
        quoted += (c == '"' ? std::string("\"\"") : std::string(1, c));
      return quoted + '"';
    }

    /** Throw ConvergenceFailure on every rank if any rank holds @p bad. */
    void
    refuse_if(const bool bad, MPI_Comm comm, const std::string &what)
    {
      if (Utilities::MPI::max(bad ? 1 : 0, comm) > 0)
        throw ConvergenceFailure("refusing to write " + what +
                                 ": it holds non-finite values (NaN or inf)");
    }
  } // namespace

  /** The defaults: those the entries declare. */
  OutputWriter::Parameters::Parameters()
  {
    ParameterTools::take_defaults(*this);
  }

  void
  OutputWriter::Parameters::add_parameters(ParameterHandler &prm)
  {
    ParameterTools::Section section(prm, "Output");
    section.add("Write VTU",
                write_vtu,
                "true",
                Patterns::Bool(),
                "Write each solution as PVTU/VTU (one file per rank) listed in "
                "solutions.pvd, for ParaView.");
  }


  OutputWriter::OutputWriter(const Parameters  &parameters,
                             MPI_Comm           comm,
                             const std::string &directory)
    : parameters(parameters)
    , comm(comm)
    , dir(directory)
  {}

  void
  OutputWriter::write_file(const std::string &filename, const std::string &content) const
  {
    if (Utilities::MPI::this_mpi_process(comm) != 0)
      return;
    write_atomically(dir + "/" + filename, [&](std::ostream &out) { out << content; });
  }

  void
  OutputWriter::start(const ParameterHandler &prm) const
  {
    if (Utilities::MPI::this_mpi_process(comm) == 0)
      std::filesystem::create_directories(dir);
    MPI_Barrier(comm);
    std::ostringstream s;
    prm.print_parameters(s, ParameterHandler::PRM);
    write_file("parameters.prm", s.str());
  }

  void
  OutputWriter::write_load_path(const std::vector<LoadStep> &steps) const
  {
    std::ostringstream s;
    s << "step,load_factor,converged,newton_iterations,residual\n";
    for (const auto &st : steps)
      s << st.step << ',' << csv(st.load) << ',' << (st.converged ? 1 : 0) << ','
        << st.newton_iterations << ',' << csv(st.residual) << '\n';
    write_file("load_path.csv", s.str());
  }

  void
  OutputWriter::write_solution(const Problem     &problem,
                               const BlockVector &ghosted,
                               const std::string &name,
                               const unsigned int number,
                               const bool         list_in_pvd)
  {
    if (!parameters.write_vtu)
      return;
    bool bad = false;
    for (const auto i : ghosted.locally_owned_elements())
      bad = bad || !std::isfinite(ghosted(i));
    refuse_if(bad, comm, name + " " + std::to_string(number));
    std::vector<std::string> names = {"displacement", "displacement", "displacement", "pressure"};
    std::vector<DataComponentInterpretation::DataComponentInterpretation> kinds(
      3, DataComponentInterpretation::component_is_part_of_vector);
    kinds.push_back(DataComponentInterpretation::component_is_scalar);

    Vector<float> region(problem.triangulation.n_active_cells());
    Vector<float> rank(problem.triangulation.n_active_cells());
    for (const auto &cell : problem.triangulation.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          Point<3> c                        = cell->center();
          region[cell->active_cell_index()] = problem.scene.region(c);
          rank[cell->active_cell_index()]   = cell->subdomain_id();
        }

    const Prestretch         &stretch = problem.scene.prestretch();
    const JacobianDeterminant J(stretch);
    const TotalDisplacement   total(stretch);
    DataOut<3>                data_out;
    DataOutBase::VtkFlags     flags;
    flags.write_higher_order_cells = true;
    data_out.set_flags(flags);
    data_out.attach_dof_handler(problem.dof_handler);
    data_out.add_data_vector(ghosted, names, DataOut<3>::type_dof_data, kinds);
    data_out.add_data_vector(ghosted, J);
    // A state's shape from the stress-free mesh (an eigenmode is a direction, not a state).
    if (!stretch.is_identity() && name.rfind("mode", 0) != 0)
      data_out.add_data_vector(ghosted, total);
    data_out.add_data_vector(region, "region", DataOut<3>::type_cell_data);
    data_out.add_data_vector(rank, "rank", DataOut<3>::type_cell_data);
    data_out.build_patches(problem.mapping, problem.fe.degree);

    // One piece a rank and a PVTU record, named as DataOut's
    // write_vtu_with_pvtu_record names them, each written under a temporary
    // name and renamed, so that a run stopped while writing never leaves a
    // half-written file; the record is renamed after every piece.
    const unsigned int n_ranks    = Utilities::MPI::n_mpi_processes(comm);
    const unsigned int this_rank  = Utilities::MPI::this_mpi_process(comm);
    const std::string  base       = name + "_" + Utilities::int_to_string(number, 4);
    auto               piece_name = [&](const unsigned int r) {
      return base + "." +
             Utilities::int_to_string(r, Utilities::needed_digits(std::max(0, int(n_ranks) - 1))) +
             ".vtu";
    };
    write_atomically(dir + "/" + piece_name(this_rank),
                     [&](std::ostream &out) { data_out.write_vtu(out); });
    MPI_Barrier(comm);
    const std::string pvtu = base + ".pvtu";
    if (this_rank == 0)
      {
        std::vector<std::string> pieces;
        for (unsigned int r = 0; r < n_ranks; ++r)
          pieces.push_back(piece_name(r));
        write_atomically(dir + "/" + pvtu,
                         [&](std::ostream &out) { data_out.write_pvtu_record(out, pieces); });
      }
    if (!list_in_pvd)
      return;
    pvd_records.emplace_back(pvd_records.size(), pvtu);
    if (this_rank == 0)
      {
        std::ostringstream s;
        DataOutBase::write_pvd_record(s, pvd_records);
        write_file("solutions.pvd", s.str());
      }
  }

  void
  OutputWriter::write_profile(const std::string               &name,
                              const std::vector<ProfilePoint> &profile) const
  {
    bool bad = false;
    for (const auto &p : profile)
      bad = bad || !std::isfinite(p.coordinate) || !std::isfinite(p.deformed.norm());
    refuse_if(bad, comm, name);
    std::ostringstream s;
    s << "reference_coordinate,x,y,z\n" << std::setprecision(12);
    for (const auto &p : profile)
      s << p.coordinate << ',' << p.deformed[0] << ',' << p.deformed[1] << ',' << p.deformed[2]
        << '\n';
    write_file(name, s.str());
  }

  void
  OutputWriter::write_solution_table(const std::vector<SolutionRecord> &records) const
  {
    std::ostringstream s;
    s << "id,energy,strain_energy,gravity_potential,traction_potential,central_deflection,"
         "max_deflection,newton_iterations,residual,found_by,alpha,ripples,wavelength,"
         "ripple_amplitude,minimum_energy,index,smallest_eigenvalue\n";
    for (const auto &r : records)
      s << r.id << ',' << csv(r.energy.total()) << ',' << csv(r.energy.strain) << ','
        << csv(r.energy.gravity) << ',' << csv(r.energy.traction) << ','
        << csv(r.central_deflection) << ',' << csv(r.max_deflection) << ',' << r.newton_iterations
        << ',' << csv(r.residual) << ',' << csv(r.found_by) << ',' << csv(r.shift) << ','
        << (r.ripples < 0 ? std::string() : std::to_string(r.ripples)) << ','
        << (r.ripples < 0 ? std::string() : csv(r.wavelength)) << ','
        << (r.ripples < 0 ? std::string() : csv(r.ripple_amplitude)) << ','
        << (r.minimum_energy ? 1 : 0) << ','
        << (r.index < 0 ? std::string() : std::to_string(r.index)) << ','
        << (r.eigenvalues.empty() ? std::string() : csv(r.eigenvalues.front())) << '\n';
    write_file("solutions.csv", s.str());
  }
} // namespace buckle
