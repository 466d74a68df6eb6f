#include "crossval/output/output_dir.hpp"

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "core/errors.hpp"

namespace stiffx::crossval {
namespace fs = std::filesystem;

namespace {

void write_text(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary);
  if (!out) throw Error("cannot write " + p.string());
  out << text;
  out.flush();
  if (!out) throw Error("write failed: " + p.string());
}

}  // namespace

OutputDir::OutputDir(const std::string& parent, const std::string& name)
    : parent_(parent), name_(name) {
  const std::string pid = std::to_string(::getpid());
  staging_ = (fs::path(parent) / ("." + name + ".tmp." + pid)).string();
  final_ = (fs::path(parent) / name).string();
  std::error_code ec;
  fs::create_directories(parent, ec);
  if (ec) throw Error("cannot create output directory " + parent + ": " + ec.message());
  fs::remove_all(staging_, ec);
  fs::create_directories(staging_, ec);
  if (ec) throw Error("cannot create " + staging_ + ": " + ec.message());
}

OutputDir::~OutputDir() {
  if (committed_) return;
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
  const fs::path old = fs::path(parent_) / ("." + name_ + ".old." + std::to_string(::getpid()));
  std::error_code ec;
  fs::remove_all(old, ec);
  const bool had = fs::exists(final_);
  if (had) {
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
  fs::remove_all(old, ec);
  return final_;
}

void write_file_atomic(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  try {
    write_text(tmp, text);
  } catch (...) {
    std::error_code ec;
    fs::remove(tmp, ec);
    throw;
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw Error("cannot rename " + tmp + " to " + path + ": " + ec.message());
  }
}

}  // namespace stiffx::crossval
