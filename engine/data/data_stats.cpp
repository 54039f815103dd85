#include "engine/data/data_stats.h"

#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numeric>
#include <sstream>

namespace shelfplan {
namespace {

const char* const kPanels[] = {"all", "object", "parameter type", "position"};

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

void DataStatsBuilder::add(const Dataset& d) {
  ++base_.shards;
  base_.scenes += d.scenes.size();
  for (const ExecutionRecord& e : d.executions) {
    const SceneRecord& s = d.scenes[e.scene];
    const std::string keys[] = {"all", s.object, e.type, s.near_wall ? "near wall" : "middle"};
    for (int p = 0; p < 4; ++p) {
      Acc& a = acc_[kPanels[p]][keys[p]];
      ++a.n;
      if (e.label) {
        ++a.ok;
        a.adds.push_back(e.add_to_subgoal);
      }
    }
    ++base_.executions;
    ++base_.by_status[e.status];
    ++base_.by_skill[e.skill];
    for (const std::string& f : e.faults) ++base_.by_fault[f];
  }
}

DataStats DataStatsBuilder::finish() const {
  DataStats s = base_;
  for (const char* panel : kPanels) {
    std::vector<SegmentStats> segs;
    const auto it = acc_.find(panel);
    if (it != acc_.end())
      for (const auto& [name, a] : it->second) {
        SegmentStats g;
        g.name = name;
        g.executions = a.n;
        g.satisfied = a.ok;
        g.share = s.executions ? static_cast<double>(a.n) / s.executions : 0;
        g.success_ratio = a.n ? static_cast<double>(a.ok) / a.n : 0;
        g.adds = a.adds;
        g.mean_add =
            a.adds.empty() ? 0 : std::accumulate(a.adds.begin(), a.adds.end(), 0.0) / a.adds.size();
        g.median_add = median(a.adds);
        segs.push_back(std::move(g));
      }
    s.panels.emplace_back(panel, std::move(segs));
  }
  return s;
}

std::string data_stats_table(const DataStats& s) {
  std::ostringstream out;
  char buf[256];
  std::snprintf(buf, sizeof buf, "%llu executions from %llu scenes in %llu shards\n",
                static_cast<unsigned long long>(s.executions),
                static_cast<unsigned long long>(s.scenes),
                static_cast<unsigned long long>(s.shards));
  out << buf;
  for (const auto& [panel, segs] : s.panels) {
    std::snprintf(buf, sizeof buf, "\n%-18s %9s %7s %9s %9s %11s %13s\n", panel.c_str(), "execs",
                  "share", "satisfied", "success", "mean ADD", "median ADD");
    out << buf;
    for (const SegmentStats& g : segs) {
      std::snprintf(buf, sizeof buf, "  %-16s %9llu %6.1f%% %9llu %8.1f%% %8.1f mm %10.1f mm\n",
                    g.name.c_str(), static_cast<unsigned long long>(g.executions), 100 * g.share,
                    static_cast<unsigned long long>(g.satisfied), 100 * g.success_ratio,
                    1000 * g.mean_add, 1000 * g.median_add);
      out << buf;
    }
  }
  auto counts = [&](const char* title, const std::map<std::string, uint64_t>& m) {
    out << "\n" << title << ":";
    for (const auto& [k, v] : m) out << "  " << k << " " << v;
    out << "\n";
  };
  counts("skills", s.by_skill);
  counts("status", s.by_status);
  counts("faults", s.by_fault);
  return out.str();
}

namespace {

std::string quoted_path(std::string s) {
  std::replace(s.begin(), s.end(), '"', '\'');
  return "\"" + s + "\"";
}
// A label: gnuplot's enhanced text would read _ as a subscript.
std::string quoted(std::string s) {
  std::replace(s.begin(), s.end(), '_', ' ');
  return quoted_path(s);
}

// Figure 8: one bubble per segment at (success ratio, mean ADD), area ~ share of the data.
std::string fig8_script(const DataStats& s, const std::string& png) {
  std::ostringstream g;
  g << "set terminal pngcairo size 1400,1100 font 'Sans,10'\nset output " << quoted_path(png)
    << "\n";
  g << "set multiplot layout 2,2 title 'Precondition data: success ratio and subgoal ADD "
       "(satisfied executions); circle area proportional to the share of the data'\n";
  g << "set xrange [0:1]\nset xlabel 'precondition success ratio'\nset ylabel 'mean ADD (mm)'\n"
       "set grid\nunset key\n";
  for (const auto& [panel, segs] : s.panels) {
    double ymax = 10;
    for (const SegmentStats& x : segs) ymax = std::max(ymax, 1000 * x.mean_add * 1.25);
    g << "set title " << quoted(panel) << "\nset yrange [0:" << ymax << "]\n";
    g << "$d << EOD\n";
    for (const SegmentStats& x : segs)
      g << x.success_ratio << " " << 1000 * x.mean_add << " " << 1 + 8 * std::sqrt(x.share) << " "
        << quoted(x.name) << "\n";
    g << "EOD\n";
    g << "plot $d using 1:2:3 with points pt 7 ps variable lc rgb '#4477aa', "
         "$d using 1:2:4 with labels offset 0,1.6 font 'Sans,8'\n";
  }
  g << "unset multiplot\n";
  return g.str();
}

// Figure 9: ADD histograms (satisfied executions), one curve per segment, normalised.
std::string fig9_script(const DataStats& s, const std::string& png) {
  const double bin = 2.5, top = 50;  // mm; ADD <= 50 mm for a satisfied execution
  std::ostringstream g;
  g << "set terminal pngcairo size 1400,1100 font 'Sans,10'\nset output " << quoted_path(png)
    << "\n";
  g << "set multiplot layout 2,2 title 'ADD between subgoal and reached pose (satisfied "
       "executions)'\n";
  g << "set xrange [0:" << top
    << "]\nset xlabel 'ADD (mm)'\nset ylabel 'fraction'\nset grid\n"
       "set key top right font 'Sans,8'\n";
  for (const auto& [panel, segs] : s.panels) {
    g << "set title " << quoted(panel) << "\n";
    std::ostringstream plot;
    int k = 0;
    for (const SegmentStats& x : segs) {
      if (x.adds.empty()) continue;
      const int nb = static_cast<int>(top / bin);
      std::vector<double> h(nb, 0);
      for (double a : x.adds) h[std::clamp(static_cast<int>(1000 * a / bin), 0, nb - 1)] += 1;
      g << "$h" << k << " << EOD\n";
      for (int b = 0; b < nb; ++b) g << (b + 0.5) * bin << " " << h[b] / x.adds.size() << "\n";
      g << "EOD\n";
      plot << (k ? ", " : "plot ") << "$h" << k << " using 1:2 with steps lw 2 title "
           << quoted(x.name);
      ++k;
    }
    if (k == 0) plot << "plot 0 with lines notitle";
    g << plot.str() << "\n";
  }
  g << "unset multiplot\n";
  return g.str();
}

bool run_gnuplot(const std::string& script, std::string* why) {
  FILE* p = ::popen("gnuplot > /dev/null", "w");
  if (!p) {
    *why = "cannot start gnuplot";
    return false;
  }
  std::fwrite(script.data(), 1, script.size(), p);
  const int status = ::pclose(p);
  if (status != 0) {
    *why = WIFEXITED(status) && WEXITSTATUS(status) == 127
               ? "gnuplot is not installed (Debian: gnuplot-nox)"
               : "gnuplot failed (exit " + std::to_string(WEXITSTATUS(status)) + ")";
    return false;
  }
  return true;
}

}  // namespace

PlotResult write_data_stats_plots(const DataStats& s, const std::string& dir) {
  PlotResult r;
  namespace fs = std::filesystem;
  // gnuplot writes a temporary name, renamed once it succeeded: no half-written PNG.
  auto tmp = [&](const std::string& name) {
    return (fs::path(dir) / ("." + name + ".tmp")).string();
  };
  const std::pair<std::string, std::string> figs[] = {
      {"fig8_success_add.png", fig8_script(s, tmp("fig8_success_add.png"))},
      {"fig9_add_histograms.png", fig9_script(s, tmp("fig9_add_histograms.png"))}};
  for (const auto& [name, script] : figs) {
    std::string why;
    std::error_code ec;
    const bool ran = run_gnuplot(script, &why);
    if (ran && (!fs::exists(tmp(name)) || fs::file_size(tmp(name), ec) == 0)) {
      why = "gnuplot wrote nothing";
    } else if (ran) {
      const fs::path f = fs::path(dir) / name;
      fs::rename(tmp(name), f, ec);
      if (!ec) {
        r.files.push_back(f.string());
        continue;
      }
      why = "cannot rename: " + ec.message();
    }
    fs::remove(tmp(name), ec);
    return {false, name + ": " + why, r.files};
  }
  return r;
}

}  // namespace shelfplan
