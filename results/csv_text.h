// CSV as the exported results use it (reference/results/README.md): RFC 4180 quoting, numbers in
// shortest round-trip decimal (std::to_chars), so a double goes through text and back bit for bit.
// Files may be gzip-compressed (zlib); reading accepts plain and compressed files alike.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace codelevel::results {

// One field, quoted when it holds a comma, quote, CR or LF.
std::string csv_field(const std::string& text);

// One record: the fields joined by commas, each quoted as needed, ending in "\n".
std::string csv_record(const std::vector<std::string>& fields);

// A double in shortest round-trip decimal ("0.1", "-1", "2512.3456789012346", "inf", "nan").
std::string exact_number(double v);

// Parses exact_number's text (any decimal or "inf"/"-inf"/"nan"); false if it is not a number.
bool parse_exact_number(const std::string& text, double& out);

// Parses a decimal integer; false if it is not one.
bool parse_integer(const std::string& text, std::int64_t& out);

// A parsed CSV file: its header and records, each with the line it starts on.
struct CsvTable {
  std::string source;                             // file name, for errors
  std::vector<std::string> header;                // column names
  std::vector<std::vector<std::string>> records;  // data records, as many fields as the header
  std::vector<int> lines;                         // 1-based line of each record

  // Index of column `name`; throws InputError naming the file if it is absent and `required`.
  int column(const std::string& name, bool required = true) const;
};

// Parses CSV text; throws InputError naming `source` and the line on an unterminated quote or a
// record whose field count differs from the header's.
CsvTable parse_csv(const std::string& text, const std::string& source);

// Reads a whole file, gunzipping it if it is gzip-compressed; throws InputError naming it.
std::string read_maybe_gzip(const std::string& path);

// Writes `text` gzip-compressed to `path` (deterministic bytes: no name, no time stamp).
void write_gzip(const std::string& path, const std::string& text);

// Writes `text` to `path`; throws InputError naming it on failure.
void write_text(const std::string& path, const std::string& text);

}  // namespace codelevel::results
