// Plots as gnuplot scripts beside their data: <base>.gp renders <base>.png and <base>.svg from CSV
// files the caller writes next to it, so a user can restyle a plot and rerun `gnuplot <base>.gp` in
// that folder. The script is run here when gnuplot is found (AISKETCH_GNUPLOT, else `gnuplot` on the
// PATH); without it the data and the script are still written, with one warning per process.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include "core/shell_quote.hpp"

namespace aisketch {

struct PlotSize {
  int width = 800, height = 500;  // px of the PNG; the SVG has the same size in its own units
};

struct PlotResult {
  bool rendered = false;
  std::string message;  // why not, when not
};

namespace gnuplot_detail {

// The gnuplot to run, or "" when there is none.
inline std::string program() {
  if (const char* env = std::getenv("AISKETCH_GNUPLOT"); env && *env) return std::filesystem::exists(env) ? env : "";
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "/usr/bin:/bin");
  for (std::string dir; std::getline(dirs, dir, ':');) {
    const std::filesystem::path p = std::filesystem::path(dir.empty() ? "." : dir) / "gnuplot";
    std::error_code ec;
    if (std::filesystem::is_regular_file(p, ec)) return p.string();
  }
  return {};
}

}  // namespace gnuplot_detail

// `body` sets titles, axes and styles and ends with one `plot` command whose data files are named
// relative to base's folder. Throws std::runtime_error when the script cannot be written.
inline PlotResult render_gnuplot(const std::filesystem::path& base, const std::string& body, PlotSize size = {}) {
  const std::string name = base.filename().string();
  const std::filesystem::path script = base.string() + ".gp";
  {
    std::ofstream gp(script, std::ios::trunc);
    gp << "# " << name << ".gp: renders " << name << ".png and " << name << ".svg; rerun with `gnuplot " << name
       << ".gp` in this folder.\n"
       << "set datafile separator ','\n"
       << "set terminal pngcairo size " << size.width << "," << size.height << " enhanced font 'Liberation Sans,11'\n"
       << "set output '" << name << ".png'\n"
       << body << (body.empty() || body.back() == '\n' ? "" : "\n") << "set terminal svg size " << size.width << ","
       << size.height << " dynamic enhanced font 'Liberation Sans,11'\n"
       << "set output '" << name << ".svg'\n"
       << "replot\n"
       << "unset output\n";
    if (!gp.flush()) throw std::runtime_error("cannot write " + script.string());
  }
  PlotResult r;
  const std::string gnuplot = gnuplot_detail::program();
  if (gnuplot.empty()) {
    r.message = "gnuplot is not installed: wrote the data and " + script.filename().string() +
                " without rendering (apt-get install gnuplot-nox)";
    static bool warned = false;
    if (!warned) std::cerr << "warning: " << r.message << std::endl;
    warned = true;
    return r;
  }
  const std::filesystem::path dir = base.parent_path().empty() ? std::filesystem::path(".") : base.parent_path();
  const std::string cmd =
      "cd " + shell_quote(dir.string()) + " && " + shell_quote(gnuplot) + " " + shell_quote(name + ".gp") + " 2>&1";
  std::string out;
  if (FILE* p = popen(cmd.c_str(), "r")) {
    char buf[512];
    for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, p)) > 0;) out.append(buf, n);
    const int rc = pclose(p);
    r.rendered = rc == 0;
  }
  if (!r.rendered) {
    r.message =
        "gnuplot could not render " + script.filename().string() + (out.empty() ? "" : ": " + out.substr(0, 300));
    std::cerr << "warning: " << r.message << std::endl;
  }
  return r;
}

// One CSV cell: numbers as they are, text quoted.
inline std::string csv_text(const std::string& s) {
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

}  // namespace aisketch
