// SPDX-License-Identifier: LGPL-2.1-or-later
#pragma once

#include <deal.II/base/parameter_handler.h>

#include <ostream>
#include <stdexcept>
#include <string>

namespace buckle
{
  /**
   * An error in the user's input (parameter file or command line). The driver
   * prints its message as one line and exits with status 2; it must be thrown
   * before any output is written.
   */
  class InputError : public std::runtime_error
  {
  public:
    using std::runtime_error::runtime_error;
  };

  /**
   * An iteration that did not converge (Newton, load path). The driver reports
   * it and exits with status 1, keeping what was finished.
   */
  class ConvergenceFailure : public std::runtime_error
  {
  public:
    using std::runtime_error::runtime_error;
  };

  /**
   * Top-level entries of a run: which scene, where the output goes. Each
   * component declares its own subsection beside its code; this struct only
   * holds what belongs to no component.
   */
  struct RunParameters
  {
    std::string scene            = "disc";
    std::string model            = "3d";
    std::string output_directory = "output/disc";

    static void
    declare_parameters(dealii::ParameterHandler &prm);
    void
    parse_parameters(dealii::ParameterHandler &prm);
  };

  /**
   * Helpers for optional numeric entries: an empty string means "not given".
   */
  namespace ParameterTools
  {
    /** True if the entry holds a value (not empty). */
    bool
    is_given(const dealii::ParameterHandler &prm, const std::string &entry);

    /** Parse a given entry as a finite double, or throw InputError naming it. */
    double
    get_finite_double(const dealii::ParameterHandler &prm,
                      const std::string              &entry,
                      const std::string              &subsection);

    /** Throw InputError "subsection/entry: why" unless @p condition holds. */
    void
    require(bool               condition,
            const std::string &subsection,
            const std::string &entry,
            const std::string &why);

    /**
     * The most coarse elements a scene may plan along one direction (across
     * a radius, along an arc, along x or y). A guard against element sizes
     * far below the geometry, whose plan alone would exhaust memory; the
     * whole mesh is then checked by Problem::Parameters::check_size().
     */
    constexpr double max_elements_per_direction = 1e6;

    /**
     * @p n (a whole number, at least 1 is returned) as a number of coarse
     * elements along one direction, or InputError "subsection/entry: ..." if it
     * exceeds max_elements_per_direction (the entry's element size is too
     * small, or its element count too large).
     */
    unsigned int
    element_count(double n, const std::string &subsection, const std::string &entry);

    /**
     * Read a parameter file into @p prm; any parse error (unknown entry, wrong
     * type, unreadable file, a subsection without 'end') becomes an InputError
     * with one line naming the file, line and entry or subsection. A file that
     * sets nothing (empty, or only comments) is an error too: it would run
     * the defaults, the paper's full-size disc, by accident.
     */
    void
    parse_input_file(dealii::ParameterHandler &prm, const std::string &filename);

    /**
     * Every entry of @p prm (declared, not parsed) as Markdown: one section
     * per subsection, each entry with its default, its pattern and its
     * documentation. doc/parameters.md is this output
     * (scripts/make-parameter-doc.sh; the test parameter_doc checks it).
     */
    void
    print_markdown(const dealii::ParameterHandler &prm, std::ostream &out);
  } // namespace ParameterTools
} // namespace buckle
