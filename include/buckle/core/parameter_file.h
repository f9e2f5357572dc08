// SPDX-License-Identifier: LGPL-2.1-or-later
#pragma once

#include <deal.II/base/parameter_handler.h>

#include <ostream>
#include <string>

namespace buckle
{
  namespace ParameterTools
  {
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
