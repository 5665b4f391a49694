#include "reports/formats/run_manifest.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <system_error>

#include "reports/formats/build_info.h"

namespace quadcert::reports {
namespace fs = std::filesystem;
namespace {

std::optional<nlohmann::json> read_manifest(const fs::path& dir, bool& unreadable) {
  unreadable = false;
  std::error_code ec;
  const fs::path p = dir / kRunManifest;
  if (!fs::exists(p, ec)) return std::nullopt;
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  nlohmann::json j = nlohmann::json::parse(ss.str(), nullptr, /*allow_exceptions=*/false);
  if (!in || j.is_discarded() || !j.is_object() || !j.contains("command") || !j["command"].is_string()) {
    unreadable = true;
    return std::nullopt;
  }
  return j;
}

}  // namespace


const std::vector<std::string>& result_file_names() {
  static const std::vector<std::string> names{"summary.json",  "certificate.json",      "worst_case.json",
                                              "margins.json",  "trajectory.csv",        "worst_disturbance.csv",
                                              "index.html",    "certificate_paper_s2.json", "sweep.csv",
                                              "sweep.json",    "tune.json",             "tuned.yaml"};
  return names;
}

namespace {
/// The absolute, normalised form of a parameter file's path ("" for none).
std::string absolute_config(const std::string& path) {
  if (path.empty()) return {};
  std::error_code ec;
  const fs::path a = fs::weakly_canonical(fs::absolute(path, ec), ec);
  return ec ? fs::absolute(path).lexically_normal().string() : a.string();
}
}  // namespace

std::string check_run_dir(const fs::path& dir, const std::string& command, const std::string& config) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return {};
  bool unreadable = false;
  const auto m = read_manifest(dir, unreadable);
  if (unreadable) return std::string("holds a run.json that is not a quadcert manifest");
  if (m) {
    const std::string other = (*m)["command"].get<std::string>();
    if (other == command) {
      // the same command: a re-run of the same file (edited or not) replaces it; another file's
      // run is not overwritten silently
      const std::string was = m->contains("config_path") && (*m)["config_path"].is_string()
                                  ? (*m)["config_path"].get<std::string>() : std::string();
      if (config.empty() || was.empty() || was == absolute_config(config)) return {};
      return "holds the results of `quadcert " + other + "` on " + was +
             " (see its run.json); one run directory holds one run of one file: use another --out or --force to replace them";
    }
    return "holds the results of `quadcert " + other + "` (see its run.json); use another --out or --force to replace them";
  }
  // no manifest: a run directory of a version before run.json; its summary.json may still say
  // which command wrote it ("command": "quadcert reproduce")
  if (fs::is_regular_file(dir / "summary.json", ec)) {
    std::ifstream in(dir / "summary.json", std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    const nlohmann::json j = nlohmann::json::parse(ss.str(), nullptr, /*allow_exceptions=*/false);
    if (!j.is_discarded() && j.is_object() && j.contains("command") && j["command"].is_string()) {
      const std::string c = j["command"].get<std::string>();
      if (c == command || c == "quadcert " + command) return {};
    }
  }
  for (const auto& name : result_file_names())
    if (fs::exists(dir / name, ec))
      return "holds results (" + name + ") of a run without a run.json manifest; use another --out or --force to replace them";
  return {};
}

std::vector<std::string> manifest_files(const fs::path& dir) {
  bool unreadable = false;
  const auto m = read_manifest(dir, unreadable);
  std::vector<std::string> out;
  if (!m || !m->contains("files") || !(*m)["files"].is_array()) return out;
  for (const auto& f : (*m)["files"])
    if (f.is_string()) out.push_back(f.get<std::string>());
  return out;
}

std::string manifest_json(const RunContext& ctx, const std::vector<std::string>& files) {
  std::vector<std::string> sorted = files;
  std::sort(sorted.begin(), sorted.end());
  const nlohmann::json j = {{"command", ctx.command},
                            {"version", tool_version()},
                            {"git_revision", git_revision()},
                            {"config", ctx.config},
                            {"config_path", absolute_config(ctx.config)},
                            {"config_sha256", ctx.config_sha256},
                            {"files", sorted}};
  return j.dump(2) + "\n";
}

std::string manifest_with_files(const fs::path& dir, const std::vector<std::string>& added) {
  bool unreadable = false;
  auto m = read_manifest(dir, unreadable);
  if (!m) return {};
  std::vector<std::string> files = manifest_files(dir);
  for (const auto& f : added)
    if (std::find(files.begin(), files.end(), f) == files.end()) files.push_back(f);
  std::sort(files.begin(), files.end());
  (*m)["files"] = files;
  return m->dump(2) + "\n";
}

}  // namespace quadcert::reports
