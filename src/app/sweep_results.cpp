#include "src/app/sweep_results.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include "src/app/run_json.hpp"
#include "src/app/sweep_plot.hpp"
#include "src/core/input_error.hpp"
#include "src/core/stats.hpp"
#include "src/core/text_file.hpp"

namespace hw {
namespace fs = std::filesystem;
namespace {

void flatten_into(const nlohmann::json& j, const std::string& prefix,
                  std::vector<std::pair<std::string, std::string>>& out) {
  if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it) {
      flatten_into(it.value(), prefix.empty() ? it.key() : prefix + "." + it.key(), out);
    }
    return;
  }
  std::string text;
  if (j.is_string()) text = j.get<std::string>();
  else if (j.is_null()) text = "";
  else text = j.dump();
  out.emplace_back(prefix, text);
}

bool parse_number(const std::string& s, double& v) {
  if (s.empty()) return false;
  if (s == "true") { v = 1; return true; }
  if (s == "false") { v = 0; return true; }
  char* end = nullptr;
  v = std::strtod(s.c_str(), &end);
  return end && *end == '\0' && std::isfinite(v);
}

std::string fmt(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

/// Swept key as a CSV column.
std::string sweep_col(const std::string& key) { return "sweep." + key; }

}  // namespace

int Table::column(const std::string& name) const {
  for (std::size_t k = 0; k < columns.size(); ++k)
    if (columns[k] == name) return static_cast<int>(k);
  return -1;
}

std::vector<std::pair<std::string, std::string>> flatten_json(const nlohmann::json& j) {
  std::vector<std::pair<std::string, std::string>> out;
  flatten_into(j, "", out);
  return out;
}

Table results_table(const std::vector<std::string>& swept_keys, const std::vector<RunRecord>& runs) {
  Table t;
  t.columns.push_back("run");
  for (const auto& k : swept_keys) t.columns.push_back(sweep_col(k));
  const std::size_t fixed = t.columns.size();
  std::map<std::string, std::size_t> json_cols;
  std::vector<std::vector<std::pair<std::string, std::string>>> flat(runs.size());
  for (std::size_t r = 0; r < runs.size(); ++r) {
    if (runs[r].json.is_object()) flat[r] = flatten_json(runs[r].json);
    for (const auto& [k, v] : flat[r]) {
      if (!json_cols.count(k)) {
        json_cols[k] = t.columns.size();
        t.columns.push_back(k);
      }
    }
  }
  t.columns.push_back("error");
  for (std::size_t r = 0; r < runs.size(); ++r) {
    std::vector<std::string> row(t.columns.size());
    row[0] = std::to_string(runs[r].id);
    for (std::size_t k = 0; k < swept_keys.size(); ++k) {
      for (const auto& [key, val] : runs[r].values)
        if (key == swept_keys[k]) row[1 + k] = val;
    }
    for (const auto& [k, v] : flat[r]) row[json_cols[k]] = v;
    row.back() = runs[r].error;
    (void)fixed;
    t.rows.push_back(std::move(row));
  }
  return t;
}

std::vector<std::string> default_series(const std::vector<std::string>& swept_keys, const std::string& x) {
  std::vector<std::string> out;
  for (const auto& k : swept_keys) {
    if (k == "seed") continue;
    if (sweep_col(k) == x || k == x) continue;
    if (x == "vehicles" && (k == "vehicles" || k == "vehicles.count")) continue;
    if (x == "density" && (k == "vehicles" || k == "vehicles.count")) continue;
    if (x == "grid.size" && k == "grid.size") continue;
    out.push_back(sweep_col(k));
  }
  return out;
}

