// SPDX-License-Identifier: LGPL-2.1-or-later
#include <buckle/core/atomic_file.h>

#include <deal.II/base/exceptions.h>

#include <filesystem>
#include <fstream>

namespace buckle
{
  void
  write_atomically(const std::string &path, const std::function<void(std::ostream &)> &write)
  {
    const std::string tmp = path + ".tmp";
    {
      std::ofstream out(tmp);
      write(out);
      out.flush();
      AssertThrow(out, dealii::ExcMessage("cannot write " + tmp));
    }
    std::filesystem::rename(tmp, path);
  }

  void
  write_atomically(const std::string &path, const std::string &content)
  {
    write_atomically(path, [&content](std::ostream &out) { out << content; });
  }
} // namespace buckle
