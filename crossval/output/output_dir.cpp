#include "crossval/output/output_dir.hpp"

#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>

#include "core/errors.hpp"

namespace stiffx::crossval {
namespace fs = std::filesystem;

namespace {

void write_text(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary);
  if (!out) throw Error("cannot write " + p.string());
  out << text;
  out.close();  // flush and close: either can report a full disk
  if (out.fail()) throw Error("write failed: " + p.string() + " (disk full or I/O error)");
}

// The marker stiffx writes into every folder it makes (staging, set-aside and output folders,
// and the private folder of an atomic write): only a folder that holds it is ever removed or
// replaced. A name alone proves nothing: a user's `notes.tmp.999999` looks like a leftover.
// Written beside and renamed into place, so that a marker exists only whole: a SIGKILL between
// creating the file and writing its text would leave an empty marker, which has_marker refuses,
// and the folder would never be swept.
void write_marker(const fs::path& dir) {
  const fs::path part = dir / (std::string(kOutputMarker) + ".part");
  write_text(part, std::string(kOutputMarkerText) + "\n");
  fs::rename(part, dir / kOutputMarker);
}

bool has_marker(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(fs::symlink_status(dir, ec))) return false;  // never through a link
  const fs::path m = dir / kOutputMarker;
  if (!fs::is_regular_file(fs::symlink_status(m, ec))) return false;
  std::ifstream in(m, std::ios::binary);
  std::string line;
  std::getline(in, line);
  return line == kOutputMarkerText;
}

// An output folder of stiffx from before the marker: regular files only, each of a
// kind the writers write (results/timings/sweep .json, report .md/.html, .vtu/.pvd/.vts, .inp,
// .msh, .csv). A folder with anything else in it (a subfolder, a user's .tex) is not one.
bool unmarked_stiffx_output(const fs::path& dir) {
  static const char* const kExt[] = {".json", ".md",  ".html", ".vtu", ".pvd",
                                     ".vts",  ".inp", ".msh",  ".csv"};
  std::error_code ec;
  int n = 0;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec), ++n) {
    if (!fs::is_regular_file(it->symlink_status(ec))) return false;
    const std::string ext = it->path().extension().string();
    if (std::find(std::begin(kExt), std::end(kExt), ext) == std::end(kExt)) return false;
  }
  return !ec && n > 0;
}

// A directory that may be replaced by a new output: one stiffx made (marked, or an unmarked
// output of an older stiffx) or an empty one.
bool replaceable(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(fs::symlink_status(dir, ec))) return false;
  return has_marker(dir) || fs::is_empty(dir, ec) || unmarked_stiffx_output(dir);
}

// Removes `dir` when stiffx made it (marked); leaves anything else alone. \return removed.
bool remove_marked(const fs::path& dir) {
  if (!has_marker(dir)) return false;
  std::error_code ec;
  fs::remove_all(dir, ec);
  return !ec;
}

// The staging directory being written, for the signal handler: a fixed buffer (a handler may
// not allocate) and a flag read with a sig_atomic_t store/load.
char g_staging[4096];
volatile sig_atomic_t g_have_staging = 0;

void set_active_staging(const std::string& path) {
  g_have_staging = 0;
  if (path.empty() || path.size() >= sizeof g_staging) return;
  std::memcpy(g_staging, path.c_str(), path.size() + 1);
  g_have_staging = 1;
}

// Removes the flat staging directory with async-signal-safe calls only (open, getdents64,
// unlinkat, rmdir): OutputDir writes files, never subdirectories, into it. The handler may run
// on another thread (OpenBLAS, TBB and OpenMP keep threads that do not block the signals) while
// the main thread is still writing a file into the folder, so the removal is repeated until
// rmdir succeeds: a file created after the listing makes rmdir fail with ENOTEMPTY once more.
void remove_staging_from_handler() {
  if (!g_have_staging) return;
  for (int attempt = 0; attempt < 1000; ++attempt) {
    const int fd = ::open(g_staging, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd < 0) return;  // gone (or never made)
    alignas(8) char buf[8192];
    for (;;) {
      const long n = ::syscall(SYS_getdents64, fd, buf, sizeof buf);
      if (n <= 0) break;
      for (long off = 0; off < n;) {
        // struct linux_dirent64 { u64 ino; s64 off; u16 reclen; u8 type; char name[]; }
        unsigned short reclen;
        std::memcpy(&reclen, buf + off + 16, sizeof reclen);
        const char* name = buf + off + 19;
        if (!(name[0] == '.' && (name[1] == 0 || (name[1] == '.' && name[2] == 0))))
          ::unlinkat(fd, name, 0);
        off += reclen;
      }
    }
    ::close(fd);
    if (::rmdir(g_staging) == 0 || errno != ENOTEMPTY) return;
  }
}

