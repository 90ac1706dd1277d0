#include "tacit/eval/report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace tacit::eval {

Interval wilson_interval(int successes, int trials, double z) {
  if (trials <= 0) return {0.0, 1.0};
  const double n = trials;
  const double p = successes / n;
  const double z2 = z * z;
  const double centre = (p + z2 / (2 * n)) / (1 + z2 / n);
  const double half = z * std::sqrt(p * (1 - p) / n + z2 / (4 * n * n)) / (1 + z2 / n);
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

Summary summarise(const std::vector<EpisodeRow>& rows,
                  const std::vector<std::string>& parallel_names,
                  const std::vector<std::string>& defend_names) {
  Summary s;
  for (std::size_t i = 0; i < parallel_names.size(); ++i) {
    Summary::Parallel p;
    p.name = parallel_names[i];
    double in = 0, total = 0;
    for (const EpisodeRow& r : rows) {
      if (r.parallel_total_s.size() != parallel_names.size()) {
        throw std::invalid_argument("summarise: a row lacks the parallel judges");
      }
      in += r.parallel_in_band_s[i];
      total += r.parallel_total_s[i];
      p.at_end += r.parallel_at_end[i];
      p.goal_and_at_end += r.parallel_at_end[i] && r.success();
    }
    p.in_band_fraction = total > 0 ? in / total : 0.0;
    p.at_end_ci95 = wilson_interval(p.at_end, static_cast<int>(rows.size()));
    p.goal_and_at_end_ci95 = wilson_interval(p.goal_and_at_end, static_cast<int>(rows.size()));
    s.parallel.push_back(p);
  }
  for (std::size_t i = 0; i < defend_names.size(); ++i) {
    Summary::Defend d;
    d.name = defend_names[i];
    for (const EpisodeRow& r : rows) {
      if (r.defended.size() != defend_names.size()) {
        throw std::invalid_argument("summarise: a row lacks the defend judges");
      }
      d.defended += r.defended[i];
    }
    d.ci95 = wilson_interval(d.defended, static_cast<int>(rows.size()));
    s.defend.push_back(d);
  }
  s.episodes = static_cast<int>(rows.size());
  std::vector<double> times;
  int passes = 0, collisions = 0;
  for (const EpisodeRow& r : rows) {
    if (r.success()) {
      ++s.successes;
      times.push_back(r.time_s);
    }
    s.timeouts += r.outcome == "timeout";
    s.own_goals += r.outcome == "own_goal";
    passes += r.passes;
    collisions += r.collisions;
  }
  s.success_rate = s.episodes ? static_cast<double>(s.successes) / s.episodes : 0.0;
  s.ci95 = wilson_interval(s.successes, s.episodes);
  if (!times.empty()) {
    double sum = 0;
    for (double t : times) sum += t;
    s.time_to_goal_mean_s = sum / static_cast<double>(times.size());
    std::sort(times.begin(), times.end());
    const std::size_t m = times.size() / 2;
    s.time_to_goal_median_s = times.size() % 2 ? times[m] : 0.5 * (times[m - 1] + times[m]);
  }
  if (s.episodes) {
    s.passes_per_episode = static_cast<double>(passes) / s.episodes;
    s.collisions_per_episode = static_cast<double>(collisions) / s.episodes;
  }
  return s;
}

namespace {
void write_atomically(const std::filesystem::path& path, const std::string& text) {
  const std::filesystem::path tmp = path.string() + ".tmp";
  {
    std::ofstream out(tmp);
    out << text;
    out.flush();
    if (!out) throw std::runtime_error(tmp.string() + ": cannot write");
  }
  std::filesystem::rename(tmp, path);
}

std::string num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}
}  // namespace

