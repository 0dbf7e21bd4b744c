#include "terminal.hpp"

#include <cstdio>
#include <fmt/format.h>
#include <sys/ioctl.h>
#include <unistd.h>

namespace grainlab::app {

namespace {

/// The terminal's width in columns (80 when it does not say).
std::size_t columns() {
    winsize ws{};
    if (ioctl(STDOUT_FILENO, TIOCGWINSZ, &ws) == 0 && ws.ws_col > 0) return ws.ws_col;
    return 80;
}

/// The first `n` characters of UTF-8 text `s` (σ, ε and µ are one column, two bytes), so
/// that a progress line never wraps, which would defeat the carriage return.
std::string_view first_characters(std::string_view s, std::size_t n) {
    std::size_t chars = 0;
    for (std::size_t i = 0; i < s.size(); ++i) {
        if ((static_cast<unsigned char>(s[i]) & 0xC0) == 0x80) continue; // a continuation byte
        if (chars++ == n) return s.substr(0, i);
    }
    return s;
}

} // namespace

Terminal& Terminal::out() {
    static Terminal t;
    return t;
}

Terminal::Terminal() : tty_(isatty(STDOUT_FILENO) == 1) {}

void Terminal::line(std::string_view s) {
    end_progress();
    fmt::print("{}\n", s);
    std::fflush(stdout);
}

void Terminal::progress(std::string_view s) {
    if (!tty_) return line(s);
    // Carriage return, erase to the end of the line, the new text, no newline.
    fmt::print("\r\x1b[K{}", first_characters(s, columns() - 1));
    std::fflush(stdout);
    open_ = true;
}

void Terminal::end_progress() {
    if (!open_) return;
    fmt::print("\n");
    std::fflush(stdout);
    open_ = false;
}

} // namespace grainlab::app
