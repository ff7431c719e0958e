#pragma once
// What the tools promise about files (issue 14), written once:
// - inputs are never overwritten: an output that is one of the run's inputs
//   (the same file, through any path or link) is refused before any work;
// - outputs are written to "<path>.tmp-<pid>" and renamed when complete; a
//   temporary left by a process that no longer runs is removed by the next
//   writer of the same path, and named so that the user knows;
// - input text is read only from regular files of bounded size, with a clear
//   message for a folder, a device, a symlink loop or a missing file.
#include <functional>
#include <string>
#include <vector>

#include "core/errors.hpp"

namespace fmbd::core {

/// Throws InputError when `output` is, or would replace, one of `inputs`
/// (compared by device and inode when both exist, else by normalised absolute
/// path). `what` names the output in the message ("-o", "output").
void refuse_output_onto_inputs(const std::string& output, const std::vector<std::string>& inputs,
                               const std::string& what);

/// Checks, before any work, that `path` can become an output file: it is not a
/// folder, and its folder exists (or `create_folder`: can be created) and is
/// writable. Throws InputError naming `what` and the path.
void require_output_file(const std::string& path, const std::string& what, bool create_folder = false);

/// Checks, before any work, that `folder` (every tool's -o) can hold outputs:
/// created when missing, "<what> <folder>: is a file; expected a folder" when
/// it is a file, writable. Throws InputError naming `what` and the folder.
void require_output_folder(const std::string& folder, const std::string& what);

/// "<path>.tmp-<pid>" for this process.
std::string temporary_name(const std::string& path);

/// One output being written, the only way outputs reach their final names:
/// write to temporary(), then commit() flushes it to the disk (fsync, so the
/// rename never publishes bytes still only in the page cache) and renames it
/// onto path(). Without a commit (an error, an exception) the destructor
/// removes the temporary. commit() throws InputError "<path>: cannot sync |
/// cannot rename <temporary> to it: <reason>".
class AtomicOutput {
 public:
  explicit AtomicOutput(std::string path);
  ~AtomicOutput();
  AtomicOutput(const AtomicOutput&) = delete;
  AtomicOutput& operator=(const AtomicOutput&) = delete;
  const std::string& path() const { return path_; }
  const std::string& temporary() const { return temporary_; }
  void commit();

 private:
  std::string path_, temporary_;
  bool committed_ = false;
};

/// Writes `text` through an AtomicOutput; throws InputError "<path>: cannot be
/// written (<reason>)" (the temporary is removed).
void write_text_file(const std::string& path, const std::string& text);

/// Writes `path` through an AtomicOutput: `write` fills the temporary, then it
/// is committed; when `write` throws the temporary is removed and a previous
/// file under `path` is left as it was. `what` starts a commit's message
/// ("mode views", "MBDyn FEM file").
void write_atomically(const std::string& path, const std::string& what,
                      const std::function<void(const std::string& temporary)>& write);

/// Removes "<path>.tmp-<pid>" files whose process no longer runs (kill(pid, 0)
/// fails with ESRCH); returns their names. Temporaries of live processes (a
/// concurrent writer) are left alone.
std::vector<std::string> remove_stale_temporaries(const std::string& path);

/// Checks that an input is a regular file: "<what> <path>: no such file", "is a
/// folder, not a file", "is not a regular file (a device, FIFO or socket)", or
/// the system's reason (a symlink loop: "Too many levels of symbolic links").
void require_input_file(const std::string& path, const std::string& what);

/// Reads a text input: a regular file (not a folder, device or FIFO) of at most
/// kMaxInputBytes (validate.hpp). `what` starts the message ("scene", "component
/// spec"); e.g. "component spec /tmp/x: is a folder, not a file".
std::string read_text_file(const std::string& path, const std::string& what);

}  // namespace fmbd::core
