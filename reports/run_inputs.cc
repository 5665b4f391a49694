#include "reports/run_inputs.h"

#include <algorithm>
#include <fstream>
#include <sstream>

#include "model/errors.h"

namespace quadcert::reports {
namespace {

nlohmann::json parse_json(const std::string& text, const std::string& source) {
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(source, "", std::string("is not valid JSON (truncated or corrupt?): ") + e.what());
  }
}

const std::string& need_string(const nlohmann::json& j, const char* key, const std::string& where) {
  if (!j.is_object() || !j.contains(key) || !j[key].is_string())
    throw InputError(where + "." + key, "", "missing or not a string");
  return j[key].get_ref<const std::string&>();
}

bool safe_name(const std::string& name) {
  return !name.empty() && name.find("..") == std::string::npos && name.front() != '/';
}

}  // namespace

std::vector<std::string> csv_files_of(const nlohmann::json& summary, const std::string& source) {
  std::vector<std::string> out;
  if (!summary.is_object()) throw InputError(source, "", "must be a JSON object");
  if (!summary.contains("runs") || !summary["runs"].is_array() || summary["runs"].empty())
    throw InputError(source + ".runs", "", "missing or empty: not a summary.json written by `quadcert reproduce`");
  for (std::size_t i = 0; i < summary["runs"].size(); ++i) {
    const std::string where = source + ".runs[" + std::to_string(i) + "]";
    const auto& r = summary["runs"][i];
    const std::string& csv = need_string(r, "csv", where);
    if (!safe_name(csv)) throw InputError(where + ".csv", csv, "must be a file name inside the run directory");
    need_string(r, "role", where);
    need_string(r, "label", where);
    if (!r.contains("metrics") || !r["metrics"].is_object()) throw InputError(where + ".metrics", "", "missing");
    if (!r.contains("u_max") || !r["u_max"].is_array() || r["u_max"].size() != 3)
      throw InputError(where + ".u_max", "", "missing or not 3 numbers");
    out.push_back(csv);
  }
  if (summary.contains("fig3") && !summary["fig3"].is_null()) {
    const std::string& csv = need_string(summary["fig3"], "csv", source + ".fig3");
    if (!safe_name(csv)) throw InputError(source + ".fig3.csv", csv, "must be a file name inside the run directory");
    out.push_back(csv);
  }
  if (!summary.contains("claims") || !summary["claims"].is_array())
    throw InputError(source + ".claims", "", "missing or not an array");
  if (!summary.contains("configs") || !summary["configs"].is_array())
    throw InputError(source + ".configs", "", "missing or not an array");
  return out;
}

RunInputs parse_run_inputs(const FileTexts& files, const std::string& dir) {
  auto path_of = [&](const std::string& name) { return (std::filesystem::path(dir) / name).string(); };
  RunInputs in;
  const auto s = files.find("summary.json");
  if (s == files.end()) throw InputError(path_of("summary.json"), "", "missing: not a run directory of `quadcert reproduce`");
  in.summary = parse_json(s->second, path_of("summary.json"));
  for (const std::string& csv : csv_files_of(in.summary, path_of("summary.json"))) {
    const auto f = files.find(csv);
    if (f == files.end()) throw InputError(path_of(csv), "", "missing (summary.json refers to it)");
    in.tables.emplace(csv, CsvTable::parse(f->second, path_of(csv)));
  }
  for (const auto& [name, text] : files) {  // std::map: sorted by name
    if (name.rfind("certificate", 0) == 0 && name.size() > 5 && name.substr(name.size() - 5) == ".json") {
      NamedJson nj{name, parse_json(text, path_of(name))};
      if (!nj.json.is_object() || !nj.json.contains("checks") || !nj.json["checks"].is_array())
        throw InputError(path_of(name) + ".checks", "", "missing or not an array");
      for (std::size_t i = 0; i < nj.json["checks"].size(); ++i)
        if (!nj.json["checks"][i].is_object())
          throw InputError(path_of(name) + ".checks[" + std::to_string(i) + "]", "", "must be an object");
      in.certificates.push_back(std::move(nj));
    }
  }
  if (const auto w = files.find("worst_case.json"); w != files.end()) {
    in.worst_case = NamedJson{"worst_case.json", parse_json(w->second, path_of("worst_case.json"))};
    if (!in.worst_case->json.is_object()) throw InputError(path_of("worst_case.json"), "", "must be a JSON object");
    if (const auto d = files.find("worst_disturbance.csv"); d != files.end()) {
      in.worst_disturbance = CsvTable::parse(d->second, path_of("worst_disturbance.csv"));
      for (const char* c : {"t", "d_p", "d_q", "d_r"}) in.worst_disturbance->column(c);
    }
    if (const auto t = files.find("trajectory.csv"); t != files.end())
      in.worst_trajectory = CsvTable::parse(t->second, path_of("trajectory.csv"));
  }
  return in;
}

RunInputs load_run_dir(const std::filesystem::path& dir) {
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec))
    throw InputError("RUN_DIR", dir.string(), "is not a directory");
  auto read = [&](const std::string& name) {
    std::ifstream f(dir / name, std::ios::binary);
    if (!f) throw InputError((dir / name).string(), "", "cannot be read");
    std::ostringstream ss;
    ss << f.rdbuf();
    return ss.str();
  };
  FileTexts files;
  if (!std::filesystem::exists(dir / "summary.json"))
    throw InputError((dir / "summary.json").string(), "", "missing: not a run directory of `quadcert reproduce`");
  files["summary.json"] = read("summary.json");
  const std::string summary_path = (dir / "summary.json").string();
  for (const auto& csv : csv_files_of(parse_json(files["summary.json"], summary_path), summary_path)) {
    if (!std::filesystem::exists(dir / csv)) throw InputError((dir / csv).string(), "", "missing (summary.json refers to it)");
    files[csv] = read(csv);
  }
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (!e.is_regular_file() || name.find(".tmp") != std::string::npos) continue;
    const bool cert = name.rfind("certificate", 0) == 0 && e.path().extension() == ".json";
    if (cert || name == "worst_case.json") files[name] = read(name);
  }
  if (files.count("worst_case.json")) {
    for (const char* extra : {"worst_disturbance.csv", "trajectory.csv"})
      if (std::filesystem::exists(dir / extra)) files[extra] = read(extra);
  }
  return parse_run_inputs(files, dir.string());
}

}  // namespace quadcert::reports
