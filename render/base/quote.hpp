#pragma once
// Strings from files and libraries made safe for a one-line message: nothing can split the line,
// drive the terminal or cut the text short, and no value is echoed at any length.
#include <cstddef>
#include <string>
#include <string_view>

namespace lightlab {

/// How much of a quoted value a message shows.
inline constexpr std::size_t kMaxQuotedBytes = 80;
/// How long one message (or its source) may grow before it is cut.
inline constexpr std::size_t kMaxLineBytes = 320;

/// `text` between double quotes, for a value read from a file (a version, a URI, a key): control
/// characters, DEL, `"`, `\` and bytes that are not UTF-8 are escaped (\n, \x1b, \x00, \xff); longer
/// than maxBytes, it is cut at a character boundary and its full size follows: "aaa..." (20971520 bytes).
std::string quote(std::string_view text, std::size_t maxBytes = kMaxQuotedBytes);

/// Free text (a library's message, a path) on one line: line breaks become " / ", other control
/// characters and bytes that are not UTF-8 are escaped, and past maxBytes the middle is cut out so
/// that both ends (a path's file name) stay. Text already on one line and short is unchanged.
std::string oneLine(std::string_view text, std::size_t maxBytes = kMaxLineBytes);

/// A name (a path) as a message shows it: like oneLine, but a line break is escaped as \n rather
/// than joined, so "a\nb.gltf" reads as the one name it is.
std::string printable(std::string_view text, std::size_t maxBytes = kMaxLineBytes);

}  // namespace lightlab
