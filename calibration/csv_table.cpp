#include "calibration/csv_table.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "core/error.h"
#include "core/text_file.h"

namespace twin::calibration {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r\n");
  return s.substr(b, e - b + 1);
}

namespace {

std::vector<std::string> splitCells(const std::string& line, char separator) {
  std::vector<std::string> cells;
  std::string cell;
  for (char c : line) {
    if (c == separator) {
      cells.push_back(trim(cell));
      cell.clear();
    } else {
      cell += c;
    }
  }
  cells.push_back(trim(cell));
  return cells;
}

std::string joinNames(const std::vector<std::string>& names) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) out += (i ? "," : "") + names[i];
  return out;
}

}  // namespace

int TextTable::columnIndex(const std::string& name) const {
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return static_cast<int>(i);
  return -1;
}

const std::vector<double>& NumericTable::column(const std::string& name) const {
  auto it = columns.find(name);
  if (it == columns.end()) throw InputError(file, name, "column was not read (internal: ask for it as required/optional)");
  return it->second;
}

std::string readWholeFile(const std::string& path) { return readTextFile(path, "a trial or data file"); }

TextTable parseTextCsv(const std::string& text, const std::string& origin, char separator) {
  TextTable table;
  table.file = origin;
  std::istringstream in(text);
  std::string line;
  int line_no = 0;
  bool have_header = false;
  while (std::getline(in, line)) {
    ++line_no;
    const std::string t = trim(line);
    if (!have_header) {
      if (t.empty()) continue;
      if (t[0] == '#') {
        // Metadata line "# key: value"; other comments are allowed and ignored.
        const auto colon = t.find(':');
        if (colon != std::string::npos) {
          const std::string key = trim(t.substr(1, colon - 1));
          // As with a column named twice, a key given twice would let the last line silently win
          // (a trial labelled tomato and then kiwi trains kiwi).
          if (auto seen = table.metadata_line.find(key); seen != table.metadata_line.end())
            throw InputError(origin, key, "line " + std::to_string(line_no) + ": '# " + key + ":' is given twice (lines " +
                                              std::to_string(seen->second) + " and " + std::to_string(line_no) +
                                              "); expected each metadata key once");
          table.metadata[key] = trim(t.substr(colon + 1));
          table.metadata_line[key] = line_no;
        }
        continue;
      }
      table.header = splitCells(t, separator);
      table.header_line = line_no;
      have_header = true;
      // A name given twice would make the column read depend on which one comes first.
      for (std::size_t i = 0; i < table.header.size(); ++i) {
        for (std::size_t j = i + 1; j < table.header.size(); ++j) {
          if (table.header[i].empty() || table.header[i] != table.header[j]) continue;
          throw InputError(origin, table.header[i], "line " + std::to_string(line_no) + ": column '" + table.header[i] +
                                                        "' appears twice (columns " + std::to_string(i + 1) + " and " +
                                                        std::to_string(j + 1) + "); expected each column once");
        }
      }
      continue;
    }
    if (t.empty()) continue;  // trailing blank lines are harmless
    std::vector<std::string> cells = splitCells(t, separator);
    // Trailing empty cells ("1;2;;;") are padding in spreadsheet exports, not data.
    while (cells.size() > table.header.size() && cells.back().empty()) cells.pop_back();
    if (cells.size() != table.header.size()) {
      throw InputError(origin, "", "line " + std::to_string(line_no) + ": expected " +
                                       std::to_string(table.header.size()) + " cells (" + joinNames(table.header) +
                                       "), found " + std::to_string(cells.size()));
    }
    table.rows.push_back(std::move(cells));
    table.line_of_row.push_back(line_no);
  }
  if (!have_header) {
    throw InputError(origin, "", "file is empty: expected a header line naming the columns, then data rows");
  }
  return table;
}

TextTable readTextCsv(const std::string& path, char separator) {
  return parseTextCsv(readWholeFile(path), path, separator);
}

std::string csvNumber(double value, const char* printf_format) {
  if (!std::isfinite(value)) return "";
  char buf[64];
  std::snprintf(buf, sizeof buf, printf_format, value);
  return buf;
}

double parseNumberCell(const std::string& file, int line, int column_index, const std::string& column_name,
                       const std::string& cell) {
  const std::string where = "line " + std::to_string(line) + ", column " + std::to_string(column_index + 1);
  if (cell.empty()) throw InputError(file, column_name, where + ": expected a number, found an empty cell");
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(cell.c_str(), &end);
  if (end == cell.c_str() || *end != '\0' || errno == ERANGE || !std::isfinite(v)) {
    throw InputError(file, column_name, where + ": expected a finite number, found " + textForMessage(cell));
  }
  return v;
}

NumericTable toNumericTable(const TextTable& table, const std::vector<std::string>& required,
                            const std::vector<std::string>& optional) {
  NumericTable out;
  out.file = table.file;
  out.metadata = table.metadata;
  out.metadata_line = table.metadata_line;
  out.line_of_row = table.line_of_row;
  auto convert = [&](const std::string& name, int idx) {
    std::vector<double> values;
    values.reserve(table.rows.size());
    for (std::size_t r = 0; r < table.rows.size(); ++r) {
      values.push_back(parseNumberCell(table.file, table.line_of_row[r], idx, name, table.rows[r][idx]));
    }
    out.columns[name] = std::move(values);
  };
  for (const std::string& name : required) {
    const int idx = table.columnIndex(name);
    if (idx < 0) {
      throw InputError(table.file, name,
                       "line " + std::to_string(table.header_line) + ": missing required column '" + name +
                           "'; expected columns " + joinNames(required) + ", found " + joinNames(table.header));
    }
    convert(name, idx);
  }
  for (const std::string& name : optional) {
    const int idx = table.columnIndex(name);
    if (idx >= 0) convert(name, idx);
  }
  if (table.rows.empty()) {
    throw InputError(table.file, "", "no data rows after the header on line " + std::to_string(table.header_line));
  }
  return out;
}

}  // namespace twin::calibration
