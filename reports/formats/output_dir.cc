#include "reports/formats/output_dir.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <mutex>
#include <set>
#include <sstream>
#include <system_error>

#include "common/errors.h"
#include "reports/formats/run_manifest.h"

namespace quadcert::reports {
namespace fs = std::filesystem;

namespace {

// The process-wide registry of staged temporaries (see output_dir.h).
struct Registry {
  std::mutex mu;
  std::set<std::string> temps;
  std::vector<std::string> committed;
  /// Directories an OutputDir created that hold no committed file yet (deepest last): removed,
  /// when empty, on an interrupt — an interrupted run leaves no empty --out behind.
  std::vector<std::string> created_dirs;
};
Registry& registry() {
  static Registry* r = new Registry;  // never destroyed: usable until _exit, from any thread
  return *r;
}

fs::path temp_name(const fs::path& final) {
  return final.parent_path() / ("." + final.filename().string() + ".tmp." + std::to_string(::getpid()));
}

// Writes `content` to `p` and syncs it. Caller holds the registry lock and has registered `p`.
// `flag` names the option the directory came from in the message.
void write_raw(const fs::path& p, const std::string& content, const std::string& flag) {
  std::FILE* f = std::fopen(p.c_str(), "wb");
  if (!f) throw InputError(flag, p.parent_path().string(), "cannot create a file in this directory");
  const bool ok = std::fwrite(content.data(), 1, content.size(), f) == content.size();
  const bool flushed = std::fflush(f) == 0 && ::fsync(::fileno(f)) == 0;
  const bool closed = std::fclose(f) == 0;
  if (!ok || !flushed || !closed) {
    std::error_code ec;
    fs::remove(p, ec);
    throw NumericalError("could not write " + p.string() + " (disk full?)");
  }
}

// Registers, then writes, a temporary; unregisters it again when the write fails.
void stage(const fs::path& tmp, const std::string& content, const std::string& flag = "--out") {
  Registry& r = registry();
  std::lock_guard<std::mutex> lock(r.mu);
  r.temps.insert(tmp.string());
  try {
    write_raw(tmp, content, flag);
  } catch (...) {
    r.temps.erase(tmp.string());
    throw;
  }
}

bool escapes(const fs::path& name) {
  if (name.empty() || name.is_absolute() || name.has_root_name() || name.has_root_directory()) return true;
  for (const auto& part : name)
    if (part == "..") return true;
  return false;
}

}  // namespace

OutputDir::OutputDir(fs::path dir, std::optional<RunContext> run) : dir_(std::move(dir)), run_(std::move(run)) {
  std::error_code ec;
  if (dir_.empty()) throw InputError("--out", "", "must name a directory");
  if (fs::exists(dir_, ec) && !fs::is_directory(dir_, ec))
    throw InputError("--out", dir_.string(), "exists and is not a directory");
  if (run_ && !run_->force)
    if (const std::string why = check_run_dir(dir_, run_->command, run_->config); !why.empty())
      throw InputError("--out", dir_.string(), why);
  // the directories this creates (the missing ancestors of dir_, outermost first), so that a run
  // that never commits leaves no empty --out behind
  for (fs::path p = dir_; !p.empty() && !fs::exists(p, ec); p = p.parent_path()) {
    created_.insert(created_.begin(), p);
    if (p == p.parent_path()) break;
  }
  fs::create_directories(dir_, ec);
  if (ec) throw InputError("--out", dir_.string(), "cannot create the directory (" + ec.message() + ")");
  Registry& r = registry();
  std::lock_guard<std::mutex> lock(r.mu);
  for (const fs::path& p : created_) r.created_dirs.push_back(p.string());
}

namespace {
// Removes the directories of `dirs` that are empty, deepest first (never a non-empty one).
void remove_empty_dirs(const std::vector<std::string>& dirs) {
  for (auto it = dirs.rbegin(); it != dirs.rend(); ++it) {
    std::error_code ec;
    if (fs::is_directory(*it, ec) && fs::is_empty(*it, ec)) fs::remove(*it, ec);
  }
}
// Drops `created` from the registry's list (the caller holds the lock).
void forget_created(Registry& r, const std::vector<fs::path>& created) {
  for (const fs::path& p : created) {
    const auto it = std::find(r.created_dirs.begin(), r.created_dirs.end(), p.string());
    if (it != r.created_dirs.end()) r.created_dirs.erase(it);
  }
}
}  // namespace

OutputDir::~OutputDir() {
  if (committed_) return;
  Registry& r = registry();
  std::lock_guard<std::mutex> lock(r.mu);
  std::error_code ec;
  for (const Staged& s : staged_) {
    fs::remove(s.tmp, ec);
    r.temps.erase(s.tmp.string());
  }
  // a run that failed before its commit leaves no directory it created
  std::vector<std::string> mine;
  for (const fs::path& p : created_) mine.push_back(p.string());
  remove_empty_dirs(mine);
  forget_created(r, created_);
}

void OutputDir::write(const std::string& name, const std::string& content) {
  if (escapes(fs::path(name))) throw InputError("output file", name, "must be a relative path inside --out");
  Staged s{{}, dir_ / name, name};
  std::error_code ec;
  fs::create_directories(s.final.parent_path(), ec);
  if (ec) throw InputError("--out", s.final.parent_path().string(), "cannot create the directory (" + ec.message() + ")");
  s.tmp = temp_name(s.final);
  for (const Staged& o : staged_)
    if (o.tmp == s.tmp) throw std::logic_error("OutputDir::write: " + name + " staged twice");
  stage(s.tmp, content);
  staged_.push_back(std::move(s));
}

void OutputDir::commit() {
  // the manifest (run.json) goes in with the files; files of the previous run not rewritten go out
  std::vector<std::string> stale;
  if (const RunContext* ctx = run_ ? &*run_ : nullptr) {
    for (const auto& old : manifest_files(dir_)) {
      bool rewritten = old == kRunManifest;
      for (const Staged& s : staged_) rewritten = rewritten || s.name == old;
      if (!rewritten && !escapes(fs::path(old))) stale.push_back(old);
    }
    std::vector<std::string> names = staged();
    names.push_back(kRunManifest);
    write(kRunManifest, manifest_json(*ctx, names));
  } else if (!staged_.empty()) {
    // a command without a run of its own (`quadcert report`) adds its files to the run's manifest,
    // so that the directory's next run replaces them as well (no stale index.html of another run)
    bool has_manifest = false;
    for (const Staged& s : staged_) has_manifest = has_manifest || s.name == kRunManifest;
    if (!has_manifest)
      if (const std::string m = manifest_with_files(dir_, staged()); !m.empty()) write(kRunManifest, m);
  }
  Registry& r = registry();
  std::lock_guard<std::mutex> lock(r.mu);
  for (const Staged& s : staged_) {
    std::error_code ec;
    fs::rename(s.tmp, s.final, ec);
    if (ec) throw NumericalError("could not move " + s.tmp.string() + " into place: " + ec.message());
    r.temps.erase(s.tmp.string());
    r.committed.push_back(s.final.string());
  }
  for (const auto& name : stale) {
    std::error_code ec;
    fs::remove(dir_ / name, ec);
  }
  forget_created(r, created_);  // it holds this run's files now
  committed_ = true;
}

std::vector<std::string> OutputDir::staged() const {
  std::vector<std::string> out;
  for (const Staged& s : staged_) out.push_back(s.name);
  return out;
}

void check_writable_file(const fs::path& path, const std::string& flag) {
  std::error_code ec;
  if (path.empty()) throw InputError(flag, "", "must name a file");
  if (fs::is_directory(path, ec)) throw InputError(flag, path.string(), "is a directory, not a file");
  // the directory may not exist yet (e.g. inside --out): its nearest existing ancestor must be a
  // writable directory, in which write_file_atomically() will create the rest
  fs::path dir = path.parent_path().empty() ? fs::path(".") : path.parent_path();
  while (!fs::exists(dir, ec)) {
    const fs::path up = dir.parent_path();
    if (up.empty()) { dir = "."; break; }
    if (up == dir) break;
    dir = up;
  }
  if (!fs::is_directory(dir, ec)) throw InputError(flag, path.string(), dir.string() + " is not a directory");
  if (::access(dir.c_str(), W_OK) != 0) throw InputError(flag, path.string(), "the directory " + dir.string() + " is not writable");
}

void write_file_atomically(const fs::path& path, const std::string& content, const std::string& flag) {
  std::error_code ec;
  if (!path.parent_path().empty()) fs::create_directories(path.parent_path(), ec);
  if (ec) throw InputError(flag, path.string(), "cannot create its directory (" + ec.message() + ")");
  const fs::path tmp = temp_name(path);
  stage(tmp, content, flag);
  Registry& r = registry();
  std::lock_guard<std::mutex> lock(r.mu);
  fs::rename(tmp, path, ec);
  r.temps.erase(tmp.string());
  if (ec) {
    fs::remove(tmp, ec);
    throw NumericalError("could not move " + tmp.string() + " into place");
  }
  r.committed.push_back(path.string());
}

AbandonReport abandon_all_staged() {
  Registry& r = registry();
  r.mu.lock();  // never unlocked: the process is about to exit, nothing may be written any more
  AbandonReport out;
  for (const std::string& t : r.temps) {
    std::error_code ec;
    fs::remove(t, ec);
    out.removed.push_back(t);
  }
  r.temps.clear();
  remove_empty_dirs(r.created_dirs);  // an --out created for a run that never committed
  out.committed = r.committed;
  return out;
}

std::size_t staged_count() {
  Registry& r = registry();
  std::lock_guard<std::mutex> lock(r.mu);
  return r.temps.size();
}

std::string read_text_file(const fs::path& path, std::size_t max_bytes) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw InputError(path.string(), "", "does not exist");
  if (fs::is_directory(path, ec)) throw InputError(path.string(), "", "is a directory, not a file");
  const auto size = fs::file_size(path, ec);
  if (!ec && size > max_bytes)
    throw InputError(path.string(), std::to_string(size) + " bytes", "is larger than " + std::to_string(max_bytes) + " bytes");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string(), "", "cannot be opened for reading");
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw InputError(path.string(), "", "could not be read");
  return ss.str();
}

nlohmann::json read_json_file(const fs::path& path, std::size_t max_bytes) {
  const std::string text = read_text_file(path, max_bytes);
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    // e.byte is the 1-based offset of the first bad byte
    Problem p{path.string(), "", "is not valid JSON (" + std::string(e.what()) + ")"};
    int line = 1, column = 1;
    for (std::size_t i = 0; i + 1 < e.byte && i < text.size(); ++i) {
      if (text[i] == '\n') { ++line; column = 1; } else { ++column; }
    }
    p.line = line;
    p.column = column;
    throw InputError(Problems{p});
  }
}

}  // namespace quadcert::reports
