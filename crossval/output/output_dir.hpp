#pragma once
/// \file
/// An output directory that appears whole or not at all: files are written into a hidden
/// staging directory beside the target, and commit() swaps it into place (the previous
/// directory is removed only after the swap succeeded). Destroying an uncommitted OutputDir
/// removes the staging directory, so a failed run leaves the previous output intact.
/// Used by `stiffx run` (one per case) and `stiffx export` alike.
#include <string>
#include <vector>

namespace stiffx::crossval {

/// A staged output directory `<parent>/<name>`.
class OutputDir {
 public:
  /// Creates `parent` if needed and an empty staging directory `<parent>/.<name>.tmp.<pid>`.
  /// \throws Error when either cannot be created.
  OutputDir(const std::string& parent, const std::string& name);
  ~OutputDir();
  OutputDir(const OutputDir&) = delete;
  OutputDir& operator=(const OutputDir&) = delete;

  /// The staging directory to write into.
  const std::string& staging() const { return staging_; }
  /// Path of `file` inside the staging directory.
  std::string path(const std::string& file) const;
  /// Writes `text` to `file` in the staging directory. \throws Error on any failure.
  void write(const std::string& file, const std::string& text) const;
  /// Moves the staging directory to `<parent>/<name>`, replacing what was there.
  /// \return the final directory. \throws Error when the move fails (the old one is kept).
  std::string commit();

 private:
  std::string parent_, name_, staging_, final_;
  bool committed_ = false;
};

/// Removes what interrupted runs left in `parent`: staging and set-aside directories
/// `.<name>.tmp.<pid>` / `.<name>.old.<pid>` and atomic-write temporaries `<file>.tmp.<pid>`
/// whose process <pid> no longer exists (a SIGKILL, a power cut). Entries of live processes
/// (another stiffx writing into the same parent) are left alone.
/// \return the paths removed. Never throws (an entry that cannot be removed is skipped).
std::vector<std::string> sweep_stale_outputs(const std::string& parent);

/// Installs SIGINT, SIGTERM and SIGHUP handlers that remove the staging directory of the
/// OutputDir being written (if any), then terminate the process by the same signal. A signal
/// that arrives, on any thread, while a staging folder is made, swapped into place or removed
/// takes effect when that step ends, so the previous output is never lost.
void install_output_signal_cleanup();

/// Writes `text` to `path` atomically (temp file in the same directory + rename).
/// \throws Error on failure, leaving `path` as it was.
void write_file_atomic(const std::string& path, const std::string& text);

}  // namespace stiffx::crossval