// Process-wide state of the output swap, shared by every thread and the signal handler.
// sigprocmask only masks the calling thread, and a process-directed SIGINT may be delivered to
// any thread that does not block it, so the swap is guarded by this state instead:
//   0: no output is being swapped; a signal cleans up and ends the process at once;
//   1: the main thread is in a critical section (making the staging folder and registering it,
//      swapping it into place, removing it); a signal is recorded and acted on when it ends;
//   2: a handler is cleaning up and ends the process; nobody else may touch the folders.
std::atomic<int> g_state{0};
volatile sig_atomic_t g_pending = 0;
static_assert(std::atomic<int>::is_always_lock_free, "the signal handler needs a lock-free int");

[[noreturn]] void clean_up_and_die(int sig) {
  remove_staging_from_handler();
  ::signal(sig, SIG_DFL);
  // In a handler the signal is blocked on this thread until the handler returns, which it never
  // does: unblock it (sigprocmask is async-signal-safe), so raise() takes the default action now.
  sigset_t s;
  sigemptyset(&s);
  sigaddset(&s, sig);
  ::sigprocmask(SIG_UNBLOCK, &s, nullptr);
  ::raise(sig);
  for (;;) ::pause();
}

void cleanup_handler(int sig) {
  int expected = 0;
  if (g_state.compare_exchange_strong(expected, 2)) clean_up_and_die(sig);
  if (expected == 1) g_pending = sig;  // the critical section acts on it when it ends
  // expected == 2: another thread is already cleaning up and will end the process.
}

// A critical section of the output swap (state 1) for its lifetime: a signal that arrives in it,
// on any thread, takes effect when it ends, so the previous output is never lost half-way.
// Not nested, and used by one thread at a time (the writers run on the calling thread).
class SwapGuard {
 public:
  SwapGuard() {
    int expected = 0;
    while (!g_state.compare_exchange_weak(expected, 1)) {
      if (expected == 2)
        for (;;) ::pause();  // a handler is ending the process
      expected = 0;
    }
  }
  ~SwapGuard() {
    g_state.store(0);
    const int sig = g_pending;
    if (sig == 0) return;
    g_pending = 0;
    int expected = 0;
    if (g_state.compare_exchange_strong(expected, 2)) clean_up_and_die(sig);
    for (;;) ::pause();  // another thread's handler got there first and ends the process
  }
  SwapGuard(const SwapGuard&) = delete;
  SwapGuard& operator=(const SwapGuard&) = delete;
};

bool process_alive(long pid) {
  if (pid <= 0) return true;  // not a pid: leave it alone
  return ::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH;
}

// The pid of a leftover name ".<x>.tmp.<pid>" or ".<x>.old.<pid>", or -1.
long leftover_pid(const std::string& name) {
  const auto dot = name.rfind('.');
  if (dot == std::string::npos || dot + 1 >= name.size()) return -1;
  const std::string digits = name.substr(dot + 1);
  if (digits.find_first_not_of("0123456789") != std::string::npos || digits.size() > 9) return -1;
  const std::string stem = name.substr(0, dot);
  const bool tmp = stem.size() > 4 && stem.compare(stem.size() - 4, 4, ".tmp") == 0;
  const bool old = stem.size() > 4 && stem.compare(stem.size() - 4, 4, ".old") == 0;
  if ((!tmp && !old) || name[0] != '.') return -1;
  return std::stol(digits);
}

}  // namespace

std::vector<std::string> sweep_stale_outputs(const std::string& parent) {
  std::vector<std::string> removed;
  std::error_code ec;
  if (!fs::is_directory(parent, ec)) return removed;
  for (fs::directory_iterator it(parent, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    const long pid = leftover_pid(name);
    if (pid < 0 || process_alive(pid)) continue;
    if (remove_marked(it->path())) removed.push_back(it->path().string());
  }
  return removed;
}

void install_output_signal_cleanup() {
  struct sigaction sa {};
  sa.sa_handler = cleanup_handler;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0;
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) ::sigaction(sig, &sa, nullptr);
}

