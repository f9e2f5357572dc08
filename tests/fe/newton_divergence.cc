// SPDX-License-Identifier: LGPL-2.1-or-later
// Failure is clean (issue 5). First, Newton's method on small model systems
// that go wrong in each way a real one can: every trial state has a
// non-finite residual; every step long enough to count makes det F <= 0; the
// direction makes |R| grow at every step length; the linear solve returns NaN
// or throws; the iteration is too slow for the limit. Each solve must fail
// (never converge), keep the last admissible state and name the cause and the
// iteration. Second, the output writer given a state, a profile and a table
// with NaN in them: it refuses the first two (ConvergenceFailure, nothing
// written) and leaves the non-finite table cell empty. Third, the program on
// a small disc whose load it cannot reach: exit status 1, a message naming
// the load step and the iteration, the last converged state written, and no
// NaN or inf in any file it wrote.
#include "test_tools.h"

#include <buckle/core/electrode_loads.h>
#include <buckle/core/scene.h>
#include <buckle/fe/newton_solver.h>
#include <buckle/output/output_writer.h>

#include <deal.II/base/index_set.h>

#include <boost/property_tree/json_parser.hpp>
#include <boost/property_tree/ptree.hpp>

#include <sys/wait.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <regex>

namespace
{
  using buckle::BlockVector;
  using buckle::NonlinearSystem;

  /**
   * A model system in one unknown u (block 0; block 1 is a pressure that
   * plays no part): R(u), R'(u), det F(u) given as functions, and a linear
   * solve that can be made to misbehave.
   */
  class ModelSystem : public NonlinearSystem
  {
  public:
    std::function<double(double)> residual   = [](double u) { return u - 1; };
    std::function<double(double)> derivative = [](double) { return 1.0; };
    std::function<double(double)> det_F      = [](double) { return 1.0; };
    enum class Solve
    {
      newton,
      wrong_sign,
      nan,
      throws
    } solve = Solve::newton;

    Evaluation
    evaluate(const BlockVector &x, double, bool) override
    {
      u_last = x.block(0)[0];
      Evaluation e;
      e.residual_norm = std::abs(residual(u_last));
      e.min_J         = det_F(u_last);
      e.admissible    = std::isfinite(e.residual_norm) && e.min_J > 0;
      return e;
    }

    unsigned int
    solve_for_update(BlockVector &dx) override
    {
      double d = -residual(u_last) / derivative(u_last);
      if (solve == Solve::wrong_sign)
        d = -d;
      if (solve == Solve::nan)
        d = std::numeric_limits<double>::quiet_NaN();
      if (solve == Solve::throws)
        AssertThrow(false, dealii::ExcMessage("numeric factorisation failed (singular Jacobian?)"));
      dx             = 0;
      dx.block(0)[0] = d;
      dx.compress(dealii::VectorOperation::insert);
      return 1;
    }

    unsigned int
    solve_linear(const BlockVector &, BlockVector &) override
    {
      return 0;
    }

    double
    load_scale(double) const override
    {
      return 1;
    }

  private:
    double u_last = 0;
  };

  void
  check(const std::string &name, ModelSystem &system, const unsigned int max_iterations = 30)
  {
    buckle::NewtonSolver::Parameters parameters;
    parameters.max_iterations = max_iterations;
    const dealii::ConditionalOStream silent(std::cout, false);
    const buckle::NewtonSolver       newton(parameters, silent);

    BlockVector x(std::vector<dealii::IndexSet>{dealii::complete_index_set(1),
                                                dealii::complete_index_set(1)},
                  MPI_COMM_WORLD);
    x                            = 0;
    const buckle::NewtonResult r = newton.solve(system, x, 1.0);
    const double               u = x.block(0)[0];
    const bool admissible        = std::isfinite(system.residual(u)) && system.det_F(u) > 0;
    // The reason with the values of |R| and det F replaced by '#' (they
    // are not what this test is about).
    const std::string reason =
      std::regex_replace(r.reason, std::regex(R"(-?[0-9]\.[0-9]+e[-+][0-9]+)"), "#");
    buckle_test::output() << name << ": converged " << r.converged << ", iterations "
                          << r.iterations << ", last state admissible " << admissible
                          << (r.converged ? "" : "\n  " + reason) << std::endl;
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);

  {
    ModelSystem s; // finite only at the start
    s.residual = [](double u) { return u == 0 ? -1.0 : std::numeric_limits<double>::quiet_NaN(); };
    check("non-finite residual", s);
  }
  {
    ModelSystem s; // det F = 1 - 100 u: only steps below 1/100 are admissible
    s.det_F = [](double u) { return 1 - 100 * u; };
    check("det F <= 0", s);
  }
  {
    ModelSystem s;
    s.solve = ModelSystem::Solve::wrong_sign;
    check("residual growth", s);
  }
  {
    ModelSystem s;
    s.solve = ModelSystem::Solve::nan;
    check("non-finite update", s);
  }
  {
    ModelSystem s;
    s.solve = ModelSystem::Solve::throws;
    check("linear solver throws", s);
  }
  {
    ModelSystem s; // R = (u - 1)^3: Newton converges only linearly (factor 2/3)
    s.residual   = [](double u) { return std::pow(u - 1, 3); };
    s.derivative = [](double u) { return 3 * std::pow(u - 1, 2); };
    check("slow (iteration limit 3)", s, 3);
  }
  {
    ModelSystem s; // the healthy case converges
    check("linear", s);
  }

