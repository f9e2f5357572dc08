// SPDX-License-Identifier: LGPL-2.1-or-later
#pragma once

#include <buckle/core/input_error.h>

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/patterns.h>

#include <functional>
#include <string>

namespace buckle
{
  /**
   * Helpers with which a component declares its entries: each entry is
   * declared, documented, range-checked (by its pattern) and bound to the
   * member that holds it in one statement, Section::add(), beside the code
   * that uses it. A bound member takes the entry's default at once and every
   * value parsed or set later (deal.II's ParameterHandler actions). Checks
   * that a pattern cannot express (one entry against another) are the
   * component's check(), run after the whole file is parsed.
   */
  namespace ParameterTools
  {
    /**
     * An entry that may be left empty, meaning "not given" (a load derived
     * from the others, a parameter without a preset). Its number is read,
     * and checked finite, by value() after parsing, so that a bad value is
     * an InputError naming the entry.
     */
    class OptionalNumber
    {
    public:
      /** True if the entry holds a value (not empty). */
      bool
      given() const;

      /** The given value, or InputError "subsection/entry: ..." if it is not a finite number. */
      double
      value() const;

      std::string text;
      std::string subsection;
      std::string entry;
    };

    /**
     * One subsection of a parameter file (the top level if the name is
     * empty), entered for as long as the object lives: its add() declares
     * an entry and binds it to a member. The members must outlive the
     * ParameterHandler's parsing.
     */
    class Section
    {
    public:
      Section(dealii::ParameterHandler &prm, const std::string &name);
      /** A subsection of @p parent, named "parent/name" in messages. */
      Section(Section &parent, const std::string &name);
      ~Section();

      Section(const Section &) = delete;
      Section &
      operator=(const Section &) = delete;

      /**
       * Declare @p entry with @p default_value, @p pattern and
       * @p documentation, and bind @p member (double, int, unsigned int,
       * bool, std::string or OptionalNumber) to it.
       */
      template <typename T>
      void
      add(const std::string                   &entry,
          T                                   &member,
          const std::string                   &default_value,
          const dealii::Patterns::PatternBase &pattern,
          const std::string                   &documentation);

      /** Declare @p entry; @p set receives its text (the default now, later each value read). */
      void
      add(const std::string                             &entry,
          const std::function<void(const std::string &)> set,
          const std::string                             &default_value,
          const dealii::Patterns::PatternBase           &pattern,
          const std::string                             &documentation);

      dealii::ParameterHandler &prm;
      /** The path of the subsection ("Box/Body force"), empty at the top level. */
      const std::string name;

    private:
      const bool entered;
    };

    /**
     * Give @p parameters the defaults its entries declare: its
     * add_parameters() bound to a handler of its own, which is then dropped.
     * For the default constructor of a component's Parameters, so that a
     * default is written once, in its entry.
     */
    template <typename ParametersType>
    void
    take_defaults(ParametersType &parameters)
    {
      dealii::ParameterHandler prm;
      parameters.add_parameters(prm);
    }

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
  } // namespace ParameterTools
} // namespace buckle
