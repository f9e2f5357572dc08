// SPDX-License-Identifier: LGPL-2.1-or-later
#include <buckle/parameters.h>
#include <buckle/scene.h>

#include <boost/property_tree/json_parser.hpp>
#include <boost/property_tree/ptree.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <limits>
#include <sstream>
#include <vector>

namespace buckle
{
  void
  RunParameters::declare_parameters(dealii::ParameterHandler &prm)
  {
    prm.declare_entry("Scene",
                      "disc",
                      dealii::Patterns::Selection(Scene::names()),
                      Scene::documentation());
    prm.declare_entry("Model",
                      "3d",
                      dealii::Patterns::Selection("3d|axisymmetric"),
                      "'3d': the sheet in three dimensions on the scene's simulated domain "
                      "(its Pi is that of the domain: a quarter, half or full disc). "
                      "'axisymmetric' (disc and annulus only): the meridian (R, Z) of an "
                      "axisymmetric sheet in two dimensions with the hoop stretch 1 + u_r/R, "
                      "the same mesh sizes along the radius and through the thickness, the "
                      "same loads and load path, solved on its final mesh with a direct "
                      "solver; its Pi is that of the full disc. It finds the axisymmetric "
                      "state and its voltage series; no search, branches, fit or stability "
                      "analysis yet.");
    prm.declare_entry("Output directory",
                      "output/disc",
                      dealii::Patterns::Anything(),
                      "Folder (created if missing) that receives the parameters used, "
                      "the solution table, VTU/PVD files and profiles.");
  }

  void
  RunParameters::parse_parameters(dealii::ParameterHandler &prm)
  {
    scene            = prm.get("Scene");
    model            = prm.get("Model");
    output_directory = prm.get("Output directory");
    ParameterTools::require(!output_directory.empty(), "", "Output directory", "must not be empty");
    std::error_code error;
    ParameterTools::require(!std::filesystem::exists(output_directory, error) ||
                              std::filesystem::is_directory(output_directory, error),
                            "",
                            "Output directory",
                            "'" + output_directory + "' exists and is not a directory");
  }

  namespace ParameterTools
  {
    bool
    is_given(const dealii::ParameterHandler &prm, const std::string &entry)
    {
      const std::string value = prm.get(entry);
      return value.find_first_not_of(" \t") != std::string::npos;
    }

    double
    get_finite_double(const dealii::ParameterHandler &prm,
                      const std::string              &entry,
                      const std::string              &subsection)
    {
      const std::string value = prm.get(entry);
      std::size_t       used  = 0;
      double            x     = 0;
      try
        {
          x = std::stod(value, &used);
        }
      catch (...)
        {
          used = 0;
        }
      if (used == 0 || value.find_first_not_of(" \t", used) != std::string::npos)
        throw InputError(subsection + "/" + entry + ": '" + value + "' is not a number");
      if (!std::isfinite(x))
        throw InputError(subsection + "/" + entry + ": '" + value + "' is not finite");
      return x;
    }

    void
    require(bool               condition,
            const std::string &subsection,
            const std::string &entry,
            const std::string &why)
    {
      if (!condition)
        throw InputError((subsection.empty() ? "" : subsection + "/") + entry + ": " + why);
    }

    unsigned int
    element_count(const double n, const std::string &subsection, const std::string &entry)
    {
      std::ostringstream why;
      why << "would put " << std::setprecision(3) << n
          << " coarse elements along one direction, more than " << max_elements_per_direction
          << " (too fine for the geometry)";
      require(std::isfinite(n) && n <= max_elements_per_direction, subsection, entry, why.str());
      return std::max(1u, static_cast<unsigned int>(n));
    }

    namespace
    {
      // deal.II exception texts span several lines; keep the informative part
      // on one line.
      std::string
      one_line(const std::string &text)
      {
        std::string out;
        bool        space = false;
        for (const char c : text)
          {
            if (c == '\n' || c == '\t' || c == ' ')
              space = !out.empty();
            else
              {
                if (space)
                  out += ' ';
                out += c;
                space = false;
              }
          }
        return out;
      }

      // The subsection path ("A/B") in effect at line @p line of a prm file.
      std::string
      subsection_at_line(const std::string &filename, const unsigned int line)
      {
        std::ifstream            in(filename);
        std::vector<std::string> stack;
        std::string              text;
        for (unsigned int n = 1; n < line && std::getline(in, text); ++n)
          {
            const auto first = text.find_first_not_of(" \t");
            if (first == std::string::npos || text[first] == '#')
              continue;
            std::istringstream words(text.substr(first));
            std::string        word;
            words >> word;
            if (word == "subsection")
              {
                std::string name;
                std::getline(words, name);
                const auto b = name.find_first_not_of(" \t");
                const auto e = name.find_last_not_of(" \t");
                stack.push_back(b == std::string::npos ? "" : name.substr(b, e - b + 1));
              }
            else if (word == "end" && !stack.empty())
              stack.pop_back();
          }
        std::string path;
        for (const auto &s : stack)
          path += (path.empty() ? "" : "/") + s;
        return path;
      }
    } // namespace

