// The CSV of hunt's tables (results.csv, aggregate.csv, shapes.csv): a field is quoted when it
// holds a comma, a quote or a line break, a quote inside doubled.
#pragma once

#include <string>
#include <vector>

namespace hunt {

std::string csv_field(const std::string& s);
// One line's fields (a quoted field may hold commas and doubled quotes).
std::vector<std::string> csv_split(const std::string& line);

}  // namespace hunt