std::string series_label(const std::vector<std::string>& columns, const std::vector<std::string>& values) {
  std::string out;
  for (std::size_t k = 0; k < columns.size() && k < values.size(); ++k) {
    std::string name = columns[k];
    if (name.rfind("sweep.", 0) == 0) name = name.substr(6);
    std::string part;
    if (name == "planner" || name == "planner.name" || name == "dynamics") {
      part = values[k];
    } else if (name.size() >= 18 && name.compare(name.size() - 18, 18, "congestion.enabled") == 0) {
      const std::string& v = values[k];
      part = (v == "true" || v == "1" || v == "yes" || v == "on") ? "+CA" : "";
    } else {
      const auto dot = name.rfind('.');
      part = (dot == std::string::npos ? name : name.substr(dot + 1)) + "=" + values[k];
    }
    if (part.empty()) continue;
    out += (out.empty() ? "" : " ") + part;
  }
  return out.empty() ? "all" : out;
}

Table summary_table(const Table& results, const PlotSpec& plot) {
  Table s;
  std::vector<int> scol;
  for (const auto& c : plot.series) {
    const int k = results.column(c);
    if (k < 0) throw InputError("plot.series", 0, 0, "no column '" + c + "' in the results");
    scol.push_back(k);
  }
  const int xcol = results.column(plot.x);
  if (xcol < 0) throw InputError("plot.x", 0, 0, "no column '" + plot.x + "' in the results");
  std::vector<int> ycol;
  for (const auto& c : plot.y) {
    const int k = results.column(c);
    if (k < 0) throw InputError("plot.y", 0, 0, "no column '" + c + "' in the results");
    ycol.push_back(k);
  }
  const int ecol = results.column("error");
  s.columns.push_back("series");
  for (const auto& c : plot.series) s.columns.push_back(c);
  s.columns.push_back(plot.x);
  s.columns.push_back("n");
  for (const auto& c : plot.y) {
    for (const char* stat : {"_mean", "_std", "_ci95", "_min", "_max"}) s.columns.push_back(c + stat);
  }
  // Group rows by (series values, x).
  std::vector<std::vector<std::string>> series_order;
  std::map<std::vector<std::string>, std::map<double, std::vector<std::vector<double>>>> groups;
  for (const auto& row : results.rows) {
    if (ecol >= 0 && !row[ecol].empty()) continue;
    double x = 0;
    if (!parse_number(row[xcol], x)) continue;
    std::vector<std::string> key;
    for (int k : scol) key.push_back(row[k]);
    if (!groups.count(key)) series_order.push_back(key);
    std::vector<double> ys;
    for (int k : ycol) {
      double y = NAN;
      parse_number(row[k], y);
      ys.push_back(y);
    }
    groups[key][x].push_back(ys);
  }
  for (const auto& key : series_order) {
    for (const auto& [x, samples] : groups[key]) {
      std::vector<std::string> row;
      row.push_back(series_label(plot.series, key));
      for (const auto& v : key) row.push_back(v);
      row.push_back(fmt(x));
      row.push_back(std::to_string(samples.size()));
      for (std::size_t c = 0; c < ycol.size(); ++c) {
        std::vector<double> ys;
        double lo = INFINITY, hi = -INFINITY;
        for (const auto& smp : samples) {
          ys.push_back(smp[c]);
          if (std::isnan(smp[c])) continue;
          lo = std::min(lo, smp[c]);
          hi = std::max(hi, smp[c]);
        }
        const MeanCi m = mean_ci95(ys);
        const int n = m.n;
        row.push_back(n ? fmt(m.mean) : "");
        row.push_back(n ? fmt(m.sd) : "");
        row.push_back(n > 1 ? fmt(m.half) : "");
        row.push_back(n ? fmt(lo) : "");
        row.push_back(n ? fmt(hi) : "");
      }
      s.rows.push_back(std::move(row));
    }
  }
  return s;
}

std::string csv_text(const Table& t) {
  auto cell = [](const std::string& v) {
    if (v.find_first_of(",\"\n\r") == std::string::npos) return v;
    std::string out = "\"";
    for (char c : v) {
      if (c == '"') out += '"';
      out += c;
    }
    return out + "\"";
  };
  std::string out;
  auto line = [&](const std::vector<std::string>& r) {
    for (std::size_t k = 0; k < r.size(); ++k) {
      if (k) out += ',';
      out += cell(r[k]);
    }
    out += "\n";
  };
  line(t.columns);
  for (const auto& r : t.rows) line(r);
  return out;
}

