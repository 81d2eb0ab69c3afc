#include "hooke/output/output_paths.hpp"

#include "hooke/core/error.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <regex>

namespace hooke::output {

namespace {

namespace fs = std::filesystem;

/// The same file, for any two spellings of its path (./a, a, /abs/a, through symlinks).
std::string identity(const std::string& path) {
  std::error_code ec;
  const auto canonical = fs::weakly_canonical(fs::absolute(path), ec);
  return ec ? fs::absolute(path).lexically_normal().string() : canonical.string();
}

std::string escapedForRegex(const std::string& text) {
  static const std::regex special(R"([.^$|()\[\]{}*+?\\])");
  return std::regex_replace(text, special, R"(\$&)");
}

}  // namespace

std::vector<std::pair<std::string, std::string>> checkedOutputPaths(
    const Teuchos::ParameterList& output, const std::string& checkpointName,
    const std::vector<std::string>& inputs) {
  const fs::path directory = output.get<std::string>("Directory");
  std::vector<std::pair<std::string, std::string>> names = {
      {"Output/Positions File", output.get<std::string>("Positions File")},
      {"Output/Velocities File", output.get<std::string>("Velocities File")},
      {"Output/Final Vertex File", output.get<std::string>("Final Vertex File")},
      {"Output/Summary File", output.get<std::string>("Summary File")},
      {"Output/Steps File", output.get<std::string>("Steps File")},
      {"Checkpoint/File", checkpointName}};
  const std::string vtkName = output.get<std::string>("VTK Name");
  const bool frames = output.get<int>("VTK Every") > 0;
  if (frames) names.push_back({"Output/VTK Name", vtkName + ".pvd"});

  std::vector<std::pair<std::string, std::string>> paths;
  for (const auto& [key, name] : names) {
    if (name.empty()) continue;
    const fs::path relative(name);
    bool climbs = false;
    for (const auto& part : relative) climbs = climbs || part == "..";
    if (relative.is_absolute() || climbs)
      throw InputError("'" + key + "' = '" + name +
                       "' leaves Output/Directory; give a name inside it (Output/Directory "
                       "itself may be any folder)");
    if (name.back() == '/' || relative.filename() == ".")
      throw InputError("'" + key + "' = '" + name + "' is not a file name");
    paths.push_back({key, (directory / relative).lexically_normal().string()});
  }

  const auto sameFile = [](const std::string& a, const std::string& b) {
    return identity(a) == identity(b);
  };
  for (size_t a = 0; a < paths.size(); ++a)
    for (size_t b = a + 1; b < paths.size(); ++b)
      if (sameFile(paths[a].second, paths[b].second))
        throw InputError("'" + paths[a].first + "' and '" + paths[b].first +
                         "' name the same file, '" + paths[a].second +
                         "': one would destroy the other");
  const std::regex frame(frames ? escapedForRegex(identity((directory / vtkName).string())) +
                                      R"(_\d{6,}\.vtu)"
                                : std::string("$^"));
  for (const auto& [key, path] : paths)
    if (std::regex_match(identity(path), frame))
      throw InputError("'" + key + "' = '" + path +
                       "' is the name of a frame of Output/VTK Name '" + vtkName + "'");
  for (const auto& input : inputs) {
    for (const auto& [key, path] : paths)
      if (key != "Checkpoint/File" && sameFile(path, input))
        throw InputError("'" + key + "' = '" + path + "' would overwrite an input of the run, '" +
                         input + "'");
    if (std::regex_match(identity(input), frame))
      throw InputError("the input '" + input + "' would be overwritten by a frame of " +
                       "Output/VTK Name '" + vtkName + "'");
  }
  return paths;
}

DirectoryLock::DirectoryLock(const std::string& directory) {
  // The folder itself is locked, so that a run leaves no lock file behind.
  fd_ = ::open(directory.empty() ? "." : directory.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd_ < 0) return;
  if (::flock(fd_, LOCK_EX | LOCK_NB) == 0) return;
  const int error = errno;
  ::close(fd_);
  fd_ = -1;
  // Other errors: the file system has no locks (some parallel file systems); run unlocked.
  if (error == EWOULDBLOCK)
    throw InputError("Output/Directory '" + directory +
                     "' is in use by another hooke run; choose another folder (--output-dir), "
                     "wait for it, or set Output/Lock Directory = false to share the folder");
}

DirectoryLock::~DirectoryLock() {
  if (fd_ >= 0) ::close(fd_);
}

void removeStaleTemporaries(const std::string& folder, bool exclusive) {
  static const std::regex temporary(R"(.+\.tmp\.(\d{1,9})|\.hooke-probe\.(\d{1,9}))");
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(folder.empty() ? "." : folder, ec)) {
    std::smatch m;
    const std::string name = entry.path().filename().string();
    if (!std::regex_match(name, m, temporary)) continue;
    const long pid = std::stol(m[1].matched ? m[1].str() : m[2].str());
    const bool gone = pid != ::getpid() &&
                      (exclusive || (::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH));
    if (gone) fs::remove(entry.path(), ec);
  }
}

}  // namespace hooke::output