    void
    parse_input_file(dealii::ParameterHandler &prm, const std::string &filename)
    {
      if (!std::filesystem::exists(filename))
        throw InputError("parameter file '" + filename + "' does not exist");
      if (!std::filesystem::is_regular_file(filename))
        throw InputError("parameter file '" + filename + "' is not a regular file");
      std::ifstream in(filename);
      if (!in)
        throw InputError("cannot read parameter file '" + filename + "'");
      {
        bool          sets_something = false;
        std::ifstream scan(filename);
        for (std::string line; !sets_something && std::getline(scan, line);)
          {
            const auto first = line.find_first_not_of(" \t\r");
            sets_something   = first != std::string::npos && line[first] != '#';
          }
        if (!sets_something)
          throw InputError("parameter file '" + filename +
                           "' sets no entry (it is empty or holds only comments)");
      }
      try
        {
          prm.parse_input(in, filename, "", false);
        }
      catch (const dealii::ExceptionBase &e)
        {
          std::ostringstream info;
          e.print_info(info);
          std::string message = one_line(info.str());
          // deal.II names the line but not the subsection: add it.
          const auto at = message.find("Line <");
          if (at != std::string::npos)
            {
              const unsigned int line = std::atoi(message.c_str() + at + 6);
              const std::string  path = subsection_at_line(filename, line);
              if (!path.empty())
                message += " (in subsection '" + path + "')";
            }
          else if (message.find("unequal numbers of 'subsection' and 'end'") != std::string::npos)
            {
              // deal.II does not say which subsection is open at the end.
              const std::string path =
                subsection_at_line(filename, std::numeric_limits<unsigned int>::max());
              if (!path.empty())
                message += " (subsection '" + path + "' has no 'end')";
            }
          throw InputError(message);
        }
      catch (const std::exception &e)
        {
          throw InputError(one_line(e.what()));
        }
    }

    namespace
    {
      /** deal.II's mangled names ("Linear_20solver") back to text. */
      std::string
      demangle(const std::string &name)
      {
        std::string text;
        for (std::size_t i = 0; i < name.size(); ++i)
          if (name[i] == '_' && i + 2 < name.size() + 0 &&
              std::isxdigit(static_cast<unsigned char>(name[i + 1])) &&
              std::isxdigit(static_cast<unsigned char>(name[i + 2])))
            {
              text += static_cast<char>(std::stoi(name.substr(i + 1, 2), nullptr, 16));
              i += 2;
            }
          else
            text += name[i];
        return text;
      }

      /** The entries of @p section, then its subsections (headings one level down). */
      void
      print_section(const boost::property_tree::ptree &section,
                    const std::string                 &path,
                    std::ostream                      &out)
      {
        for (const auto &[key, node] : section)
          if (node.get_child_optional("value"))
            {
              const std::string default_value = node.get<std::string>("default_value", "");
              out << "- **" << demangle(key) << "** = `" << default_value << "`"
                  << (default_value.empty() ? " (empty)" : "") << "  \n"
                  << "  " << node.get<std::string>("pattern_description", "") << "  \n"
                  << "  " << node.get<std::string>("documentation", "") << "\n";
            }
        for (const auto &[key, node] : section)
          if (!node.get_child_optional("value"))
            {
              const std::string name = (path.empty() ? "" : path + "/") + demangle(key);
              out << "\n## " << name << "\n\n";
              print_section(node, name, out);
            }
      }
    } // namespace

    void
    print_markdown(const dealii::ParameterHandler &prm, std::ostream &out)
    {
      std::stringstream json;
      prm.print_parameters(json, dealii::ParameterHandler::JSON);
      boost::property_tree::ptree tree;
      boost::property_tree::read_json(json, tree);
      out << "# Parameters\n\n"
          << "Every entry of a `buckle` parameter file, with its default, its allowed "
             "values and what it does. Generated from the program by "
             "`scripts/make-parameter-doc.sh` (`buckle --print-parameters markdown`); "
             "do not edit by hand. `buckle --print-parameters` prints the same as a "
             "parameter file.\n\n## Top level\n\n";
      print_section(tree, "", out);
    }
  } // namespace ParameterTools
} // namespace buckle
