// All-or-nothing output: files are staged as temporaries in the target directory and renamed
// into place only by commit(), so a failed or interrupted run leaves no partial or corrupt file.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace quadcert::reports {

class OutputDir {
 public:
  /// Creates `dir` (and parents) if missing. Throws InputError when it cannot be created or
  /// is not a directory.
  explicit OutputDir(std::filesystem::path dir);
  OutputDir(const OutputDir&) = delete;
  OutputDir& operator=(const OutputDir&) = delete;
  /// Removes every staged file that was not committed.
  ~OutputDir();

  const std::filesystem::path& path() const { return dir_; }
  /// Stages `content` for `name` (a relative path; subdirectories are created).
  void write(const std::string& name, const std::string& content);
  /// Renames every staged file into place (each rename is atomic on POSIX).
  void commit();
  /// Names staged so far.
  std::vector<std::string> staged() const;

 private:
  struct Staged {
    std::filesystem::path tmp, final;
    std::string name;
  };
  std::filesystem::path dir_;
  std::vector<Staged> staged_;
  bool committed_ = false;
};

/// Writes one file atomically (temporary + rename in the same directory).
void write_file_atomically(const std::filesystem::path& path, const std::string& content);

}  // namespace quadcert::reports
