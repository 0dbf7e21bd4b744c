#pragma once
// The columns of a test's history, declared once. A row type declares them, in order, in
//   template <class V, class Self> static void columns(V& v, Self& row);
// by calling
//   v.text(name, field, doc)                   the stage name (no unit);
//   v.real(name, unit, field, digits, doc)     a number, written with `digits` significant
//                                              digits;
//   v.count(name, unit, field, doc)            an integer;
//   v.derived(name, unit, value, digits, doc)  written, computed from the row's fields, not
//                                              saved;
//   v.kept(field)                              saved in checkpoints, not written;
//   v.list(prefix, items, columns)             one group of columns per item, named prefix1_…,
//                                              prefix2_… (the count of the first row);
// a unit "" writes no brackets; `doc` says in one line how the value is computed. The CSV
// header, the CSV rows, the checkpointed rows and the column reference of the docs are the
// visitors below.

#include "grainlab/base/binary_io.hpp"

#include <cstdint>
#include <fmt/format.h>
#include <iterator>
#include <string>
#include <vector>

namespace grainlab::lab {

/// "name [unit]," for every column.
class CsvHeader {
  public:
    explicit CsvHeader(std::string& out) : out_(out) {}
    void text(const char* name, const std::string&, const char*) { add(name, ""); }
    template <class T>
    void real(const char* name, const char* unit, const T&, int, const char*) {
        add(name, unit);
    }
    template <class T>
    void count(const char* name, const char* unit, const T&, const char*) {
        add(name, unit);
    }
    void derived(const char* name, const char* unit, double, int, const char*) { add(name, unit); }
    template <class T>
    void kept(const T&) {}
    template <class Item, class Columns>
    void list(const char* prefix, const std::vector<Item>& items, Columns&& columns) {
        const Item blank{};
        for (std::size_t k = 1; k <= items.size(); ++k) {
            prefix_ = fmt::format("{}{}_", prefix, k);
            columns(*this, blank);
        }
        prefix_.clear();
    }

  private:
    void add(const char* name, const char* unit) {
        if (!out_.empty()) out_ += ',';
        out_ += prefix_;
        out_ += name;
        if (*unit) fmt::format_to(std::back_inserter(out_), " [{}]", unit);
    }
    std::string& out_;
    std::string prefix_;
};

/// One CSV line (without its newline).
class CsvLine {
  public:
    explicit CsvLine(std::string& out) : out_(out) {}
    void text(const char*, const std::string& v, const char*) { next(), out_ += v; }
    template <class T>
    void real(const char*, const char*, const T& v, int digits, const char*) {
        next(), fmt::format_to(std::back_inserter(out_), "{:.{}g}", v, digits);
    }
    template <class T>
    void count(const char*, const char*, const T& v, const char*) {
        next(), fmt::format_to(std::back_inserter(out_), "{}", v);
    }
    void derived(const char* name, const char* unit, double v, int digits, const char* doc) {
        real(name, unit, v, digits, doc);
    }
    template <class T>
    void kept(const T&) {}
    template <class Item, class Columns>
    void list(const char*, const std::vector<Item>& items, Columns&& columns) {
        for (const Item& x : items) columns(*this, x);
    }

  private:
    void next() {
        if (!first_) out_ += ',';
        first_ = false;
    }
    std::string& out_;
    bool first_ = true;
};

/// A row into a checkpoint: every column but the derived ones, and the kept fields.
class SaveColumns {
  public:
    explicit SaveColumns(BinaryWriter& w) : w_(w) {}
    void text(const char*, const std::string& v, const char*) { w_.str(v); }
    template <class T>
    void real(const char*, const char*, const T& v, int, const char*) {
        w_.pod(v);
    }
    template <class T>
    void count(const char*, const char*, const T& v, const char*) {
        w_.pod(v);
    }
    void derived(const char*, const char*, double, int, const char*) {}
    template <class T>
    void kept(const T& v) {
        w_.pod(v);
    }
    template <class Item, class Columns>
    void list(const char*, const std::vector<Item>& items, Columns&& columns) {
        w_.pod(static_cast<std::uint64_t>(items.size()));
        for (const Item& x : items) columns(*this, x);
    }

  private:
    BinaryWriter& w_;
};

/// A row back from a checkpoint.
class LoadColumns {
  public:
    explicit LoadColumns(BinaryReader& r) : r_(r) {}
    void text(const char*, std::string& v, const char*) { v = r_.str(); }
    template <class T>
    void real(const char*, const char*, T& v, int, const char*) {
        r_.pod(v);
    }
    template <class T>
    void count(const char*, const char*, T& v, const char*) {
        r_.pod(v);
    }
    void derived(const char*, const char*, double, int, const char*) {}
    template <class T>
    void kept(T& v) {
        r_.pod(v);
    }
    template <class Item, class Columns>
    void list(const char*, std::vector<Item>& items, Columns&& columns) {
        const auto n = r_.pod<std::uint64_t>();
        if (n > 100000) r_.fail("a row's list length is implausible");
        items.resize(n);
        for (Item& x : items) columns(*this, x);
    }

  private:
    BinaryReader& r_;
};

/// The Markdown rows of the column reference: | column | unit | how it is computed |; a list's
/// columns once, as prefixk_….
class ColumnReference {
  public:
    explicit ColumnReference(std::string& out) : out_(out) {}
    void text(const char* name, const std::string&, const char* doc) { add(name, "", doc); }
    template <class T>
    void real(const char* name, const char* unit, const T&, int, const char* doc) {
        add(name, unit, doc);
    }
    template <class T>
    void count(const char* name, const char* unit, const T&, const char* doc) {
        add(name, unit, doc);
    }
    void derived(const char* name, const char* unit, double, int, const char* doc) {
        add(name, unit, doc);
    }
    template <class T>
    void kept(const T&) {}
    template <class Item, class Columns>
    void list(const char* prefix, const std::vector<Item>&, Columns&& columns) {
        const Item blank{};
        prefix_ = fmt::format("{}k_", prefix);
        columns(*this, blank);
        prefix_.clear();
    }

  private:
    void add(const char* name, const char* unit, const char* doc) {
        std::string text; // a cell holds no bare |
        for (const char* c = doc; *c; ++c) {
            if (*c == '|') text += '\\';
            text += *c;
        }
        fmt::format_to(std::back_inserter(out_), "| `{}{}` | {} | {} |\n", prefix_, name,
                       *unit ? unit : "", text);
    }
    std::string& out_;
    std::string prefix_;
};

/// The column reference of a row type, as a Markdown table.
template <class Row>
std::string column_table() {
    std::string out = "| column | unit | how it is computed |\n|---|---|---|\n";
    ColumnReference ref(out);
    const Row blank{};
    Row::columns(ref, blank);
    return out;
}

/// The header of a test's history.csv (names with their units).
template <class Row>
std::string history_header() {
    std::string out;
    CsvHeader header(out);
    const Row blank{};
    Row::columns(header, blank);
    return out;
}

/// history.csv of a test: the header, then one line per row.
template <class Row>
std::string history_csv(const std::vector<Row>& rows) {
    std::string out;
    const Row blank{};
    CsvHeader header(out);
    Row::columns(header, rows.empty() ? blank : rows.front());
    out += '\n';
    out.reserve(out.size() * (rows.size() + 1));
    for (const Row& r : rows) {
        CsvLine line(out);
        Row::columns(line, r);
        out += '\n';
    }
    return out;
}

} // namespace grainlab::lab
