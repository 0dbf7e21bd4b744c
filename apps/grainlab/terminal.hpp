#pragma once
// Standard output as a person at a terminal sees it: progress lines replace one another (one
// updating line), other lines are printed below the last progress line, which stays readable.
// Not a terminal (a pipe, a file, a calibration's log): every line on its own, as written.

#include <string_view>

namespace grainlab::app {

class Terminal {
  public:
    /// The one Terminal of standard output.
    static Terminal& out();
    /// A result, a warning, a set-up line: kept.
    void line(std::string_view s);
    /// A progress line: on a terminal it replaces the previous progress line.
    void progress(std::string_view s);
    /// Ends a progress line still open (before anything else writes to the terminal).
    void end_progress();

  private:
    Terminal();
    bool tty_;
    bool open_ = false; ///< a progress line is on screen without its newline
};

} // namespace grainlab::app
