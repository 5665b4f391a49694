#include "reports/html/run_inputs.h"

#include <algorithm>
#include <fstream>
#include <sstream>

#include "common/errors.h"
#include "reports/formats/certificate_json.h"
#include "reports/formats/run_manifest.h"
#include "reports/html/sweep_inputs.h"
#include "reports/formats/tune_outputs.h"
#include "reports/formats/tune_json.h"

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

std::vector<std::string> files_of_margins(const nlohmann::json& m, const std::string& source) {
  if (!m.is_object()) throw InputError(source, "", "must be a JSON object");
  if (!m.contains("margins") || !m["margins"].is_array())
    throw InputError(source + ".margins", "", "missing or not an array: not a margins.json written by `quadcert margins`");
  std::vector<std::string> out;
  for (std::size_t i = 0; i < m["margins"].size(); ++i) {
    const std::string where = source + ".margins[" + std::to_string(i) + "]";
    const auto& r = m["margins"][i];
    need_string(r, "margin", where);
    for (const char* key : {"scan_csv", "edge_trajectory_csv"}) {
      const std::string& f = need_string(r, key, where);
      if (!safe_name(f)) throw InputError(where + "." + key, f, "must be a file name inside the run directory");
      out.push_back(f);
    }
  }
  if (m.contains("motors") && !m["motors"].is_null()) {
    if (!m["motors"].is_object()) throw InputError(source + ".motors", "", "must be an object");
    if (!m["motors"].contains("vertices") || !m["motors"]["vertices"].is_array())
      throw InputError(source + ".motors.vertices", "", "missing or not an array");
    out.push_back("torque_distance.csv");
  }
  return out;
}

namespace {

std::vector<std::string> roa_cell_files(const nlohmann::json& r, const std::string& source) {
  if (!r.is_object()) throw InputError(source, "", "must be a JSON object");
  if (!r.contains("slices") || !r["slices"].is_array()) throw InputError(source + ".slices", "", "missing or not an array");
  std::vector<std::string> out;
  for (std::size_t i = 0; i < r["slices"].size(); ++i) {
    const std::string& name = need_string(r["slices"][i], "name", source + ".slices[" + std::to_string(i) + "]");
    const std::string f = "roa_cells_" + name + ".csv";
    if (!safe_name(f) || name.find('/') != std::string::npos)
      throw InputError(source + ".slices[" + std::to_string(i) + "].name", name, "must make a file name inside the run directory");
    out.push_back(f);
  }
  return out;
}

/// run.json's "files" (checked: an object with a command and an array of safe names).
std::vector<std::string> manifest_file_list(const nlohmann::json& m, const std::string& source) {
  if (!m.is_object()) throw InputError(source, "", "must be a JSON object");
  need_string(m, "command", source);
  if (!m.contains("files") || !m["files"].is_array()) throw InputError(source + ".files", "", "missing or not an array");
  std::vector<std::string> out;
  for (std::size_t i = 0; i < m["files"].size(); ++i) {
    const auto& f = m["files"][i];
    if (!f.is_string() || !safe_name(f.get<std::string>()))
      throw InputError(source + ".files[" + std::to_string(i) + "]", f.dump(), "must be a file name inside the run directory");
    out.push_back(f.get<std::string>());
  }
  return out;
}

/// Files a report never reads even when run.json lists them (the page itself).
bool not_an_input(const std::string& name) { return name == "index.html" || name == kRunManifest; }

}  // namespace

