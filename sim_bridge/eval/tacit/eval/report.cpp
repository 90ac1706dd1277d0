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

Summary summarise(const std::vector<EpisodeRow>& rows) {
  Summary s;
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
  json += "  \"results\": [\n";
  std::string csv = "episode,seed,outcome,time_s,passes,collisions\n";
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const EpisodeRow& r = rows[i];
    json += "    {\"episode\": " + std::to_string(r.episode) +
            ", \"seed\": " + std::to_string(r.seed) + ", \"outcome\": \"" + r.outcome +
            "\", \"time_s\": " + num(r.time_s) + ", \"passes\": " + std::to_string(r.passes) +
            ", \"collisions\": " + std::to_string(r.collisions) + "}" +
            (i + 1 < rows.size() ? ",\n" : "\n");
    csv += std::to_string(r.episode) + "," + std::to_string(r.seed) + "," + r.outcome + "," +
           num(r.time_s) + "," + std::to_string(r.passes) + "," + std::to_string(r.collisions) +
           "\n";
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

}  // namespace tacit::eval