std::optional<std::string> output_folder_conflict(const std::string& parent,
                                                  const std::string& name) {
  const fs::path p = fs::path(parent) / name;
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(p, ec);
  if (!fs::exists(st) || replaceable(p)) return std::nullopt;
  if (!fs::is_directory(st))
    return p.string() + " is in the way of the output folder: it is " +
           (fs::is_symlink(st) ? "a symbolic link" : "a file") +
           ", not a folder stiffx wrote; move it away or choose another --out";
  return p.string() + " is a folder stiffx did not write (it has no " + kOutputMarker +
         " marker and holds more than stiffx's output files): stiffx replaces only its own "
         "output folders; move it away or choose another --out";
}

OutputDir::OutputDir(const std::string& parent, const std::string& name)
    : parent_(parent), name_(name) {
  const std::string pid = std::to_string(::getpid());
  staging_ = (fs::path(parent) / ("." + name + ".tmp." + pid)).string();
  final_ = (fs::path(parent) / name).string();
  std::error_code ec;
  fs::create_directories(parent, ec);
  if (ec) throw Error("cannot create output directory " + parent + ": " + ec.message());
  if (const auto err = output_folder_conflict(parent, name)) throw Error(*err);
  // Created, marked and registered for the signal handler in one critical section: a SIGINT
  // between the steps would leave the folder behind (measured: 1 of 12 interrupted writes before).
  SwapGuard guard;
  if (fs::exists(fs::symlink_status(staging_, ec)) && !remove_marked(staging_))
    throw Error(staging_ + " is in the way of the staging folder and stiffx did not make it");
  fs::create_directories(staging_, ec);
  if (ec) throw Error("cannot create " + staging_ + ": " + ec.message());
  try {
    write_marker(staging_);
  } catch (...) {
    fs::remove_all(staging_, ec);
    throw;
  }
  set_active_staging(staging_);
}

OutputDir::~OutputDir() {
  if (committed_) return;
  SwapGuard guard;  // the handler must not walk a directory being removed
  set_active_staging("");
  std::error_code ec;
  fs::remove_all(staging_, ec);
}

std::string OutputDir::path(const std::string& file) const {
  return (fs::path(staging_) / file).string();
}

void OutputDir::write(const std::string& file, const std::string& text) const {
  write_text(fs::path(staging_) / file, text);
}

std::string OutputDir::commit() {
  // No signal between moving the previous output aside and moving the new one in: an
  // interrupted swap would leave neither at <parent>/<name>.
  SwapGuard guard;
  const fs::path old = fs::path(parent_) / ("." + name_ + ".old." + std::to_string(::getpid()));
  std::error_code ec;
  if (fs::exists(fs::symlink_status(old, ec)) && !remove_marked(old))
    throw Error(old.string() + " is in the way of the previous output and stiffx did not make it");
  // Checked again: the folder may have appeared since the constructor (another process).
  if (const auto err = output_folder_conflict(parent_, name_)) throw Error(*err);
  const bool had = fs::exists(fs::symlink_status(final_, ec));
  if (had) {
    if (!has_marker(final_)) write_marker(final_);  // an empty folder: marked, so removable
    fs::rename(final_, old, ec);
    if (ec) throw Error("cannot move the previous " + final_ + " aside: " + ec.message());
  }
  fs::rename(staging_, final_, ec);
  if (ec) {
    std::error_code ec2;
    if (had) fs::rename(old, final_, ec2);  // put the previous output back
    throw Error("cannot move " + staging_ + " to " + final_ + ": " + ec.message());
  }
  committed_ = true;
  set_active_staging("");
  if (had) remove_marked(old);
  return final_;
}

void write_file_atomic(const std::string& path, const std::string& text) {
  // The temporary lives in a private, marked folder beside `path`, so that what a SIGKILL leaves
  // is recognised as stiffx's by its marker (sweep_stale_outputs), never by its name.
  const fs::path target(path);
  const fs::path dir = target.parent_path() /
                       ("." + target.filename().string() + ".tmp." + std::to_string(::getpid()));
  const fs::path tmp = dir / target.filename();
  SwapGuard guard;  // a signal between writing and renaming would leave the temporary behind
  std::error_code ec;
  if (fs::exists(fs::symlink_status(dir, ec)) && !remove_marked(dir))
    throw Error(dir.string() + " is in the way of a temporary file and stiffx did not make it");
  const auto clean = [&] {
    std::error_code e2;
    fs::remove_all(dir, e2);
  };
  try {
    fs::create_directory(dir, ec);
    if (ec) throw Error("cannot create " + dir.string() + ": " + ec.message());
    write_marker(dir);
    write_text(tmp, text);
  } catch (...) {
    clean();
    throw;
  }
  fs::rename(tmp, path, ec);
  clean();
  if (ec) throw Error("cannot rename " + tmp.string() + " to " + path + ": " + ec.message());
}

}  // namespace stiffx::crossval
