// The data of the interactive HTML report: read back from an output folder's own files, so the
// page shows what is on disk, whichever command wrote it.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include "io/json_fields.h"
#include "report/html_page.h"
#include "stsopt/io.h"
#include "stsopt/report.h"
#include "util/human_units.h"

namespace stsopt {
namespace {

namespace fs = std::filesystem;
using io::Json;
using Ordered = nlohmann::ordered_json;

std::string InFolder(const std::string& directory, const std::string& file) {
  return (fs::path(directory) / file).string();
}

bool ReadJsonFile(const std::string& path, Json* document, std::string* error) {
  std::string text;
  if (!io::ReadTextFile(path, "file", &text, error)) return false;
  std::string reason;
  if (!io::ParseDocument(text, document, &reason)) return io::Fail(error, path + ": " + reason);
  return true;
}

// `path: field: reason`, for a field of a file read here.
bool FieldError(const std::string& path, std::string* error) {
  *error = path + ": " + *error;
  return false;
}

Ordered UnitJson(const util::Unit& unit) { return Ordered{{"name", unit.name}, {"si", unit.si}}; }

Ordered StacksJson(const std::vector<Stack>& stacks) {
  Ordered json = Ordered::array();
  for (const Stack& s : stacks) json.push_back({s.from, s.to, s.height});
  return json;
}

// What the animation draws around the payload: the rail, the rest points, the stacks (and the
// profile the payload point must clear, every stack widened by half the container) and the box.
Ordered SceneJson(const Scenario& scenario) {
  Ordered scene{{"rail_height", scenario.rail_height},
                {"start", {{"x", scenario.start.x}, {"depth", scenario.start.depth}}},
                {"end", {{"x", scenario.end.x}, {"depth", scenario.end.depth}}},
                {"stacks", StacksJson(scenario.stacks)},
                {"footprint_stacks", StacksJson(scenario.FootprintStacks())},
                {"clearance", scenario.limits.clearance}};
  scene["container"] = scenario.container ? Ordered{{"width", scenario.container->width},
                                                    {"height", scenario.container->height}}
                                          : Ordered();
  return scene;
}

// solution.json's trajectory ({"columns": [...], "rows": [[...], ...]}) as one array per column,
// the file's numbers as they are (ReadSolution has checked them against the NLP point).
bool TrajectoryJson(const Json& document, const std::string& path, Ordered* trajectory,
                    std::string* error) {
  const auto found = document.find("trajectory");
  if (found == document.end() || !found->is_object())
    return io::Fail(error, path + ": trajectory: not an object");
  const auto columns = found->find("columns");
  const auto rows = found->find("rows");
  if (columns == found->end() || !columns->is_array() || rows == found->end() || !rows->is_array())
    return io::Fail(error, path + ": trajectory: needs the arrays columns and rows");
  std::vector<std::vector<double>> values(columns->size());
  for (size_t r = 0; r < rows->size(); ++r) {
    const Json& row = (*rows)[r];
    if (!row.is_array() || row.size() != columns->size())
      return io::Fail(error, path + ": " + io::Index("trajectory.rows", r) + ": not " +
                                 std::to_string(columns->size()) + " numbers");
    for (size_t c = 0; c < row.size(); ++c) {
      if (!row[c].is_number())
        return io::Fail(error, path + ": " + io::Index(io::Index("trajectory.rows", r), c) +
                                   ": not a number");
      values[c].push_back(row[c].get<double>());
    }
  }
  Ordered json = Ordered::object();
  for (size_t c = 0; c < columns->size(); ++c) {
    if (!(*columns)[c].is_string())
      return io::Fail(error, path + ": " + io::Index("trajectory.columns", c) + ": not a name");
    json[(*columns)[c].get<std::string>()] = std::move(values[c]);
  }
  *trajectory = std::move(json);
  return true;
}

// The verdict and what decided it: the drive replay's (or the open-loop replay's) end errors and
// clearance, as solution.json records them; null when the solution was not verified.
bool VerificationJson(const Json& document, const std::string& path, Ordered* verification,
                      std::string* error) {
  const Json* found = nullptr;
  if (!io::FindField(document, "", "verification", true, &found, error))
    return FieldError(path, error);
  if (found->is_null()) {
    *verification = Ordered();
    return true;
  }
  if (!found->is_object()) return io::Fail(error, path + ": verification: not an object or null");
  const Json* verified = nullptr;
  if (!io::FindField(*found, "verification", "verified", true, &verified, error))
    return FieldError(path, error);
  if (!verified->is_boolean())
    return io::Fail(error, path + ": verification.verified: not true or false");
  Ordered json{{"verified", verified->get<bool>()}};
  for (const char* key : {"reason", "decided_by"}) {
    std::string text;
    if (!io::ReadString(*found, "verification", key, &text, error, false))
      return FieldError(path, error);
    json[key] = text;
  }
  for (const char* replay : {"drive_replay", "open_loop"}) {
    const auto at = found->find(replay);
    if (at == found->end() || !at->is_object()) continue;
    Ordered part = Ordered::object();
    for (const char* key : {"end_error", "clearance"}) {
      const auto value = at->find(key);
      if (value == at->end() || !value->is_object()) continue;
      Ordered numbers = Ordered::object();
      for (const auto& [name, number] : value->items())
        if (number.is_number()) numbers[name] = number.get<double>();
      part[key] = std::move(numbers);
    }
    const auto replayed = at->find("replayed");
    if (replayed != at->end() && replayed->is_boolean()) part["replayed"] = replayed->get<bool>();
    json[replay] = std::move(part);
  }
  *verification = std::move(json);
  return true;
}

struct GatheredSolution {
  Solution solution;
  Ordered verification, trajectory;
  std::string directory;  // relative to the report's folder: "." or "alpha-0.50"
};

bool GatherSolution(const std::string& folder, const std::string& relative,
                    std::vector<GatheredSolution>* solutions, std::string* error) {
  GatheredSolution gathered;
  gathered.directory = relative;
  const std::string directory = relative == "." ? folder : InFolder(folder, relative);
  if (!ReadSolution(directory, &gathered.solution, error)) return false;
  // The file once more, for what Solution does not keep: the verdict and the file's own rows.
  const std::string path = SolutionJsonPath(directory);
  Json document;
  if (!ReadJsonFile(path, &document, error) ||
      !VerificationJson(document, path, &gathered.verification, error) ||
      !TrajectoryJson(document, path, &gathered.trajectory, error))
    return false;
  solutions->push_back(std::move(gathered));
  return true;
}

// One unit per quantity for the whole page, so that two solutions' charts compare.
// `front_energy` and `front_power`: the largest of a front's or a plan's own numbers.
Ordered UnitsJson(const std::vector<GatheredSolution>& solutions, double front_energy,
                  double front_power) {
  double energy = std::fabs(front_energy), power = std::fabs(front_power), force = 0;
  for (const GatheredSolution& g : solutions) {
    energy = std::max(energy, std::fabs(g.solution.energy_total()));
    for (const TrajectoryPoint& p : g.solution.trajectory) {
      energy = std::max({energy, std::fabs(p.E_T), std::fabs(p.E_H)});
      power = std::max({power, std::fabs(p.P_T), std::fabs(p.P_H), std::fabs(p.P_grid)});
      force = std::max({force, std::fabs(p.F_T), std::fabs(p.F_H)});
    }
  }
  return Ordered{{"energy", UnitJson(util::EnergyUnitFor(energy))},
                 {"power", UnitJson(util::PowerUnitFor(power))},
                 {"force", UnitJson(util::ForceUnitFor(force))}};
}

Ordered SolutionsJson(const std::vector<GatheredSolution>& solutions) {
  Ordered json = Ordered::array();
  for (const GatheredSolution& g : solutions) {
    const Solution& s = g.solution;
    json.push_back({{"alpha", s.scenario.alpha},
                    {"directory", g.directory},
                    {"name", s.scenario.name},
                    {"final_time", s.final_time},
                    {"energy_total", s.energy_total()},
                    {"objective", s.summary.objective},
                    {"scene", SceneJson(s.scenario)},
                    {"verification", g.verification},
                    {"trajectory", g.trajectory}});
  }
  return json;
}

// The top-level array `key` of the file at `path`, required.
bool FindArray(const Json& document, const std::string& path, const char* key, const Json** array,
               std::string* error) {
  if (!io::FindField(document, "", key, true, array, error)) return FieldError(path, error);
  if (!(*array)->is_array()) return io::Fail(error, path + ": " + key + ": not an array");
  return true;
}

bool ReadPointNumber(const Json& point, const std::string& where, const char* key, double* value,
                     const std::string& path, std::string* error) {
  return io::ReadNumber(point, where, key, value, error) || FieldError(path, error);
}

// A sweep: pareto.json's converged points and its highlighted solutions, alpha-X.XX/.
bool GatherPareto(const std::string& folder, Ordered* data, std::string* error) {
  const std::string path = InFolder(folder, "pareto.json");
  Json document;
  if (!ReadJsonFile(path, &document, error)) return false;
  const Json* points = nullptr;
  const Json* highlighted = nullptr;
  if (!FindArray(document, path, "points", &points, error) ||
      !FindArray(document, path, "highlighted", &highlighted, error))
    return false;

  std::vector<GatheredSolution> solutions;
  std::vector<double> solution_alphas;
  for (size_t i = 0; i < highlighted->size(); ++i) {
    const Json& entry = (*highlighted)[i];
    const std::string where = io::Index("highlighted", i);
    std::string directory;
    double alpha = 0;
    if (!entry.is_object()) return io::Fail(error, path + ": " + where + ": not an object");
    if (!ReadPointNumber(entry, where, "alpha", &alpha, path, error) ||
        !io::ReadString(entry, where, "directory", &directory, error, false))
      return FieldError(path, error);
    if (directory.empty()) continue;  // not converged: nothing was saved
    if (directory.find('/') != std::string::npos || directory == "..")
      return io::Fail(error, path + ": " + io::Join(where, "directory") + ": '" + directory +
                                 "' is not a folder name");
    if (!GatherSolution(folder, directory, &solutions, error)) return false;
    solution_alphas.push_back(alpha);
  }

  Ordered front_points = Ordered::array();
  double largest_energy = 0;
  for (size_t i = 0; i < points->size(); ++i) {
    const Json& point = (*points)[i];
    const std::string where = io::Index("points", i);
    if (!point.is_object()) return io::Fail(error, path + ": " + where + ": not an object");
    std::string status;
    if (!io::ReadString(point, where, "status", &status, error)) return FieldError(path, error);
    if (status != "converged") continue;  // its numbers are no optimum
    double alpha = 0, time = 0, energy = 0;
    if (!ReadPointNumber(point, where, "alpha", &alpha, path, error) ||
        !ReadPointNumber(point, where, "final_time", &time, path, error) ||
        !ReadPointNumber(point, where, "energy_total", &energy, path, error))
      return false;
    const auto dominated = point.find("dominated");
    Ordered json{{"alpha", alpha},
                 {"x", time},
                 {"y", energy},
                 {"time_s", time},
                 {"energy_J", energy},
                 {"dominated", dominated != point.end() && dominated->is_boolean() &&
                                   dominated->get<bool>()}};
    json["solution"] = Ordered();
    for (size_t s = 0; s < solution_alphas.size(); ++s)
      if (std::fabs(solution_alphas[s] - alpha) < 1e-12) json["solution"] = s;
    largest_energy = std::max(largest_energy, std::fabs(energy));
    front_points.push_back(std::move(json));
  }
  const std::string name = solutions.empty() ? "" : solutions.front().solution.scenario.name;
  const auto scenario = document.find("scenario");
  std::string title = name;
  if (title.empty() && scenario != document.end() && scenario->is_object()) {
    const auto found = scenario->find("name");
    if (found != scenario->end() && found->is_string()) title = found->get<std::string>();
  }
  (*data)["kind"] = "pareto";
  (*data)["title"] = title;
  (*data)["units"] = UnitsJson(solutions, largest_energy, 0.0);
  const Ordered& energy_unit = (*data)["units"]["energy"];
  (*data)["front"] = {{"x_label", "final time t_f"},
                      {"x_unit", {{"name", "s"}, {"si", 1.0}}},
                      {"y_label", "energy E"},
                      {"y_unit", energy_unit},
                      {"points", std::move(front_points)}};
  (*data)["solutions"] = SolutionsJson(solutions);
  (*data)["plan"] = Ordered();
  return true;
}

// A bay plan: each alpha's totals (the front: energy per move against moves per hour) and legs.
// The plan keeps no leg's trajectory, so there is nothing to animate.
bool GatherPlan(const std::string& folder, Ordered* data, std::string* error) {
  const std::string path = InFolder(folder, "plan.json");
  Json document;
  if (!ReadJsonFile(path, &document, error)) return false;
  const Json* totals = nullptr;
  const Json* legs = nullptr;
  std::string bay;
  if (!FindArray(document, path, "totals", &totals, error) ||
      !FindArray(document, path, "legs", &legs, error))
    return false;
  if (!io::ReadString(document, "", "bay", &bay, error)) return FieldError(path, error);

  double largest_energy = 0, largest_power = 0;
  struct Total {
    double alpha, moves_per_hour, energy_per_move, time, energy, peak_power;
  };
  std::vector<Total> complete;
  Ordered all_totals = Ordered::array();
  for (size_t i = 0; i < totals->size(); ++i) {
    const Json& total = (*totals)[i];
    const std::string where = io::Index("totals", i);
    if (!total.is_object()) return io::Fail(error, path + ": " + where + ": not an object");
    double alpha = 0;
    if (!ReadPointNumber(total, where, "alpha", &alpha, path, error)) return false;
    const auto is_complete = total.find("complete");
    Ordered json{{"alpha", alpha},
                 {"complete", is_complete != total.end() && is_complete->is_boolean() &&
                                  is_complete->get<bool>()}};
    for (const char* key : {"legs", "converged", "verified"}) {
      double count = 0;
      if (!ReadPointNumber(total, where, key, &count, path, error)) return false;
      json[key] = count;
    }
    if (json["complete"].get<bool>()) {
      Total t{alpha, 0, 0, 0, 0, 0};
      if (!ReadPointNumber(total, where, "moves_per_hour", &t.moves_per_hour, path, error) ||
          !ReadPointNumber(total, where, "energy_per_move_J", &t.energy_per_move, path, error) ||
          !ReadPointNumber(total, where, "time_s", &t.time, path, error) ||
          !ReadPointNumber(total, where, "energy_J", &t.energy, path, error) ||
          !ReadPointNumber(total, where, "peak_power_W", &t.peak_power, path, error))
        return false;
      json["moves_per_hour"] = t.moves_per_hour;
      json["energy_per_move_J"] = t.energy_per_move;
      json["time_s"] = t.time;
      json["energy_J"] = t.energy;
      json["peak_power_W"] = t.peak_power;
      largest_energy = std::max(largest_energy, std::fabs(t.energy_per_move));
      largest_power = std::max(largest_power, std::fabs(t.peak_power));
      complete.push_back(t);
    }
    all_totals.push_back(std::move(json));
  }
  Ordered front_points = Ordered::array();
  for (const Total& t : complete) {
    front_points.push_back({{"alpha", t.alpha},
                            {"x", t.moves_per_hour},
                            {"y", t.energy_per_move},
                            {"time_s", t.time},
                            {"energy_J", t.energy},
                            {"dominated", false},
                            {"solution", Ordered()}});
  }
  // The legs as plan.json has them, numbers and names only (the page tabulates them), without
  // their solve times: the page of merged shards is then the page of one run, byte for byte.
  Ordered all_legs = Ordered::array();
  for (size_t i = 0; i < legs->size(); ++i) {
    const Json& leg = (*legs)[i];
    if (!leg.is_object())
      return io::Fail(error, path + ": " + io::Index("legs", i) + ": not an object");
    Ordered json = Ordered::object();
    for (const auto& [key, value] : leg.items())
      if (key != "wall_s" && (value.is_number() || value.is_string() || value.is_boolean()))
        json[key] = value;
    all_legs.push_back(std::move(json));
  }
  const std::vector<GatheredSolution> none;
  (*data)["kind"] = "plan";
  (*data)["title"] = bay;
  (*data)["units"] = UnitsJson(none, largest_energy, largest_power);
  const Ordered& energy_unit = (*data)["units"]["energy"];
  (*data)["front"] = {{"x_label", "moves per hour"},
                      {"x_unit", {{"name", "moves/h"}, {"si", 1.0}}},
                      {"y_label", "energy per move"},
                      {"y_unit", energy_unit},
                      {"points", std::move(front_points)}};
  (*data)["solutions"] = Ordered::array();
  (*data)["plan"] = {{"totals", std::move(all_totals)}, {"legs", std::move(all_legs)}};
  return true;
}

bool GatherSolve(const std::string& folder, Ordered* data, std::string* error) {
  std::vector<GatheredSolution> solutions;
  if (!GatherSolution(folder, ".", &solutions, error)) return false;
  (*data)["kind"] = "solve";
  (*data)["title"] = solutions.front().solution.scenario.name;
  (*data)["units"] = UnitsJson(solutions, 0.0, 0.0);
  (*data)["front"] = Ordered();
  (*data)["solutions"] = SolutionsJson(solutions);
  (*data)["plan"] = Ordered();
  return true;
}

}  // namespace

bool HtmlReportData(const std::string& directory, std::string* data_json, std::string* error) {
  std::error_code code;
  if (!fs::is_directory(directory, code))
    return io::Fail(error, "'" + directory + "': " +
                               (fs::exists(directory, code) ? "not a folder" : "no such folder"));
  const auto has = [&](const char* file) { return fs::exists(InFolder(directory, file), code); };
  Ordered data;
  data["generator"] = "stsopt report";
  bool gathered = false;
  if (has("plan.json")) {
    gathered = GatherPlan(directory, &data, error);
  } else if (has("pareto.json")) {
    gathered = GatherPareto(directory, &data, error);
  } else if (has("solution.json")) {
    gathered = GatherSolve(directory, &data, error);
  } else {
    return io::Fail(error, "'" + directory +
                               "': holds none of plan.json, pareto.json and solution.json (the "
                               "output of stsopt plan, pareto or solve)");
  }
  if (!gathered) return false;
  *data_json = data.dump(-1, ' ', false, Ordered::error_handler_t::replace);
  return true;
}

std::string HtmlReportPage(const std::string& data_json) {
  // Inside <script>, only "</script" (any case) or "<!--" could end or change the element: with
  // every '<' written as \u003c, which JSON reads back as '<', neither can occur. A '<' occurs
  // only inside JSON strings, where the escape is valid.
  std::string escaped;
  escaped.reserve(data_json.size());
  for (char c : data_json) {
    if (c == '<') escaped += "\\u003c";
    else escaped += c;
  }
  // Each marker of the template once, in the template's text only: nothing inserted is searched.
  const std::string& page = report::HtmlPageTemplate();
  const std::pair<std::string, std::string> parts[] = {
      {"/*{{report.css}}*/", report::HtmlPageStyle()},
      {"{{report.data}}", escaped},
      {"/*{{report.js}}*/", report::HtmlPageScript()}};
  std::string out;
  size_t from = 0;
  for (const auto& [marker, text] : parts) {
    const size_t at = page.find(marker, from);
    if (at == std::string::npos) continue;  // a template without it: tested never to happen
    out.append(page, from, at - from);
    out += text;
    from = at + marker.size();
  }
  out.append(page, from, std::string::npos);
  return out;
}

bool WriteHtmlReport(const std::string& directory, const std::string& path, std::string* error) {
  std::string data;
  if (!HtmlReportData(directory, &data, error)) return false;
  return WriteFileAtomically(path, HtmlReportPage(data), error);
}

}  // namespace stsopt
