// All-or-nothing output: files are staged as temporaries in the target directory and renamed
// into place only by commit(), so a failed or interrupted run leaves no partial or corrupt file.
//
// Every staged temporary of the process is also listed in one process-wide registry, so that the
// interrupt handler (apps/interrupt.h) can remove them on SIGINT/SIGTERM: abandon_all_staged()
// takes the registry's lock, removes them and never releases the lock, so no write or commit can
// start or finish after it. A commit() holds the same lock across all its renames: an interrupt
// sees either none or all of one OutputDir's files in place.
#pragma once

#include <nlohmann/json.hpp>

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "reports/formats/run_manifest.h"

namespace quadcert::reports {

class OutputDir {
 public:
  /// Creates `dir` (and parents) if missing. Throws InputError when it cannot be created or
  /// is not a directory. With a run context, it also throws InputError when `dir` holds another
  /// run that the context may not replace (check_run_dir), and commit() writes the manifest.
  explicit OutputDir(std::filesystem::path dir, std::optional<RunContext> run = std::nullopt);
  OutputDir(const OutputDir&) = delete;
  OutputDir& operator=(const OutputDir&) = delete;
  /// Removes every staged file that was not committed, and the directories the constructor
  /// created when they are still empty (a failed run leaves no empty --out).
  ~OutputDir();

  const std::filesystem::path& path() const { return dir_; }
  /// Stages `content` for `name` (a relative path inside the directory; subdirectories are
  /// created). Throws InputError for an absolute name or one that leaves the directory ("..").
  void write(const std::string& name, const std::string& content);
  /// Renames every staged file into place (each rename is atomic on POSIX; the set is atomic
  /// with respect to interrupts).
  void commit();
  /// Names staged so far.
  std::vector<std::string> staged() const;

 private:
  struct Staged {
    std::filesystem::path tmp, final;
    std::string name;
  };
  std::filesystem::path dir_;
  std::optional<RunContext> run_;  ///< the run this directory holds (none: no manifest, no check)
  std::vector<Staged> staged_;
  std::vector<std::filesystem::path> created_;  ///< directories the constructor created (outermost first)
  bool committed_ = false;
};

/// Writes one file atomically (temporary + rename in the same directory). `flag` names the
/// option the path came from in error messages.
void write_file_atomically(const std::filesystem::path& path, const std::string& content,
                           const std::string& flag = "output file");
/// Throws InputError(flag, path, rule) unless `path` can be written as a file: not a directory,
/// its directory exists and is writable. Call it before a long run whose result goes there.
void check_writable_file(const std::filesystem::path& path, const std::string& flag);

/// What abandon_all_staged() did.
struct AbandonReport {
  std::vector<std::string> removed;    ///< temporaries removed (partial outputs)
  std::vector<std::string> committed;  ///< files this process completed before (kept)
};
/// Removes every staged temporary of the process (and the directories OutputDirs created that
/// are still empty: an interrupted run leaves no empty --out) and blocks every later write/commit forever
/// (the caller is about to exit). Safe to call from any thread that is not itself inside
/// OutputDir (the interrupt watcher thread).
AbandonReport abandon_all_staged();
/// Temporaries currently staged by the process (for tests).
std::size_t staged_count();

/// Reads a saved result file for `quadcert report` and friends. Throws InputError naming the
/// file when it is missing, unreadable, larger than `max_bytes`, or not valid JSON (with the
/// line and column of the first error).
nlohmann::json read_json_file(const std::filesystem::path& path, std::size_t max_bytes = 256u << 20);
/// Reads a whole text file (same errors as read_json_file but for the JSON part).
std::string read_text_file(const std::filesystem::path& path, std::size_t max_bytes = 256u << 20);

}  // namespace quadcert::reports
