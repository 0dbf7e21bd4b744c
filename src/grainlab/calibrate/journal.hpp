#pragma once
// The journal of a calibration (journal.jsonl in its folder): one JSON line per finished
// candidate run, appended and flushed to the disk as each ends, after a first line that
// fingerprints the calibration. A calibration started again reads it back and takes every
// point it holds from it instead of running it again; a line cut short by a crash is ignored.

#include "grainlab/calibrate/design.hpp"

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace grainlab::calibrate {

struct Evaluation {
    Point u;          ///< the candidate, in [0, 1]^k
    int specimen = 0; ///< 0: the calibration's specimen, 1: the repeated one
    std::string role; ///< design, repeat, search, probe, morris
    int run = 0;      ///< its folder, runs/NNNN
    bool ok = false;  ///< the run finished (its results are in samples)
    std::vector<std::vector<double>> samples; ///< per target: sample() of the run
    double wall_s = 0.0;
};

/// The same candidate: the same bits of u and the same specimen.
bool same_point(const Evaluation& e, const Point& u, int specimen);

class Journal {
  public:
    /// Opens `path`; an existing journal of another fingerprint is a SetupError (the
    /// calibration changed), unless `restart`, which begins it anew.
    Journal(const std::filesystem::path& path, const std::string& fingerprint, bool restart);
    const std::vector<Evaluation>& entries() const { return entries_; }
    /// Appends and flushes one line.
    void append(const Evaluation& e);
    /// Lines that could not be read (a crash in the middle of a write).
    std::size_t torn() const { return torn_; }

  private:
    std::filesystem::path path_;
    std::vector<Evaluation> entries_;
    std::size_t torn_ = 0;
};

/// A 64-bit FNV-1a hash of `text` as 16 hex digits: the same on every machine.
std::string fingerprint(const std::string& text);

} // namespace grainlab::calibrate