  // The output writer, on the small disc's coarse mesh.
  namespace fs = std::filesystem;
  {
    fs::remove_all("writer");
    buckle_test::SmallDiscProblem    disc;
    buckle::Problem                 &problem = *disc.problem;
    buckle::OutputWriter::Parameters parameters;
    buckle::OutputWriter             writer(parameters, MPI_COMM_WORLD, "writer");
    writer.start(disc.prm);
    buckle::BlockVector state = problem.reference_state(4.0);
    state.block(0)[state.block(0).locally_owned_elements().nth_index_in_set(0)] =
      std::numeric_limits<double>::quiet_NaN();
    state.compress(dealii::VectorOperation::insert);
    auto refused = [](const std::function<void()> &write) {
      try
        {
          write();
        }
      catch (const buckle::ConvergenceFailure &e)
        {
          return std::string("refused (") + e.what() + ")";
        }
      return std::string("WRITTEN");
    };
    buckle_test::output() << "\nwriter, state with a NaN: " << refused([&] {
      writer.write_solution(problem, problem.make_ghosted(state), "solution", 0);
    }) << ", files " << fs::exists("writer/solution_0000.pvtu")
                          << fs::exists("writer/solutions.pvd") << std::endl;
    const std::vector<buckle::ProfilePoint> profile = {
      {0.0, dealii::Point<3>(0, 0, 0.5)},
      {1.0, dealii::Point<3>(1, 0, std::numeric_limits<double>::infinity())}};
    buckle_test::output() << "writer, profile with an inf: "
                          << refused([&] { writer.write_profile("profile-0000.csv", profile); })
                          << ", file " << fs::exists("writer/profile-0000.csv") << std::endl;
    buckle::SolutionRecord record;
    record.energy.strain = std::numeric_limits<double>::quiet_NaN();
    record.found_by      = "test";
    writer.write_solution_table({record});
    std::ifstream table("writer/solutions.csv");
    std::string   header, row;
    std::getline(table, header);
    std::getline(table, row);
    buckle_test::output() << "writer, table row with a NaN energy: " << row << std::endl;
  }

  // The program: a small disc under a normal traction of 30 (100 times the
  // default), beyond what the discretisation can carry (det F reaches 0 near
  // tau_n = 10); the load path gives up once its growth factor falls below
  // 1.2, and must say where, keep the last converged state and exit with 1.
  std::ofstream(fs::path("diverge.prm")) << buckle_test::small_disc(R"(
subsection Loads
  set Gravity         = 0.1
  set Normal traction = 30
end
subsection Load stepping
  set Minimum growth factor = 1.2
end
subsection Output
  set Write VTU = true
end
)");
  fs::remove_all("out");
  const std::string command = std::string(BUCKLE_EXECUTABLE) + " diverge.prm > log.txt 2> err.txt";
  const int         raw     = std::system(command.c_str());
  const int         status  = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  std::ifstream     err("err.txt");
  std::string       line, last;
  while (std::getline(err, line))
    if (!line.empty())
      last = line;
  const std::regex report(
    R"(^buckle: failed: load path: Newton failed at load factor [0-9.e-]+ \(load step \d+, )"
    R"((diverging|the linear solve failed|iteration limit reached|the initial guess is not admissible)[^0-9]*\d+)"
    R"(.*the largest load factor that converged is ([0-9.e-]+)$)");
  std::smatch m;
  const bool  named = std::regex_search(last, m, report);
  buckle_test::output() << "\nprogram on an unreachable load: exit status " << status
                        << ", message names load step and iteration " << named << " ("
                        << (named ? m[1].str() : last) << "), largest converged load factor "
                        << "in (0, 1) " << (named && std::stod(m[2]) > 0 && std::stod(m[2]) < 1)
                        << ", last converged state written "
                        << fs::exists("out/last-converged_0000.pvtu") << std::endl;

  // Every text file written (the VTU pieces hold compressed binary data,
  // which the writer checks before writing): no NaN or inf, and the load path
  // records the failure.
  const std::regex non_finite(R"((^|[^A-Za-z])(nan|inf)([^A-Za-z]|$))", std::regex::icase);
  unsigned int     n_files = 0, n_bad = 0;
  for (const auto &entry : fs::recursive_directory_iterator("out"))
    if (entry.is_regular_file() && entry.path().filename() != "parameters.prm" &&
        entry.path().extension() != ".vtu")
      {
        ++n_files;
        std::ifstream     in(entry.path());
        std::stringstream text;
        text << in.rdbuf();
        const std::string s = text.str();
        if (std::regex_search(s, non_finite))
          ++n_bad;
      }
  // The run summary says why the run stopped.
  boost::property_tree::ptree summary;
  boost::property_tree::read_json("out/summary.json", summary);
  const std::string exit_reason = summary.get<std::string>("exit_reason");
  buckle_test::output() << "summary.json: exit reason '" << exit_reason.substr(0, 25) << "...', "
                        << summary.get_child("load_path").size()
                        << " load steps attempted, no solution "
                        << (summary.get_child("solutions").empty() ? "yes" : "NO") << std::endl;

  std::ifstream csv("out/load_path.csv");
  std::string   header, row;
  std::getline(csv, header);
  std::vector<std::string> fields;
  // The last row is the failed step.
  std::string last_row;
  while (std::getline(csv, row))
    last_row = row;
  std::stringstream fields_in(last_row);
  for (std::string f; std::getline(fields_in, f, ',');)
    fields.push_back(f);
  fields.resize(3);
  buckle_test::output() << "text files written besides parameters.prm: " << n_files
                        << ", with NaN or inf: " << n_bad << "\nload_path.csv: " << header
                        << "\n  last row: converged " << fields[2] << std::endl;
}
