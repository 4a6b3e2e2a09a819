#pragma once
// Strict CSV reading shared by every trial-log reader. Every error names the file, the line (and
// for a bad cell the column, by number and name), what was expected and what was found, so a
// user can fix an exported log without reading this code.
#include <map>
#include <string>
#include <vector>

namespace twin::calibration {

/// A CSV file as text cells, after optional "# key: value" metadata lines before the header.
struct TextTable {
  std::string file;                            ///< origin named in errors
  std::vector<std::string> header;             ///< column names, file order
  std::vector<std::vector<std::string>> rows;  ///< rows x header.size() cells
  std::vector<int> line_of_row;                ///< 1-based line number of each row
  std::map<std::string, std::string> metadata; ///< from "# key: value" lines before the header
  std::map<std::string, int> metadata_line;     ///< line of each metadata key
  int header_line = 0;

  /// Index of `name` in the header, or -1.
  int columnIndex(const std::string& name) const;
};

/// Named numeric columns (only those asked for), each of length rowCount().
struct NumericTable {
  std::string file;
  std::map<std::string, std::vector<double>> columns;
  std::vector<int> line_of_row;
  std::map<std::string, std::string> metadata;
  std::map<std::string, int> metadata_line;

  bool has(const std::string& name) const { return columns.count(name) != 0; }
  const std::vector<double>& column(const std::string& name) const;
  std::size_t rowCount() const { return line_of_row.size(); }
};

/// Splits `text` into a TextTable. Errors: empty input, a row whose cell count differs from the
/// header's. `separator` is ',' for our formats, ';' for the silicone files.
TextTable parseTextCsv(const std::string& text, const std::string& origin, char separator = ',');
TextTable readTextCsv(const std::string& path, char separator = ',');

/// Converts the required columns (error if absent, listing what was found) and the optional ones
/// that are present; every cell must be a finite number. At least one data row is required.
NumericTable toNumericTable(const TextTable& table, const std::vector<std::string>& required,
                            const std::vector<std::string>& optional = {});

/// Parses one cell as a finite number or throws naming file, line, column and the text found.
double parseNumberCell(const std::string& file, int line, int column_index, const std::string& column_name,
                       const std::string& cell);

/// `value` printed with `printf_format` (e.g. "%.4f"), or an empty cell when it is not finite: the
/// outputs' way of saying that a quantity was not measured (never a 0 that reads as a result).
std::string csvNumber(double value, const char* printf_format);

/// Reads a whole file; a missing or unreadable file is an InputError.
std::string readWholeFile(const std::string& path);

std::string trim(const std::string& s);

}  // namespace twin::calibration
