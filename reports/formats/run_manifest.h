// One run directory, one run: every command that writes an --out directory leaves a
// manifest, run.json — {"command", "version", "git_revision", "config", "config_sha256",
// "files": [...]} — committed with its files by OutputDir::commit(). A later command refuses
// (InputError, exit 2) a directory that holds another command's results unless --force, so that
// e.g. `worst-case --out D` cannot silently replace the trajectory.csv that `simulate`'s
// summary.json in D describes. Re-running the same command replaces its own results; files the
// old manifest lists and the new run does not write are removed at commit, so the directory
// never mixes two runs.
//
// The context belongs to one OutputDir, passed to its constructor (there is no process-wide
// state: two threads writing two runs — the Python module releases the GIL — cannot see each
// other's context). apps/main.cc builds it from the parsed subcommand (its name, --force and the
// parameter file; not the command line, whose --out differs between otherwise identical runs).
// Without a context (library users, `quadcert report`, tests of OutputDir) nothing is checked and
// no manifest is written.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace quadcert::reports {

struct RunContext {
  std::string command;            ///< the subcommand, e.g. "simulate"
  bool force = false;             ///< --force: replace another command's results
  std::string config;             ///< parameter file path ("" : none)
  std::string config_sha256;      ///< its SHA-256
};


/// The name of the manifest file.
inline constexpr const char* kRunManifest = "run.json";
/// File names that mark a directory as holding results when it has no manifest (written by a
/// version without run.json, or by hand).
const std::vector<std::string>& result_file_names();

/// "" when `command` may write into `dir`; else why not: `dir` has a manifest of another
/// command, an unreadable manifest, or result files and no manifest (unless its summary.json,
/// written before run.json existed, names `command` as its "command").
/// With `config` (the parameter file of this run, as given), a manifest of the same command on
/// another parameter file (compared as absolute paths) is refused too: one run of one file.
std::string check_run_dir(const std::filesystem::path& dir, const std::string& command, const std::string& config = "");

/// The files listed in `dir`'s manifest ({} when there is none or it is unreadable).
std::vector<std::string> manifest_files(const std::filesystem::path& dir);

/// The manifest text of a run of `ctx` writing `files`.
std::string manifest_json(const RunContext& ctx, const std::vector<std::string>& files);

/// `dir`'s manifest text with `added` joined to its files (a command that adds to a run directory,
/// `quadcert report`: the next run of the directory then replaces those files too); "" when `dir`
/// has no readable manifest.
std::string manifest_with_files(const std::filesystem::path& dir, const std::vector<std::string>& added);

}  // namespace quadcert::reports
