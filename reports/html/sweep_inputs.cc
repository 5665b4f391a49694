#include "reports/html/sweep_inputs.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>

#include "common/errors.h"

namespace quadcert::reports {
namespace {

using nlohmann::json;

const json& need_array_of_objects(const json& j, const char* key, const std::string& where) {
  if (!j.is_object() || !j.contains(key) || !j[key].is_array()) throw InputError(where + "." + key, "", "missing or not an array");
  for (std::size_t i = 0; i < j[key].size(); ++i)
    if (!j[key][i].is_object()) throw InputError(where + "." + key + "[" + std::to_string(i) + "]", "", "must be an object");
  return j[key];
}

std::vector<std::string> names_in(const json& arr, const char* key, const std::string& where) {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < arr.size(); ++i) {
    if (!arr[i].contains(key) || !arr[i][key].is_string() || arr[i][key].get<std::string>().empty())
      throw InputError(where + "[" + std::to_string(i) + "]." + key, "", "missing or not a non-empty string");
    out.push_back(arr[i][key].get<std::string>());
  }
  return out;
}

}  // namespace

std::vector<std::string> sweep_param_paths(const json& sweep) {
  return names_in(sweep.at("design").at("params"), "path", "sweep.json.design.params");
}

std::vector<std::string> sweep_quantity_names(const json& sweep) {
  return names_in(sweep.at("columns"), "name", "sweep.json.columns");
}

SweepInputs parse_sweep_inputs(const std::string& json_text, const std::string& csv_text, const std::string& dir) {
  const std::string jpath = (std::filesystem::path(dir) / "sweep.json").string();
  const std::string cpath = (std::filesystem::path(dir) / "sweep.csv").string();
  SweepInputs in;
  try {
    in.json = json::parse(json_text);
  } catch (const json::parse_error& e) {
    throw InputError(jpath, "", std::string("is not valid JSON (truncated or corrupt?): ") + e.what());
  }
  const json& j = in.json;
  if (!j.is_object()) throw InputError(jpath, "", "must be a JSON object");
  if (!j.contains("design") || !j["design"].is_object()) throw InputError(jpath + ".design", "", "missing or not an object");
  if (!j["design"].contains("kind") || !j["design"]["kind"].is_string())
    throw InputError(jpath + ".design.kind", "", "missing or not a string");
  const json& params = need_array_of_objects(j["design"], "params", jpath + ".design");
  const json& columns = need_array_of_objects(j, "columns", jpath);
  const auto paths = names_in(params, "path", jpath + ".design.params");
  const auto quantities = names_in(columns, "name", jpath + ".columns");
  for (const char* key : {"probabilities", "worst"})
    if (j.contains(key) && !j[key].is_null()) need_array_of_objects(j, key, jpath);

  in.points = CsvTable::parse(csv_text, cpath,
                              {.allow_infinite = true, .text_columns = {"status", "message"}, .empty_is_nan = true,
                               .booleans = true, .quoted = true});
  const CsvTable& t = in.points;
  t.column("index");
  t.text_column("status");
  t.text_column("message");
  for (const auto& p : paths) t.column(p);
  for (const auto& q : quantities) t.column(q);
  if (j["design"].contains("points") && j["design"]["points"].is_number_integer() &&
      j["design"]["points"].get<long long>() != static_cast<long long>(t.rows()))
    throw InputError(cpath, std::to_string(t.rows()) + " rows",
                     "sweep.json's design.points is " + j["design"]["points"].dump() + " (truncated or mixed-up files?)");
  const auto& index = t.column("index");
  for (std::size_t i = 0; i < t.rows(); ++i) {
    if (!(index[i] >= 0 && index[i] < 9007199254740992.0) || index[i] != std::floor(index[i]))  // < 2^53: exact integers
      throw InputError(cpath, "row " + std::to_string(i + 1) + ", index", "must be a non-negative integer");
    if (i > 0 && !(index[i] > index[i - 1]))
      throw InputError(cpath, "row " + std::to_string(i + 1) + ", index", "the rows must be in increasing index order");
  }
  std::map<std::string, long long> counts;
  const auto& status = t.text_column("status");
  for (std::size_t i = 0; i < t.rows(); ++i) {
    const auto& known = sweep_statuses();
    if (std::find(known.begin(), known.end(), status[i]) == known.end())
      throw InputError(cpath, "row " + std::to_string(i + 1) + ", status = '" + status[i] + "'", "must be one of ok, failed, timeout, invalid");
    ++counts[status[i]];
  }
  if (j.contains("counts") && j["counts"].is_object())
    for (const auto& s : sweep_statuses()) {
      const json& c = j["counts"].value(s, json());
      if (c.is_number_integer() && c.get<long long>() != counts[s])
        throw InputError(jpath + ".counts." + s, c.dump(),
                         "disagrees with sweep.csv, which has " + std::to_string(counts[s]) + " rows with status " + s);
    }
  return in;
}

}  // namespace quadcert::reports
