#pragma once
// Reading TOML tables with errors a user can act on: every message names the file, the key (as
// a dotted path) and the accepted range; unknown keys are errors with the closest known key.
// Quantities may carry units as strings ("300 mm", "100 kPa", "2 GiB"); a bare number is SI.

#include <initializer_list>
#include <memory>
#include <optional>
#include <string>
#include <system_error>
#include <toml++/toml.h>
#include <vector>

namespace grainlab::io {

/// What a quantity measures; `fraction` accepts "%" ("20 %" = 0.2), `rate` is per second
/// ("1/s", "%/s", "%/min").
enum class Dimension {
    none,
    length,
    stress,
    density,
    memory,
    fraction,
    rate,
    force,
    speed,
    frequency,
    time,
    stiffness
};
/// The SI unit of values of that dimension ("" for plain numbers and fractions).
const char* si_name(Dimension d);
/// The units a value of that dimension may be given in ("m, cm, mm, …"; "" for none).
std::string unit_names(Dimension d);
/// The SI factor of a unit of any dimension ("kPa": 1e3, "%": 0.01, "mm": 1e-3); none when no
/// dimension has it.
std::optional<double> unit_factor(const std::string& unit);

/// The text of a quantity, "20 MPa", split into its number and unit: a decimal number (no
/// hexadecimal, no locale; a leading '+' allowed), then the unit trimmed of spaces ("" for a
/// plain number). `error`: invalid_argument where the text does not start with a finite number,
/// result_out_of_range where the number is beyond a double's.
struct QuantityText {
    double value = 0.0;
    std::string unit;
    std::errc error{};
};
QuantityText split_quantity(const std::string& text);

class TomlReader {
  public:
    /// Parses the file; a syntax error becomes a SetupError with its line and column.
    explicit TomlReader(const std::string& path);
    /// Parses the file, then applies command-line overrides "dotted.key=value" (a TOML value;
    /// anything that does not parse as one is taken as a string: --set test.confining=200kPa).
    TomlReader(const std::string& path, const std::vector<std::string>& overrides);
    TomlReader(const std::string& file, const toml::table& table, std::string prefix);

    const std::string& file() const { return file_; }
    /// Dotted path of this table in the file ("" for the root).
    const std::string& prefix() const { return prefix_; }
    bool has(const std::string& key) const { return table_->contains(key); }
    /// The node at key (which must exist: check has() first).
    const toml::node& node(const std::string& key) const { return *table_->get(key); }
    /// Sub-table (empty if absent, an error if the key holds something else).
    /// The tables of the array of tables `key` ([[prefix.key]] in the file); none if absent.
    std::vector<TomlReader> tables(const std::string& key) const;
    TomlReader table(const std::string& key) const;

    double number(const std::string& key, Dimension dim, std::optional<double> fallback, double lo,
                  double hi, const char* range) const;
    std::int64_t integer(const std::string& key, std::optional<std::int64_t> fallback,
                         std::int64_t lo, std::int64_t hi) const;
    bool boolean(const std::string& key, bool fallback) const;
    std::string choice(const std::string& key, const std::vector<std::string>& options,
                       std::optional<std::string> fallback) const;
    std::string string(const std::string& key, std::optional<std::string> fallback) const;
    /// An array of arrays of quantities (rows), one column per dimension given.
    std::vector<std::vector<double>> rows(const std::string& key,
                                          const std::vector<Dimension>& columns) const;

    /// Throws if the table holds a key not in `known`.
    void only(const std::vector<std::string>& known) const;

    /// "file: key" for messages.
    std::string where(const std::string& key) const;
    [[noreturn]] void fail(const std::string& key, const std::string& message) const;

    /// Value in SI of a quantity node (number or "value unit" string).
    double quantity(const toml::node& n, Dimension dim, const std::string& key) const;

  private:
    std::string file_;
    std::shared_ptr<toml::table> root_;
    const toml::table* table_ = nullptr;
    std::string prefix_;
};

} // namespace grainlab::io
