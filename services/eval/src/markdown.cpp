#include "eval/markdown.hpp"

#include <cstdio>

namespace eval {

std::string format(double v, int precision) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", precision, v);
  return buffer;
}

std::string cell(const Report& report, const std::string& key, int precision) {
  const Metric* m = report.find(key);
  if (m == nullptr || m->values.empty()) {
    return "n/a";
  }
  const Summary s = m->summary();
  if (s.n == 1) {
    return format(s.mean, precision);
  }
  return format(s.mean, precision) + " ± " + format(s.sd, precision);
}

std::string seedList(const std::vector<std::uint64_t>& seeds) {
  std::string s;
  for (const std::uint64_t seed : seeds) {
    s += (s.empty() ? "" : ", ") + std::to_string(seed);
  }
  return s;
}

void tableHeader(std::ostream& md, std::initializer_list<std::string_view> columns) {
  for (const std::string_view c : columns) {
    md << "| " << c << " ";
  }
  md << "|\n";
  for (std::size_t i = 0; i < columns.size(); ++i) {
    md << "| --- ";
  }
  md << "|\n";
}

void tableRow(std::ostream& md, std::initializer_list<std::string> cells) {
  for (const std::string& c : cells) {
    md << "| " << c << " ";
  }
  md << "|\n";
}

void writeDefinitions(std::ostream& md, const Report& report) {
  md << "\n## Definitions\n\n";
  tableHeader(md, {"name", "unit", "thesis", "definition"});
  for (const Metric& m : report.metrics()) {
    tableRow(md, {"`" + m.key + "`", m.unit.empty() ? "–" : m.unit,
                  m.thesis ? format(*m.thesis, 2) : std::string("–"), m.definition});
  }
}

}  // namespace eval
