#include "core/files.hpp"

#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <fcntl.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/validate.hpp"

namespace fmbd::core {

namespace fs = std::filesystem;

namespace {

// Same file: device and inode when it exists, else the normalised absolute path.
bool same_file(const std::string& a, const std::string& b) {
  struct stat sa {}, sb {};
  if (::stat(a.c_str(), &sa) == 0 && ::stat(b.c_str(), &sb) == 0)
    return sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
  std::error_code ec1, ec2;
  const fs::path pa = fs::weakly_canonical(fs::absolute(a), ec1), pb = fs::weakly_canonical(fs::absolute(b), ec2);
  return !ec1 && !ec2 && pa == pb;
}

}  // namespace

void refuse_output_onto_inputs(const std::string& output, const std::vector<std::string>& inputs,
                               const std::string& what) {
  for (const std::string& in : inputs) {
    if (in.empty()) continue;
    if (same_file(output, in))
      throw InputError(msg(what, " ", output, ": is the input ", in,
                           "; an output never replaces an input, so choose another output name"));
  }
}

void require_output_file(const std::string& path, const std::string& what, bool create_folder) {
  if (path.empty()) throw InputError(msg(what, ": expected a file name, found an empty one"));
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (fs::is_directory(st))
    throw InputError(msg(what, " ", path, ": is a folder; give a file name (e.g. ", (fs::path(path) / "run.h5").string(),
                         ")"));
  if (fs::exists(st) && !fs::is_regular_file(st))
    throw InputError(msg(what, " ", path, ": exists and is not a regular file"));
  if (ec && ec != std::errc::no_such_file_or_directory)
    throw InputError(msg(what, " ", path, ": ", ec.message()));
  const fs::path folder = fs::path(path).parent_path().empty() ? fs::path(".") : fs::path(path).parent_path();
  if (create_folder) fs::create_directories(folder, ec);
  if (!fs::is_directory(folder, ec))
    throw InputError(msg(what, " ", path, ": folder ", folder.string(), " does not exist"));
  if (::access(folder.c_str(), W_OK) != 0)
    throw InputError(msg(what, " ", path, ": folder ", folder.string(), " is not writable"));
}

void require_output_folder(const std::string& folder, const std::string& what) {
  if (folder.empty()) throw InputError(msg(what, ": expected a folder, found an empty name"));
  std::error_code ec;
  if (fs::exists(folder, ec) && !fs::is_directory(folder, ec))
    throw InputError(msg(what, " ", folder, ": is a file; expected a folder (the outputs are written into it)"));
  fs::create_directories(folder, ec);
  if (!fs::is_directory(folder, ec))
    throw InputError(msg(what, " ", folder, ": the folder cannot be created (", ec.message(), ")"));
  if (::access(folder.c_str(), W_OK) != 0) throw InputError(msg(what, " ", folder, ": the folder is not writable"));
}

std::string temporary_name(const std::string& path) { return msg(path, ".tmp-", ::getpid()); }

AtomicOutput::AtomicOutput(std::string path) : path_(std::move(path)), temporary_(temporary_name(path_)) {}

AtomicOutput::~AtomicOutput() {
  if (committed_) return;
  std::error_code ignored;
  fs::remove(temporary_, ignored);
}

void AtomicOutput::commit() {
  const int fd = ::open(temporary_.c_str(), O_RDONLY);
  const bool synced = fd >= 0 && ::fsync(fd) == 0;
  if (fd >= 0 && ::close(fd) != 0 && synced)
    throw InputError(msg(path_, ": cannot sync ", temporary_, ": ", std::strerror(errno)));
  if (!synced) throw InputError(msg(path_, ": cannot sync ", temporary_, ": ", std::strerror(errno)));
  if (std::rename(temporary_.c_str(), path_.c_str()) != 0)
    throw InputError(msg(path_, ": cannot rename ", temporary_, " to it: ", std::strerror(errno)));
  committed_ = true;
}

void write_text_file(const std::string& path, const std::string& text) {
  AtomicOutput out(path);
  {
    std::ofstream f(out.temporary(), std::ios::binary);
    f << text;
    f.close();
    if (!f) throw InputError(msg(path, ": cannot be written (", out.temporary(), ": ", std::strerror(errno), ")"));
  }
  out.commit();
}

void write_atomically(const std::string& path, const std::string& what,
                      const std::function<void(const std::string& temporary)>& write) {
  AtomicOutput out(path);
  write(out.temporary());
  try {
    out.commit();
  } catch (const InputError& e) {
    throw InputError(msg(what, " ", e.what()));
  }
}

std::vector<std::string> remove_stale_temporaries(const std::string& path) {
  std::vector<std::string> removed;
  const fs::path p(path);
  const fs::path folder = p.parent_path().empty() ? fs::path(".") : p.parent_path();
  const std::string prefix = p.filename().string() + ".tmp-";
  std::error_code ec;
  fs::directory_iterator it(folder, ec), end;
  for (; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.size() <= prefix.size() || name.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string digits = name.substr(prefix.size());
    if (digits.empty() || digits.size() > 10 || digits.find_first_not_of("0123456789") != std::string::npos) continue;
    const long long pid = std::stoll(digits);
    if (pid <= 0 || pid > 2147483647LL || pid == ::getpid()) continue;
    if (::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH) continue;  // alive (or not ours to judge)
    std::error_code rm;
    if (fs::remove(it->path(), rm)) removed.push_back(it->path().string());
  }
  return removed;
}

void require_input_file(const std::string& path, const std::string& what) {
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec) {
    if (ec == std::errc::no_such_file_or_directory) throw InputError(msg(what, " ", path, ": no such file"));
    throw InputError(msg(what, " ", path, ": cannot be opened: ", ec.message()));
  }
  if (fs::is_directory(st)) throw InputError(msg(what, " ", path, ": is a folder, not a file"));
  if (!fs::is_regular_file(st))
    throw InputError(msg(what, " ", path, ": is not a regular file (a device, FIFO or socket)"));
}

std::string read_text_file(const std::string& path, const std::string& what) {
  require_input_file(path, what);
  std::error_code ec;
  const auto size = fs::file_size(path, ec);
  if (ec) throw InputError(msg(what, " ", path, ": cannot be opened: ", ec.message()));
  check_limit(static_cast<double>(size), kMaxInputBytes, msg(what, " ", path, ": size"));
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(msg(what, " ", path, ": cannot be opened: ", std::strerror(errno)));
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw InputError(msg(what, " ", path, ": read failed"));
  return ss.str();
}

}  // namespace fmbd::core
