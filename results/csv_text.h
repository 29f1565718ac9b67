// CSV as the exported results use it (reference/results/README.md): RFC 4180 quoting, numbers in
// shortest round-trip decimal (std::to_chars), so a double goes through text and back bit for bit.
// Files may be gzip-compressed (zlib); reading accepts plain and compressed files alike.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace codelevel::results {

// The most a file read by read_maybe_gzip may hold once decompressed (256 MiB): a few times the
// largest shipped table (reference/results/tables/iterations.csv.gz, 44 MB of text), so a small
// gzip file that inflates to gigabytes is refused instead of exhausting memory.
constexpr std::size_t kMaxFileBytes = std::size_t{256} << 20;

// The most memory the records of the CSV tables alive in this process may take together (512
// MiB, estimated from the strings and vectors that hold them): a file of many tiny fields takes
// far more memory parsed than as text, and an import holds all its tables at once.
constexpr std::size_t kMaxParsedBytes = std::size_t{512} << 20;

// A table's share of kMaxParsedBytes, given back when the table is destroyed.
class ParsedBytes {
 public:
  ParsedBytes() = default;
  ~ParsedBytes();
  ParsedBytes(const ParsedBytes& other);
  ParsedBytes(ParsedBytes&& other) noexcept;
  ParsedBytes& operator=(ParsedBytes other) noexcept;

  // Takes `bytes` more; false (taking nothing) if the tables alive would then take more than
  // `max_bytes`.
  bool take(std::size_t bytes, std::size_t max_bytes);

 private:
  std::size_t bytes_ = 0;
};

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
  ParsedBytes memory;                             // the records' share of kMaxParsedBytes

  // Index of column `name`; throws InputError naming the file if it is absent and `required`,
  // or if the header names it twice (which of the two holds the values is not known).
  int column(const std::string& name, bool required = true) const;
};

// Parses CSV text in place; throws InputError naming `source` and the line on an unterminated
// quote or a record whose field count differs from the header's, and naming `source` and the
// limit if its records would bring the CSV tables alive in this process over `max_bytes` of
// memory (kMaxParsedBytes).
CsvTable parse_csv(const std::string& text, const std::string& source,
                   std::size_t max_bytes = kMaxParsedBytes);

// Reads a whole file, gunzipping it if it is gzip-compressed (one or more gzip members, nothing
// after them); throws InputError naming it if it cannot be read, is corrupt or truncated gzip, has
// data after its gzip stream, or holds more than `limit` bytes (kMaxFileBytes) decompressed.
std::string read_maybe_gzip(const std::string& path, std::size_t limit = kMaxFileBytes);

// Writes `text` gzip-compressed to `path` (deterministic bytes: no name, no time stamp),
// atomically; throws FileWriteError naming it on failure (common/atomic_file.h).
void write_gzip(const std::string& path, const std::string& text);

// Writes `text` to `path` atomically; throws FileWriteError naming it on failure, leaving no
// partial file (common/atomic_file.h).
void write_text(const std::string& path, const std::string& text);

}  // namespace codelevel::results
