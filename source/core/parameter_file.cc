// SPDX-License-Identifier: LGPL-2.1-or-later
#include <buckle/core/parameter_file.h>
#include <buckle/core/parameter_tools.h>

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
  namespace ParameterTools
  {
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
