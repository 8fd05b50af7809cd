#include "core/files.h"

#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace graspsynth {

std::filesystem::path CacheDir() {
  if (const char* dir = std::getenv("GRASPSYNTH_CACHE"); dir && *dir) return dir;
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg) return std::filesystem::path(xdg) / "graspsynth";
  if (const char* home = std::getenv("HOME"); home && *home) return std::filesystem::path(home) / ".cache" / "graspsynth";
  return std::filesystem::temp_directory_path() / "graspsynth-cache";
}

void WriteFileAtomically(const std::filesystem::path& path, const std::string& contents) {
  const std::filesystem::path tmp = path.string() + ".tmp." + std::to_string(::getpid());
  auto fail = [&](int error) {
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);
    throw WriteError("cannot write '" + path.string() + "' (" + std::strerror(error) + ")");
  };
  {
    errno = 0;
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) fail(errno ? errno : EIO);
    out << contents;
    out.flush();
    if (!out) fail(errno ? errno : EIO);
    out.close();
    if (!out) fail(errno ? errno : EIO);
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) fail(ec.value());
}

std::string OutputFileProblem(const std::filesystem::path& path) {
  const std::filesystem::path folder = path.parent_path().empty() ? std::filesystem::path(".") : path.parent_path();
  std::error_code ec;
  std::string problem;
  if (std::filesystem::is_directory(path, ec)) {
    problem.append("'").append(path.string()).append("' is a folder (expected a file name)");
  } else if (!std::filesystem::is_directory(folder, ec)) {
    problem.append("the folder '").append(folder.string()).append("' does not exist");
  } else if (::access(folder.c_str(), W_OK) != 0) {
    problem.append("the folder '").append(folder.string()).append("' is not writable (").append(std::strerror(errno)).append(")");
  }
  return problem;
}

std::string ReadFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read '" + path.string() + "'");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace graspsynth
