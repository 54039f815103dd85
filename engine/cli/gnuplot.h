#pragma once
// PNG plots through gnuplot (Debian gnuplot-nox, pngcairo terminal) run as a subprocess. The
// data goes into a temporary file next to the PNG, the PNG is written under a temporary name
// and renamed, so a failed plot leaves nothing half-written.
#include <string>
#include <vector>

namespace shelfplan::cli {

struct PlotSeries {
  std::string title;
  std::vector<double> x, y;
  std::string style = "lines lw 2";  // gnuplot "with ..." clause
};

struct PlotSpec {
  std::string title, xlabel, ylabel;
  std::vector<PlotSeries> series;
  std::string extra;  // more gnuplot commands (ranges, keys), one per line
  int width = 800, height = 600;
};

// Writes `png`; returns "" on success, else what went wrong (gnuplot missing, its error).
std::string plot_png(const std::string& png, const PlotSpec& spec);

}  // namespace shelfplan::cli
