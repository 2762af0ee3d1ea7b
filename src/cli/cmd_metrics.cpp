// dustagg metrics FILE... : structure metrics (SPEC section 7) of aggregate
// files, one row per file, as an aligned table, CSV or JSON. Column names and
// order come from metrics::metrics_table(), the one place they are defined.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "core/error.hpp"
#include "io/aggregate_text_reader.hpp"
#include "metrics/aggregate_metrics.hpp"

namespace dustagg::cli {

namespace {

struct MetricsArgs {
  std::vector<std::string> files;
  std::string format = "table";
  std::string convention = "solid";
  double density = 2.25;
  int directions = metrics::kDefaultCrossSectionDirections;
};

struct Row {
  std::string file;
  metrics::StructureMetrics m;
};

std::string format_value(const metrics::NamedMetric& v, bool full_precision) {
  if (std::isnan(v.value)) return "nan";
  if (v.kind != metrics::MetricKind::real) return fmt::format("{}", static_cast<long long>(v.value));
  return full_precision ? fmt::format("{}", v.value) : fmt::format("{:.6g}", v.value);
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

void print_table(const std::vector<Row>& rows, std::ostream& os) {
  std::vector<std::vector<std::string>> cells;
  std::vector<std::string> head{"file"};
  for (const auto& v : metrics::metrics_table(rows.front().m)) head.emplace_back(v.name);
  cells.push_back(head);
  for (const Row& row : rows) {
    std::vector<std::string> line{row.file};
    for (const auto& v : metrics::metrics_table(row.m)) line.push_back(format_value(v, false));
    cells.push_back(std::move(line));
  }
  std::vector<std::size_t> width(head.size(), 0);
  for (const auto& line : cells)
    for (std::size_t c = 0; c < line.size(); ++c) width[c] = std::max(width[c], line[c].size());
  for (const auto& line : cells) {
    std::string out;
    for (std::size_t c = 0; c < line.size(); ++c) {
      if (c > 0) out += "  ";
      out += c == 0 ? fmt::format("{:<{}}", line[c], width[c]) : fmt::format("{:>{}}", line[c], width[c]);
    }
    os << out << '\n';
  }
}

void print_csv(const std::vector<Row>& rows, std::ostream& os) {
  std::string head = "file";
  for (const auto& v : metrics::metrics_table(rows.front().m)) {
    head += ',';
    head += v.name;
  }
  os << head << '\n';
  for (const Row& row : rows) {
    std::string line = csv_field(row.file);
    for (const auto& v : metrics::metrics_table(row.m)) {
      line += ',';
      line += format_value(v, true);
    }
    os << line << '\n';
  }
}

nlohmann::ordered_json row_json(const Row& row) {
  nlohmann::ordered_json obj;
  obj["file"] = row.file;
  for (const auto& v : metrics::metrics_table(row.m)) {
    const std::string key(v.name);
    if (std::isnan(v.value))
      obj[key] = nullptr;  // JSON has no NaN
    else if (v.kind == metrics::MetricKind::integer)
      obj[key] = static_cast<long long>(v.value);
    else if (v.kind == metrics::MetricKind::boolean)
      obj[key] = v.value != 0.0;
    else
      obj[key] = v.value;
  }
  obj["warnings"] = row.m.warnings;
  return obj;
}

void print_json(const std::vector<Row>& rows, std::ostream& os) {
  nlohmann::ordered_json arr = nlohmann::ordered_json::array();
  for (const Row& row : rows) arr.push_back(row_json(row));
  os << arr.dump(2) << '\n';
}

void run_metrics(const MetricsArgs& args) {
  metrics::MetricsOptions opt;
  opt.convention = args.convention == "point-mass" ? metrics::InertiaConvention::point_mass
                                                   : metrics::InertiaConvention::solid;
  if (!(args.density > 0.0) || !std::isfinite(args.density))
    throw ConfigError("--density", fmt::format("{}", args.density), "a finite density > 0 in g/cm^3");
  if (args.directions < 1) throw ConfigError("--directions", std::to_string(args.directions), "an integer >= 1");
  opt.density = args.density;
  opt.cross_section_directions = args.directions;

  // Read and measure every file before printing anything: a bad file stops
  // the command without a partial table.
  std::vector<Row> rows;
  if (std::count(args.files.begin(), args.files.end(), "-") > 1)
    throw ConfigError("files", "\"-\"", "standard input can be read once: give '-' at most once");
  for (const std::string& f : args.files) {
    // '-': standard input (another program's output, piped in)
    const io::AggregateText agg = f == "-" ? io::parse_aggregate_text(std::cin, "stdin") : io::read_aggregate_text(f);
    // a stage file stacks every stage of a growth: measured as one aggregate
    // it would be all of them at once, overlapping
    if (std::find(agg.columns.begin(), agg.columns.end(), "stage") != agg.columns.end())
      throw ConfigError("files", "\"" + f + "\"",
                        "holds every stage of a growth (a library aggregate or OUT.stages.txt: a 'stage' column), "
                        "not one aggregate; the metrics of each stage are in its .json (stage_metrics), or measure "
                        "the rows of one stage (numpy: a[a[:, 0] == M, 1:])");
    rows.push_back({f, metrics::compute_metrics(agg.x, agg.r, opt)});
  }
  for (const Row& row : rows)
    for (const std::string& w : row.m.warnings) std::fprintf(stderr, "dustagg: warning: %s: %s\n", row.file.c_str(), w.c_str());
  if (args.format == "csv")
    print_csv(rows, std::cout);
  else if (args.format == "json")
    print_json(rows, std::cout);
  else
    print_table(rows, std::cout);
  std::cout.flush();
}

}  // namespace

void add_metrics_command(CLI::App& app) {
  auto args = std::make_shared<MetricsArgs>();
  CLI::App* sub = app.add_subcommand(
      "metrics",
      "structure metrics of aggregate files (dustagg's own '# x y z r ...' files or plain 'x y z r' text)");
  sub->add_option("files", args->files, "aggregate files, one output row each ('-': standard input)")->required();
  sub->add_option("--format", args->format, "output format")
      ->check(CLI::IsMember({"table", "csv", "json"}))
      ->capture_default_str();
  sub->add_option("--convention", args->convention,
                  "inertia convention: solid (each sphere's own 0.4 m r^2 included) or point-mass")
      ->check(CLI::IsMember({"solid", "point-mass"}))
      ->capture_default_str();
  sub->add_option("--density", args->density, "material density [g/cm^3] (only mass and I_k depend on it)")
      ->capture_default_str();
  sub->add_option("--directions", args->directions, "number of directions for the orientation-averaged cross-section")
      ->capture_default_str();
  sub->callback([args] { run_metrics(*args); });
}

}  // namespace dustagg::cli