RunInputs parse_run_inputs(const FileTexts& files, const std::string& dir) {
  auto path_of = [&](const std::string& name) { return (std::filesystem::path(dir) / name).string(); };
  auto text_of = [&](const std::string& name, const std::string& referrer) -> const std::string& {
    const auto f = files.find(name);
    if (f == files.end()) throw InputError(path_of(name), "", "missing (" + referrer + " refers to it)");
    return f->second;
  };
  RunInputs in;
  in.command = "reproduce";
  if (const auto m = files.find(kRunManifest); m != files.end()) {
    in.manifest = parse_json(m->second, path_of(kRunManifest));
    for (const std::string& f : manifest_file_list(*in.manifest, path_of(kRunManifest)))
      if (!not_an_input(f)) text_of(f, kRunManifest);  // every listed file is there
    in.command = (*in.manifest)["command"].get<std::string>();
  }
  const auto s = files.find("summary.json");
  if (s == files.end() && !in.manifest)
    throw InputError(path_of("summary.json"), "", "missing, and no run.json: not a run directory of quadcert");
  if (s != files.end()) {
    in.summary = parse_json(s->second, path_of("summary.json"));
    if (!in.summary.is_object()) throw InputError(path_of("summary.json"), "", "must be a JSON object");
    if (in.summary.contains("runs") || !in.manifest) {
      for (const std::string& csv : csv_files_of(in.summary, path_of("summary.json")))
        in.tables.emplace(csv, CsvTable::parse(text_of(csv, "summary.json"), path_of(csv)));
    } else if (in.summary.contains("metrics")) {  // simulate: one run, its trajectory.csv
      if (!in.summary["metrics"].is_object()) throw InputError(path_of("summary.json") + ".metrics", "", "must be an object");
      const std::string csv = "trajectory.csv";
      CsvTable t = CsvTable::parse(text_of(csv, "summary.json"), path_of(csv));
      for (const char* c : {"t", "phi", "theta", "psi", "phi_d", "theta_d", "psi_d", "u1_p", "u1_q", "u1_r"}) t.column(c);
      in.tables.emplace(csv, std::move(t));
    } else {
      throw InputError(path_of("summary.json"), "", "has neither runs (reproduce) nor metrics (simulate)");
    }
  }
  for (const auto& [name, text] : files) {  // std::map: sorted by name
    if (name.rfind("certificate", 0) == 0 && name.find('/') == std::string::npos && name.size() > 5 &&
        name.substr(name.size() - 5) == ".json") {
      NamedJson nj{name, parse_json(text, path_of(name))};
      if (!nj.json.is_object() || !nj.json.contains("checks") || !nj.json["checks"].is_array())
        throw InputError(path_of(name) + ".checks", "", "missing or not an array");
      for (std::size_t i = 0; i < nj.json["checks"].size(); ++i)
        if (!nj.json["checks"][i].is_object())
          throw InputError(path_of(name) + ".checks[" + std::to_string(i) + "]", "", "must be an object");
      try {  // the bound-vs-simulation curves (certificate_json.h), read again by the certificate section
        (void)series_from_json(nj.json);
      } catch (const InputError& e) {
        Problems p = e.problems();
        for (Problem& q : p) q.field = path_of(name) + "." + q.field;
        throw InputError(p);
      }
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
  if (const auto rj = files.find("reach.json"); rj != files.end()) {
    ReachInputs ri;
    ri.json = parse_json(rj->second, path_of("reach.json"));
    if (!ri.json.is_object() || !ri.json.contains("rows") || !ri.json["rows"].is_array())
      throw InputError(path_of("reach.json") + ".rows", "", "missing or not an array: not a reach.json written by `quadcert reach`");
    CsvParseOptions infinite;
    infinite.allow_infinite = true;  // a bound the tube could not give is ±inf (e.g. d − d̂ before the observer's bound starts)
    ri.tube = CsvTable::parse(text_of("reach.csv", "reach.json"), path_of("reach.csv"), infinite);
    for (const char* c : {"t_lo", "t_hi", "attitude_error_roll_lo", "attitude_error_roll_hi"}) ri.tube.column(c);
    for (const char* f : {"reach_attack.csv", "reach_run.csv"})
      if (const auto t = files.find(f); t != files.end()) {
        CsvTable table = CsvTable::parse(t->second, path_of(f));
        for (const char* c : {"t", "err_roll", "err_pitch", "err_yaw"}) table.column(c);
        (std::string(f) == "reach_run.csv" ? ri.run : ri.attack) = std::move(table);
      }
    in.reach = std::move(ri);
  }
  if (const auto m = files.find("margins.json"); m != files.end()) {
    MarginsInputs mi;
    mi.json = parse_json(m->second, path_of("margins.json"));
    const auto referred = files_of_margins(mi.json, path_of("margins.json"));
    for (const std::string& f : referred) text_of(f, "margins.json");  // each named file is there
    if (mi.json.contains("motors") && !mi.json["motors"].is_null()) {
      mi.torque_distance = CsvTable::parse(text_of("torque_distance.csv", "margins.json"), path_of("torque_distance.csv"));
      for (const char* c : {"t", "distance"}) mi.torque_distance->column(c);
    }
    for (const auto& r : mi.json["margins"]) {
      const std::string scan = r["scan_csv"].get<std::string>(), edge = r["edge_trajectory_csv"].get<std::string>();
      CsvTable t = CsvTable::parse(text_of(scan, "margins.json"), path_of(scan), {.allow_infinite = true, .text_columns = {"phase"}});
      for (const char* c : {"value", "metric", "pass"}) t.column(c);
      mi.scans.emplace(scan, std::move(t));
      mi.edges.emplace(edge, CsvTable::parse(text_of(edge, "margins.json"), path_of(edge)));
    }
    in.margins = std::move(mi);
  }
  if (const auto r = files.find("roa.json"); r != files.end()) {
    RoaInputs ri;
    ri.json = parse_json(r->second, path_of("roa.json"));
    const auto cells = roa_cell_files(ri.json, path_of("roa.json"));
    for (std::size_t i = 0; i < cells.size(); ++i) {
      CsvTable t = CsvTable::parse(text_of(cells[i], "roa.json"), path_of(cells[i]));
      for (const char* c : {"ix", "iy", "x", "y", "scm_basin"}) t.column(c);
      const std::string name = ri.json["slices"][i]["name"].get<std::string>();
      ri.cells.emplace(name, std::move(t));
      if (const auto f = files.find("roa_slice_" + name + ".csv"); f != files.end()) {  // written since the report draws it
        CsvTable sm = CsvTable::parse(f->second, path_of(f->first));
        for (const char* c : {"x", "y", "outcome"}) sm.column(c);
        ri.samples.emplace(name, std::move(sm));
      }
    }
    in.roa = std::move(ri);
  }
  if (const auto j = files.find("sweep.json"); j != files.end())
    in.sweep = parse_sweep_inputs(j->second, text_of("sweep.csv", "sweep.json"), dir);
  if (const auto j = files.find("tune.json"); j != files.end()) {
    const nlohmann::json tj = parse_json(j->second, path_of("tune.json"));
    TuneInputs ti;
    ti.result = read_tune_json(tj);
    ti.trajectories = read_tune_trajectories(tj, [&](const std::string& f) { return text_of(f, "tune.json"); });
    in.tune = std::move(ti);
  }
  if (const auto j = files.find("log.json"); j != files.end()) {
    FlightLogInputs li;
    li.json = parse_json(j->second, path_of("log.json"));
    if (!li.json.is_object() || !li.json.contains("topics") || !li.json.contains("file"))
      throw InputError(path_of("log.json"), "", "not a log.json written by `quadcert log` (no file or topics)");
    if (li.json.contains("identification") && !li.json["identification"].is_null()) {
      li.signals = CsvTable::parse(text_of("flight_signals.csv", "log.json"), path_of("flight_signals.csv"));
      for (const char* c : {"t", "phi", "theta", "psi", "phi_d", "theta_d", "psi_d", "p", "q", "r", "tau_p", "tau_q", "tau_r", "d_p", "d_q", "d_r"})
        (void)li.signals->column(c);
    }
    in.flight_log = std::move(li);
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
  auto read_if_there = [&](FileTexts& files, const std::string& name) {
    if (!files.count(name) && std::filesystem::is_regular_file(dir / name, ec)) files[name] = read(name);
  };
  FileTexts files;
  const bool has_manifest = std::filesystem::exists(dir / kRunManifest);
  if (has_manifest) {
    files[kRunManifest] = read(kRunManifest);
    const std::string src = (dir / kRunManifest).string();
    for (const auto& f : manifest_file_list(parse_json(files[kRunManifest], src), src)) {
      if (not_an_input(f)) continue;
      if (!std::filesystem::exists(dir / f)) throw InputError((dir / f).string(), "", "missing (run.json lists it)");
      files[f] = read(f);
    }
  } else if (!std::filesystem::exists(dir / "summary.json")) {
    throw InputError((dir / "summary.json").string(), "", "missing, and no run.json: not a run directory of quadcert");
  }
  read_if_there(files, "summary.json");
  if (files.count("summary.json")) {
    const std::string summary_path = (dir / "summary.json").string();
    const auto summary = parse_json(files["summary.json"], summary_path);
    if (summary.is_object() && (summary.contains("runs") || !has_manifest))
      for (const auto& csv : csv_files_of(summary, summary_path)) {
        if (!std::filesystem::exists(dir / csv)) throw InputError((dir / csv).string(), "", "missing (summary.json refers to it)");
        files[csv] = read(csv);
      }
  }
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (!e.is_regular_file() || name.find(".tmp") != std::string::npos) continue;
    const bool cert = name.rfind("certificate", 0) == 0 && e.path().extension() == ".json";
    if (cert || name == "worst_case.json" || name == "margins.json" || name == "roa.json" || name == "sweep.json" ||
        name == "tune.json" || name == "log.json" || name == "reach.json")
      read_if_there(files, name);
  }
  if (files.count("sweep.json")) read_if_there(files, "sweep.csv");
  if (files.count("log.json")) read_if_there(files, "flight_signals.csv");
  if (files.count("reach.json"))
    for (const char* extra : {"reach.csv", "reach_attack.csv", "reach_run.csv"}) read_if_there(files, extra);
  if (files.count("tune.json"))
    for (const char* extra : {"tune_before.csv", "tune_after.csv"}) read_if_there(files, extra);
  if (files.count("worst_case.json"))
    for (const char* extra : {"worst_disturbance.csv", "trajectory.csv"}) read_if_there(files, extra);
  if (files.count("margins.json")) {
    const std::string src = (dir / "margins.json").string();
    for (const auto& f : files_of_margins(parse_json(files["margins.json"], src), src)) read_if_there(files, f);
  }
  if (files.count("roa.json")) {
    const std::string src = (dir / "roa.json").string();
    for (const auto& f : roa_cell_files(parse_json(files["roa.json"], src), src)) {
      read_if_there(files, f);
      read_if_there(files, "roa_slice_" + f.substr(std::string("roa_cells_").size()));
    }
  }
  return parse_run_inputs(files, dir.string());
}

}  // namespace quadcert::reports