void write_reports(const std::string& dir, const RunInfo& run, const std::vector<EpisodeRow>& rows,
                   const Summary& s) {
  std::filesystem::create_directories(dir);
  std::string json = "{\n";
  json += "  \"scenario\": \"" + run.scenario + "\",\n";
  json += "  \"seed\": " + std::to_string(run.seed) + ",\n";
  json += "  \"episodes\": " + std::to_string(s.episodes) + ",\n";
  json += "  \"successes\": " + std::to_string(s.successes) + ",\n";
  json += "  \"success_rate\": " + num(s.success_rate) + ",\n";
  json += "  \"ci95\": [" + num(s.ci95.lo) + ", " + num(s.ci95.hi) + "],\n";
  json += "  \"time_to_goal_mean_s\": " + num(s.time_to_goal_mean_s) + ",\n";
  json += "  \"time_to_goal_median_s\": " + num(s.time_to_goal_median_s) + ",\n";
  json += "  \"passes_per_episode\": " + num(s.passes_per_episode) + ",\n";
  json += "  \"collisions_per_episode\": " + num(s.collisions_per_episode) + ",\n";
  json += "  \"timeouts\": " + std::to_string(s.timeouts) + ",\n";
  json += "  \"own_goals\": " + std::to_string(s.own_goals) + ",\n";
  json += "  \"sim_seconds\": " + num(run.sim_seconds) + ",\n";
  json += "  \"wall_seconds\": " + num(run.wall_seconds) + ",\n";
  json += "  \"realtime_factor\": " +
          num(run.wall_seconds > 0 ? run.sim_seconds / run.wall_seconds : 0) + ",\n";
  json += "  \"parallel\": [";
  for (std::size_t i = 0; i < s.parallel.size(); ++i) {
    const Summary::Parallel& p = s.parallel[i];
    json += std::string(i ? ", " : "") + "{\"name\": \"" + p.name +
            "\", \"in_band_fraction\": " + num(p.in_band_fraction) +
            ", \"at_end\": " + std::to_string(p.at_end) + ", \"at_end_rate\": " +
            num(s.episodes ? static_cast<double>(p.at_end) / s.episodes : 0.0) +
            ", \"at_end_ci95\": [" + num(p.at_end_ci95.lo) + ", " + num(p.at_end_ci95.hi) +
            "], \"goal_and_at_end\": " + std::to_string(p.goal_and_at_end) +
            ", \"goal_and_at_end_rate\": " +
            num(s.episodes ? static_cast<double>(p.goal_and_at_end) / s.episodes : 0.0) +
            ", \"goal_and_at_end_ci95\": [" + num(p.goal_and_at_end_ci95.lo) + ", " +
            num(p.goal_and_at_end_ci95.hi) + "]}";
  }
  json += "],\n  \"defend\": [";
  for (std::size_t i = 0; i < s.defend.size(); ++i) {
    const Summary::Defend& d = s.defend[i];
    json += std::string(i ? ", " : "") + "{\"name\": \"" + d.name +
            "\", \"defended\": " + std::to_string(d.defended) + ", \"defended_rate\": " +
            num(s.episodes ? static_cast<double>(d.defended) / s.episodes : 0.0) + ", \"ci95\": [" +
            num(d.ci95.lo) + ", " + num(d.ci95.hi) + "]}";
  }
  json += "],\n";
  json += "  \"results\": [\n";
  std::string csv = "episode,seed,outcome,time_s,passes,collisions";
  for (const Summary::Parallel& p : s.parallel) {
    csv += ",parallel_in_band_s:" + p.name + ",parallel_total_s:" + p.name +
           ",parallel_at_end:" + p.name;
  }
  for (const Summary::Defend& d : s.defend) csv += ",defended:" + d.name;
  csv += "\n";
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const EpisodeRow& r = rows[i];
    json += "    {\"episode\": " + std::to_string(r.episode) +
            ", \"seed\": " + std::to_string(r.seed) + ", \"outcome\": \"" + r.outcome +
            "\", \"time_s\": " + num(r.time_s) + ", \"passes\": " + std::to_string(r.passes) +
            ", \"collisions\": " + std::to_string(r.collisions);
    std::string judged;
    for (std::size_t j = 0; j < s.parallel.size(); ++j) {
      json += ", \"parallel_in_band_s\": " + num(r.parallel_in_band_s[j]) +
              ", \"parallel_total_s\": " + num(r.parallel_total_s[j]) +
              ", \"parallel_at_end\": " + (r.parallel_at_end[j] ? "true" : "false");
      judged += "," + num(r.parallel_in_band_s[j]) + "," + num(r.parallel_total_s[j]) + "," +
                (r.parallel_at_end[j] ? "1" : "0");
    }
    for (std::size_t j = 0; j < s.defend.size(); ++j) {
      json += std::string(", \"defended\": ") + (r.defended[j] ? "true" : "false");
      judged += r.defended[j] ? ",1" : ",0";
    }
    json += std::string("}") + (i + 1 < rows.size() ? ",\n" : "\n");
    csv += std::to_string(r.episode) + "," + std::to_string(r.seed) + "," + r.outcome + "," +
           num(r.time_s) + "," + std::to_string(r.passes) + "," + std::to_string(r.collisions) +
           judged + "\n";
  }
  json += "  ]\n}\n";
  write_atomically(std::filesystem::path(dir) / "report.json", json);
  write_atomically(std::filesystem::path(dir) / "episodes.csv", csv);
}

std::string summary_line(const Summary& s) {
  char buf[128];
  std::snprintf(buf, sizeof buf, "success_rate=%.3f ci95=%.3f,%.3f episodes=%d", s.success_rate,
                s.ci95.lo, s.ci95.hi, s.episodes);
  return buf;
}

std::vector<std::string> judge_lines(const Summary& s) {
  std::vector<std::string> lines;
  const double n = s.episodes > 0 ? s.episodes : 1;
  char buf[256];
  for (const Summary::Parallel& p : s.parallel) {
    std::snprintf(buf, sizeof buf,
                  "parallel %s in_band=%.3f at_end=%.3f ci95=%.3f,%.3f goal_and_at_end=%.3f "
                  "ci95=%.3f,%.3f",
                  p.name.c_str(), p.in_band_fraction, p.at_end / n, p.at_end_ci95.lo,
                  p.at_end_ci95.hi, p.goal_and_at_end / n, p.goal_and_at_end_ci95.lo,
                  p.goal_and_at_end_ci95.hi);
    lines.emplace_back(buf);
  }
  for (const Summary::Defend& d : s.defend) {
    std::snprintf(buf, sizeof buf, "defend %s defended=%.3f ci95=%.3f,%.3f", d.name.c_str(),
                  d.defended / n, d.ci95.lo, d.ci95.hi);
    lines.emplace_back(buf);
  }
  return lines;
}

}  // namespace tacit::eval
