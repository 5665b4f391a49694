// Runs the `quadcert` command as a child process for the CLI, determinism and interrupt tests.
#pragma once

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace quadcert::testing {

inline std::string quadcert_binary() { return std::string(QUADCERT_BINARY_DIR) + "/apps/quadcert"; }

/// `text` (a parameter file) without its top-level section `key:` (the key's line and the indented
/// or comment lines after it), for tests that append their own version of a section the shipped
/// file has.
inline std::string without_section(std::string text, const std::string& key) {
  const std::string head = "\n" + key + ":";
  if (const auto m = text.find(head); m != std::string::npos) {
    auto end = text.find('\n', m + 1);
    while (end != std::string::npos && end + 1 < text.size() && (text[end + 1] == ' ' || text[end + 1] == '#'))
      end = text.find('\n', end + 1);
    text.erase(m, end == std::string::npos ? std::string::npos : end - m);
  }
  return text;
}

inline std::string read_file(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline void write_file(const std::filesystem::path& p, const std::string& s) {
  std::ofstream out(p, std::ios::binary);
  out << s;
}

/// A fresh, empty directory under the build tree, unique per test.
inline std::filesystem::path scratch_dir(const std::string& name) {
  const auto d = std::filesystem::path(QUADCERT_BINARY_DIR) / "test_scratch" / (name + "." + std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

struct ProcessResult {
  int exit_code = -1;   ///< exit status (or 128 + signal when killed by one)
  std::string out, err; ///< stdout and stderr
};

/// A started child: quadcert with `args`, stdout/stderr into files of `dir`.
class Child {
 public:
  Child(const std::vector<std::string>& args, const std::filesystem::path& dir) : Child(quadcert_binary(), args, dir) {}
  /// Another program (absolute path), e.g. mpirun running quadcert.
  Child(const std::string& program, const std::vector<std::string>& args, const std::filesystem::path& dir) : dir_(dir) {
    std::vector<std::string> all{program};
    all.insert(all.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (auto& a : all) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    out_ = (dir_ / ".child.stdout").string();
    err_ = (dir_ / ".child.stderr").string();
    posix_spawn_file_actions_addopen(&fa, 1, out_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_addopen(&fa, 2, err_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    // the child must start with SIGINT/SIGTERM unblocked and at their default action
    posix_spawnattr_t attr;
    posix_spawnattr_init(&attr);
    sigset_t none, dflt;
    sigemptyset(&none);
    sigemptyset(&dflt);
    sigaddset(&dflt, SIGINT);
    sigaddset(&dflt, SIGTERM);
    posix_spawnattr_setsigmask(&attr, &none);
    posix_spawnattr_setsigdefault(&attr, &dflt);
    posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
    if (posix_spawn(&pid_, argv[0], &fa, &attr, argv.data(), environ) != 0) pid_ = -1;
    posix_spawn_file_actions_destroy(&fa);
    posix_spawnattr_destroy(&attr);
  }
  ~Child() {
    if (pid_ > 0 && !waited_) {
      ::kill(pid_, SIGKILL);
      int st = 0;
      ::waitpid(pid_, &st, 0);
    }
  }
  bool started() const { return pid_ > 0; }
  void signal(int sig) const {
    if (pid_ > 0) ::kill(pid_, sig);
  }
  /// True while the child runs.
  bool running() {
    if (waited_) return false;
    int st = 0;
    const pid_t r = ::waitpid(pid_, &st, WNOHANG);
    if (r == pid_) {
      finish(st);
      return false;
    }
    return true;
  }
  ProcessResult wait() {
    if (!waited_) {
      int st = 0;
      ::waitpid(pid_, &st, 0);
      finish(st);
    }
    res_.out = read_file(out_);
    res_.err = read_file(err_);
    std::filesystem::remove(out_);
    std::filesystem::remove(err_);
    return res_;
  }
  /// The stderr written so far.
  std::string err_so_far() const { return read_file(err_); }

 private:
  void finish(int st) {
    waited_ = true;
    res_.exit_code = WIFEXITED(st) ? WEXITSTATUS(st) : (WIFSIGNALED(st) ? 128 + WTERMSIG(st) : -1);
  }
  std::filesystem::path dir_;
  std::string out_, err_;
  pid_t pid_ = -1;
  bool waited_ = false;
  ProcessResult res_;
};

/// Runs quadcert with `args` to completion (stdout/stderr captured via files in `dir`).
inline ProcessResult run_quadcert(const std::vector<std::string>& args, const std::filesystem::path& dir) {
  Child c(args, dir);
  if (!c.started()) return {};
  return c.wait();
}

/// Every regular file under `dir`, relative, sorted (hidden ones included).
inline std::vector<std::string> files_under(const std::filesystem::path& dir) {
  std::vector<std::string> out;
  std::error_code ec;
  if (!std::filesystem::exists(dir, ec)) return out;
  // Another process may create, rename or remove files meanwhile (a running sweep's atomic
  // checkpoint writes): an entry that vanishes is skipped, never an exception.
  std::filesystem::recursive_directory_iterator it(dir, ec), end;
  for (; !ec && it != end; it.increment(ec)) {
    std::error_code fe;
    if (!it->is_regular_file(fe) || fe) continue;
    const std::filesystem::path rel = it->path().lexically_relative(dir);
    if (!rel.empty()) out.push_back(rel.string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

/// True when `quadcert SUB --help` succeeds (the subcommand exists in this build).
inline bool has_subcommand(const std::string& sub, const std::filesystem::path& dir) {
  return run_quadcert({sub, "--help"}, dir).exit_code == 0;
}

}  // namespace quadcert::testing
