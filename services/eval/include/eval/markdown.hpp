// The text of report.md (issue 8), shared by the sections of every experiment of thesis
// chapter 7: numbers at a fixed precision, a metric's "mean ± sd" cell, markdown table rows and
// the closing table of definitions.
#pragma once

#include <cstdint>
#include <initializer_list>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "eval/report.hpp"

namespace eval {

// `v` with `precision` digits after the point.
std::string format(double v, int precision);

// "mean ± sd" of a metric over its values (just the mean for one value), "n/a" when it has none.
std::string cell(const Report& report, const std::string& key, int precision);

// The seeds as "1, 2, 3".
std::string seedList(const std::vector<std::uint64_t>& seeds);

// A markdown table's header and separator line: "| a | b |\n| --- | --- |\n".
void tableHeader(std::ostream& md, std::initializer_list<std::string_view> columns);

// One markdown table row: "| a | b |\n".
void tableRow(std::ostream& md, std::initializer_list<std::string> cells);

// "## Definitions": every metric's key, unit, thesis value and one-sentence definition.
void writeDefinitions(std::ostream& md, const Report& report);

}  // namespace eval