Table parse_csv(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> row;
  std::string cur;
  bool quoted = false, any = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') {
        cur += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        cur += c;
      }
      continue;
    }
    if (c == '"') {
      quoted = true;
      any = true;
    } else if (c == ',') {
      row.push_back(cur);
      cur.clear();
    } else if (c == '\n') {
      row.push_back(cur);
      cur.clear();
      rows.push_back(row);
      row.clear();
      any = false;
    } else if (c != '\r') {
      cur += c;
      any = true;
    }
  }
  if (quoted) throw std::runtime_error("CSV: unterminated quote");
  if (any || !row.empty()) {
    row.push_back(cur);
    rows.push_back(row);
  }
  Table t;
  if (rows.empty()) return t;
  t.columns = rows.front();
  for (std::size_t r = 1; r < rows.size(); ++r) {
    if (rows[r].size() != t.columns.size()) throw std::runtime_error("CSV: row " + std::to_string(r) + " has a wrong number of cells");
    t.rows.push_back(rows[r]);
  }
  return t;
}

std::string run_file_name(int id, int total) {
  const int width = std::max(4, static_cast<int>(std::to_string(total).size()));
  std::string n = std::to_string(id);
  if (static_cast<int>(n.size()) < width) n.insert(0, static_cast<std::size_t>(width) - n.size(), '0');
  return "run_" + n + ".json";
}

nlohmann::json manifest_json(const SweepSpec& spec, const std::vector<SweepRun>& runs, int total,
                             const std::vector<std::string>& commands) {
  nlohmann::json m;
  m["sweep_file"] = spec.file;
  m["base"] = spec.base;
  nlohmann::json axes = nlohmann::json::array();
  for (const auto& a : spec.axes) axes.push_back({{"key", a.key}, {"values", a.values}});
  m["axes"] = axes;
  nlohmann::json fixed = nlohmann::json::array();
  for (const auto& o : spec.fixed) fixed.push_back({{"key", o.key}, {"value", o.value}});
  m["set"] = fixed;
  m["plot"] = {{"x", spec.plot.x}, {"y", spec.plot.y}, {"series", spec.plot.series}};
  nlohmann::json rs = nlohmann::json::array();
  for (std::size_t k = 0; k < runs.size(); ++k) {
    nlohmann::json r;
    r["id"] = runs[k].id;
    r["json"] = "runs/" + run_file_name(runs[k].id, total);
    nlohmann::json vals = nlohmann::json::array();
    for (const auto& [key, v] : runs[k].values) vals.push_back({key, v});
    r["values"] = vals;
    if (k < commands.size()) r["command"] = commands[k];
    rs.push_back(r);
  }
  m["runs"] = rs;
  return m;
}

