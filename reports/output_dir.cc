#include "reports/output_dir.h"

#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <system_error>

#include "model/errors.h"

namespace quadcert::reports {
namespace fs = std::filesystem;

namespace {
fs::path temp_name(const fs::path& final) {
  return final.parent_path() / ("." + final.filename().string() + ".tmp." + std::to_string(::getpid()));
}

void write_raw(const fs::path& p, const std::string& content) {
  std::FILE* f = std::fopen(p.c_str(), "wb");
  if (!f) throw InputError("--out", p.parent_path().string(), "cannot create a file in this directory");
  const bool ok = std::fwrite(content.data(), 1, content.size(), f) == content.size();
  const bool flushed = std::fflush(f) == 0 && ::fsync(::fileno(f)) == 0;
  const bool closed = std::fclose(f) == 0;
  if (!ok || !flushed || !closed) {
    std::error_code ec;
    fs::remove(p, ec);
    throw NumericalError("could not write " + p.string() + " (disk full?)");
  }
}
}  // namespace

OutputDir::OutputDir(fs::path dir) : dir_(std::move(dir)) {
  std::error_code ec;
  if (fs::exists(dir_, ec) && !fs::is_directory(dir_, ec))
    throw InputError("--out", dir_.string(), "exists and is not a directory");
  fs::create_directories(dir_, ec);
  if (ec) throw InputError("--out", dir_.string(), "cannot create the directory (" + ec.message() + ")");
}

OutputDir::~OutputDir() {
  if (committed_) return;
  std::error_code ec;
  for (const Staged& s : staged_) fs::remove(s.tmp, ec);
}

void OutputDir::write(const std::string& name, const std::string& content) {
  Staged s{{}, dir_ / name, name};
  std::error_code ec;
  fs::create_directories(s.final.parent_path(), ec);
  if (ec) throw InputError("--out", s.final.parent_path().string(), "cannot create the directory (" + ec.message() + ")");
  s.tmp = temp_name(s.final);
  write_raw(s.tmp, content);
  staged_.push_back(std::move(s));
}

void OutputDir::commit() {
  for (const Staged& s : staged_) {
    std::error_code ec;
    fs::rename(s.tmp, s.final, ec);
    if (ec) throw NumericalError("could not move " + s.tmp.string() + " into place: " + ec.message());
  }
  committed_ = true;
}

std::vector<std::string> OutputDir::staged() const {
  std::vector<std::string> out;
  for (const Staged& s : staged_) out.push_back(s.name);
  return out;
}

void write_file_atomically(const fs::path& path, const std::string& content) {
  const fs::path tmp = temp_name(path);
  write_raw(tmp, content);
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw NumericalError("could not move " + tmp.string() + " into place");
  }
}

}  // namespace quadcert::reports
