#include "engine/cli/gnuplot.h"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace shelfplan::cli {
namespace {

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

}  // namespace

std::string plot_png(const std::string& png, const PlotSpec& spec) {
  const std::string base = png + ".tmp" + std::to_string(::getpid());
  const std::string data = base + ".dat", script = base + ".gp", image = base + ".png";
  const auto cleanup = [&] {
    std::error_code ec;
    for (const std::string& f : {data, script, image}) std::filesystem::remove(f, ec);
  };
  {
    std::ofstream d(data);
    if (!d) return "cannot write " + data;
    for (const PlotSeries& s : spec.series) {
      for (size_t i = 0; i < s.x.size() && i < s.y.size(); ++i)
        d << s.x[i] << ' ' << s.y[i] << '\n';
      d << "\n\n";  // gnuplot data blocks, selected with `index`
    }
  }
  std::ostringstream gp;
  gp << "set terminal pngcairo size " << spec.width << "," << spec.height << " font 'Sans,11'\n"
     << "set output " << quoted(image) << "\n"
     << "set title " << quoted(spec.title) << "\n"
     << "set xlabel " << quoted(spec.xlabel) << "\n"
     << "set ylabel " << quoted(spec.ylabel) << "\n"
     << "set grid\n"
     << spec.extra << "\n"
     << "plot ";
  for (size_t i = 0; i < spec.series.size(); ++i)
    gp << (i ? ", " : "") << quoted(data) << " index " << i << " using 1:2 with "
       << spec.series[i].style << " title " << quoted(spec.series[i].title);
  gp << "\n";
  {
    std::ofstream s(script);
    if (!s) {
      cleanup();
      return "cannot write " + script;
    }
    s << gp.str();
  }
  const std::string cmd = "gnuplot " + quoted(script) + " 2>&1";
  FILE* pipe = ::popen(cmd.c_str(), "r");
  if (!pipe) {
    cleanup();
    return "cannot run gnuplot";
  }
  std::string output;
  char buf[256];
  while (std::fgets(buf, sizeof buf, pipe)) output += buf;
  const int rc = ::pclose(pipe);
  if (rc != 0 || !std::filesystem::exists(image)) {
    cleanup();
    return "gnuplot failed for " + png +
           (output.empty() ? " (is gnuplot-nox installed?)" : ": " + output);
  }
  std::error_code ec;
  std::filesystem::rename(image, png, ec);
  cleanup();
  if (ec) return "cannot write " + png + ": " + ec.message();
  return "";
}

}  // namespace shelfplan::cli