std::vector<RunRecord> read_sweep_dir(const std::string& dir, std::vector<std::string>& swept_keys, PlotSpec& plot) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw InputError(dir, 0, 0, "not a directory");
  std::vector<RunRecord> out;
  const fs::path manifest = fs::path(dir) / "sweep.json";
  if (fs::exists(manifest, ec)) {
    nlohmann::json m;
    try {
      m = nlohmann::json::parse(read_text_file(manifest.string(), "sweep manifest"));
      swept_keys.clear();
      for (const auto& a : m.at("axes")) swept_keys.push_back(a.at("key").get<std::string>());
      const auto& p = m.at("plot");
      plot.x = p.at("x").get<std::string>();
      plot.y = p.at("y").get<std::vector<std::string>>();
      plot.series = p.at("series").get<std::vector<std::string>>();
      for (const auto& r : m.at("runs")) {
        RunRecord rec;
        rec.id = r.at("id").get<int>();
        for (const auto& kv : r.at("values")) rec.values.emplace_back(kv.at(0).get<std::string>(), kv.at(1).get<std::string>());
        const fs::path jf = fs::path(dir) / r.at("json").get<std::string>();
        if (fs::exists(jf, ec)) {
          try {
            rec.json = nlohmann::json::parse(read_text_file(jf.string(), "run JSON"));
          } catch (const nlohmann::json::exception& e) {
            rec.error = "unreadable run JSON: " + std::string(e.what());
          }
        } else if (fs::exists(jf.string() + ".error", ec)) {
          rec.error = read_text_file(jf.string() + ".error", "run error file");
          while (!rec.error.empty() && (rec.error.back() == '\n' || rec.error.back() == '\r')) rec.error.pop_back();
        } else {
          rec.error = "missing";
        }
        out.push_back(std::move(rec));
      }
    } catch (const nlohmann::json::exception& e) {
      throw InputError(manifest.string(), 0, 0, std::string("bad sweep manifest: ") + e.what());
    }
    if (plot.series.empty()) plot.series = default_series(swept_keys, plot.x);
    return out;
  }
  // No manifest: every *.json under DIR/runs, or else DIR.
  fs::path where = fs::path(dir) / "runs";
  if (!fs::is_directory(where, ec)) where = dir;
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(where, ec)) {
    if (e.path().extension() == ".json" && e.path().filename() != "sweep.json") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  if (files.empty()) throw InputError(dir, 0, 0, "no sweep.json and no run JSON files to merge");
  swept_keys.clear();
  int id = 0;
  for (const auto& f : files) {
    RunRecord rec;
    rec.id = ++id;
    try {
      rec.json = nlohmann::json::parse(read_text_file(f.string(), "run JSON"));
    } catch (const nlohmann::json::exception& e) {
      rec.error = f.filename().string() + ": unreadable run JSON";
    }
    out.push_back(std::move(rec));
  }
  if (plot.series.empty()) plot.series = {"planner"};
  return out;
}

PlotDef summary_plot(const Table& summary, const PlotSpec& plot, const std::string& y, const std::string& title) {
  PlotDef def;
  def.title = title;
  def.xlabel = plot.x;
  def.y_from_zero = true;
  def.ylabel = y + (y == "avg_speed" ? " (cells/s)" : "") + ": mean over seeds, bars 95 % CI (t-based)";
  const int xi = summary.column(plot.x), mi = summary.column(y + "_mean"), ci = summary.column(y + "_ci95");
  if (xi < 0 || mi < 0 || ci < 0) return def;
  std::map<std::string, std::size_t> line_of;
  for (const auto& row : summary.rows) {
    if (!line_of.count(row[0])) {
      line_of[row[0]] = def.lines.size();
      def.lines.push_back(PlotLine{row[0], {}, {}, {}, {}});
    }
    PlotLine& l = def.lines[line_of[row[0]]];
    double x = 0, m = 0, h = 0;
    if (!parse_number(row[xi], x) || !parse_number(row[mi], m)) continue;
    if (!parse_number(row[ci], h)) h = 0;  // one sample: no interval, a bar of zero length
    l.x.push_back(x);
    l.y.push_back(m);
    l.lo.push_back(m - h);
    l.hi.push_back(m + h);
  }
  return def;
}

std::vector<std::string> write_sweep_outputs(const std::string& dir, const std::vector<std::string>& swept_keys,
                                             const PlotSpec& plot, const std::vector<RunRecord>& runs,
                                             const std::string& title) {
  const Table results = results_table(swept_keys, runs);
  write_file_atomic((fs::path(dir) / "results.csv").string(), csv_text(results));
  const Table summary = summary_table(results, plot);
  write_file_atomic((fs::path(dir) / "summary.csv").string(), csv_text(summary));
  std::vector<std::string> pngs;
  for (const auto& y : plot.y) {
    const PlotDef def = summary_plot(summary, plot, y, title);
    const std::string png = (fs::path(dir) / (y + ".png")).string();
    std::string err;
    if (write_plot_png(def, png, err)) pngs.push_back(png);
    else std::cerr << "highways: warning: no plot " << png << ": " << err << "\n";
  }
  return pngs;
}

}  // namespace hw
