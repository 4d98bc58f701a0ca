#include "bench/bench_table.h"

#include <cstdio>
#include <string>

namespace radbake::bench {

const char* const kBenchCsvHeader =
    "name,knob,value,preset,patches,load_s,mesh_s,form_factors_s,quantise_s,solve_s,display_s,other_s,total_s,solution_s,shots,"
    "stop,"
    "link_bytes,link_s,usb_bulk_s,hid_s,peak_rss_kib,rss_scope,surface_rms,surface_max,patch_rms,patch_max,view_rms,view_p99,"
    "target_instructions,"
    "target_instructions_per_shot,pareto";

namespace {

// Fixed decimals (times, MiB) or significant digits (errors, CSV figures).
std::string fixed(double v, int decimals) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, v);
  return text;
}
std::string general(double v, int digits) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*g", digits, v);
  return text;
}

// A CSV cell: quoted when it holds a separator or a quote (names and values are free text).
std::string cell(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + '"';
}

// Empty when the point has no such figure (no view, no instruction count).
std::string optional_general(bool has, double v, int digits) { return has ? general(v, digits) : std::string(); }

}  // namespace

void write_bench_csv(std::ostream& out, std::span<const BenchRow> rows) {
  out << kBenchCsvHeader << '\n';
  for (const BenchRow& r : rows) {
    const StageSeconds& s = r.seconds;
    out << cell(r.name) << ',' << cell(r.knob) << ',' << cell(r.value) << ',' << cell(r.preset) << ',' << r.patches;
    for (double t : {s.load, s.mesh, s.form_factors, s.quantise, s.solve, s.display, s.other, s.total(), s.solution()})
      out << ',' << general(t, 6);
    out << ',' << r.shots << ',' << cell(r.stop) << ',' << r.link_bytes;
    for (double t : {r.link_seconds, r.projected.usb_bulk_seconds, r.projected.hid_seconds}) out << ',' << general(t, 6);
    out << ',' << r.peak_rss_kib << ',' << cell(r.rss_scope);
    for (double e : {r.error.surface_rms, r.error.surface_max, r.error.patch_rms, r.error.patch_max}) out << ',' << general(e, 6);
    out << ',' << optional_general(r.view.has_value(), r.view ? r.view->rms : 0, 6) << ','
        << optional_general(r.view.has_value(), r.view ? r.view->p99 : 0, 6) << ','
        << (r.instructions ? std::to_string(r.instructions->total) : std::string()) << ','
        << optional_general(r.instructions.has_value(), r.instructions ? r.instructions->per_shot_median : 0, 6) << ','
        << (r.on_front ? 1 : 0) << '\n';
  }
}

void write_bench_markdown(std::ostream& out, std::span<const BenchRow> rows) {
  out << "| point | knob | value | patches | form factors s | solve s | solution s | total s | shots | link bytes | USB bulk s | "
         "HID s | peak MiB "
         "| surface RMS | surface max | patch RMS | patch max | view RMS | view p99 | target instructions | front |\n"
         "| --- | --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | "
         "---: | ---: | "
         "---: | :---: |\n";
  for (const BenchRow& r : rows) {
    out << "| " << (r.preset.empty() ? r.name : "**" + r.name + "**") << " | " << r.knob << " | " << r.value << " | " << r.patches
        << " | " << fixed(r.seconds.form_factors, 3) << " | " << fixed(r.seconds.solve, 3) << " | "
        << fixed(r.seconds.solution(), 3) << " | " << fixed(r.seconds.total(), 3) << " | " << r.shots << " | " << r.link_bytes
        << " | " << fixed(r.projected.usb_bulk_seconds, 1) << " | " << fixed(r.projected.hid_seconds, 1) << " | "
        << fixed(static_cast<double>(r.peak_rss_kib) / 1024.0, 1) << (r.rss_scope == "point" ? "" : "†") << " | "
        << general(r.error.surface_rms, 3) << " | " << general(r.error.surface_max, 3) << " | " << general(r.error.patch_rms, 3)
        << " | " << general(r.error.patch_max, 3) << " | " << optional_general(r.view.has_value(), r.view ? r.view->rms : 0, 3)
        << " | " << optional_general(r.view.has_value(), r.view ? r.view->p99 : 0, 3) << " | "
        << (r.instructions ? std::to_string(r.instructions->total) : std::string()) << " | " << (r.on_front ? "●" : "") << " |\n";
  }
  out << "\n† peak of the bench process (the point ran in it), not of the point alone.\n";
}

}  // namespace radbake::bench
